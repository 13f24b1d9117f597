// Supervised part correspondence via joint labeling (thesis chapter 3).
#include "methods/supervised/supervised.h"

#include "methods/supervised/label_context.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <nanoflann.hpp>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <set>

#include "labeling/graph_labeling.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/hash.h"
#include "util/json_number.h"
#include "util/sampling.h"

namespace partscope {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
constexpr double kPi = 3.14159265358979323846;
constexpr double kMinProbability = 1e-4;  // caps the data term at -log(1e-4) = 9.2 per unit area

// Eq. 4.12 (area-weighted fraction of faces whose label equals the truth). Local helper: the
// co-segmentation area owns core/eval/labeling_accuracy.
double areaAccuracy(const Mesh& mesh, const std::vector<int>& labels, const std::vector<int>& truth) {
  double good = 0.0, all = 0.0;
  for (int f = 0; f < mesh.numFaces(); ++f) {
    all += mesh.faceAreas()[f];
    if (labels[f] == truth[f] && truth[f] != kUnlabelled) good += mesh.faceAreas()[f];
  }
  return all > 0.0 ? good / all : 0.0;
}

// Row-major copy of a descriptor block for kd-trees.
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using BlockTree = nanoflann::KDTreeEigenMatrixAdaptor<RowMatrix, -1, nanoflann::metric_L2_Simple>;

struct Candidate {
  int a = 0, b = 0;
};

// The descriptor blocks that have columns (a block switched off, e.g. Spin by default, has none):
// the feature pairing searches neighbours in each of them and the similarity vector has one
// entry per active block, so the pair classifier's input grows with the Spin block when it is on
// and is the same five entries as before when it is off.
std::vector<int> activeBlocks(const std::array<int, kNumDescriptorBlocks>& size) {
  std::vector<int> blocks;
  for (int b = 0; b < kNumDescriptorBlocks; ++b)
    if (size[b] > 0) blocks.push_back(b);
  return blocks;
}

// Thesis 3.4: for each query face of A, the k faces of B with the most similar descriptor, per
// active block; duplicates merged. Similarity vector = 1 / (1e-9 + Euclidean distance) per block.
void pairCandidates(const FaceDescriptors& da, const FaceDescriptors& db, const std::vector<int>& queries, int k,
                    std::vector<Candidate>& out, Eigen::MatrixXd& similarity) {
  if (da.blockSize != db.blockSize) throw InvalidInput("supervised: the two shapes have different descriptor layouts");
  const std::vector<int> blocks = activeBlocks(da.blockSize);
  std::vector<std::vector<std::uint32_t>> found(queries.size());
  for (int blk : blocks) {
    const RowMatrix pts = db.block(DescriptorBlock(blk));
    BlockTree tree(static_cast<int>(pts.cols()), std::cref(pts), 16);
    tree.index->buildIndex();
    const int kk = std::min<int>(k, static_cast<int>(pts.rows()));
    tbb::parallel_for(0, static_cast<int>(queries.size()), [&](int qi) {
      const Eigen::VectorXd q = da.block(DescriptorBlock(blk)).row(queries[qi]).transpose();
      std::vector<std::size_t> idx(kk);
      std::vector<double> dist(kk);
      nanoflann::KNNResultSet<double, std::size_t> rs(kk);
      rs.init(idx.data(), dist.data());
      tree.index->findNeighbors(rs, q.data(), nanoflann::SearchParams());
      for (std::size_t i = 0; i < rs.size(); ++i) found[qi].push_back(static_cast<std::uint32_t>(idx[i]));
    });
  }
  out.clear();
  for (std::size_t qi = 0; qi < queries.size(); ++qi) {
    std::sort(found[qi].begin(), found[qi].end());
    found[qi].erase(std::unique(found[qi].begin(), found[qi].end()), found[qi].end());
    for (std::uint32_t b : found[qi]) out.push_back({queries[qi], static_cast<int>(b)});
  }
  similarity.resize(static_cast<Eigen::Index>(out.size()), static_cast<Eigen::Index>(blocks.size()));
  tbb::parallel_for(0, static_cast<int>(out.size()), [&](int i) {
    for (std::size_t c = 0; c < blocks.size(); ++c) {
      const DescriptorBlock blk = DescriptorBlock(blocks[c]);
      const double d = (da.block(blk).row(out[i].a) - db.block(blk).row(out[i].b)).norm();
      similarity(i, static_cast<Eigen::Index>(c)) = 1.0 / (1e-9 + d);
    }
  });
}

void checkDescriptors(const SupervisedModel& model, const FaceDescriptors& d, const Mesh& mesh) {
  if (d.dims() != model.descriptorDims || d.values.rows() != mesh.numFaces())
    throw InvalidInput("supervised: descriptors of '" + mesh.name() + "' do not match the model (" +
                       std::to_string(d.dims()) + " vs " + std::to_string(model.descriptorDims) + " dims)");
}

// The ranges PairingOptions documents; training and the model reader both hold a model to them.
bool pairingInRange(const PairingOptions& o) {
  return o.k >= 1 && o.topFraction > 0 && o.topFraction <= 1 && o.queryFaces >= 1 && o.trainingPairs >= 1 &&
         o.trainingQueryFaces >= 1;
}

void validateWeights(const JointWeights& w) {
  if (!(w.theta >= 0) || !(w.length >= 0) || !(w.eta >= 0) || !std::isfinite(w.theta + w.length + w.eta))
    throw InvalidInput("supervised: joint labeling weights must be finite and >= 0");
}

// Appends the unary and intra-mesh terms (eq. 3.2, 3.3) of one mesh at node offset `base`.
void addMesh(LabelingProblem& p, const Mesh& mesh, const Eigen::MatrixXd& prob, int base, const JointWeights& w) {
  const int F = mesh.numFaces(), K = p.numLabels;
  if (prob.rows() != F || prob.cols() != K)
    throw InvalidInput("supervised: probabilities of '" + mesh.name() + "' have the wrong size");
  const double meanArea = mesh.totalArea() / F;
  for (int f = 0; f < F; ++f) {
    const double a = meanArea > 0 ? mesh.faceAreas()[f] / meanArea : 1.0;
    for (int l = 0; l < K; ++l) p.unary(base + f, l) = -a * std::log(std::max(prob(f, l), kMinProbability));
  }
  const FaceAdjacency& adj = mesh.adjacency();
  double meanEdge = 0.0;
  int edges = 0;
  for (double e : adj.edgeLength) {
    meanEdge += e;
    ++edges;
  }
  meanEdge = edges > 0 && meanEdge > 0 ? meanEdge / edges : 1.0;
  for (int u = 0; u < F; ++u)
    for (int e = adj.offsets[u]; e < adj.offsets[u + 1]; ++e) {
      const int v = adj.neighbours[e];
      if (v <= u) continue;  // each undirected edge once
      const double phi = adj.concave[e] ? adj.dihedral[e] : adj.dihedral[e] / 5.0;
      const double theta = -std::log(std::min(1.0, (phi + 0.01) / kPi));
      const double weight = w.theta * theta + w.length * adj.edgeLength[e] / meanEdge;
      if (weight <= 0.0) continue;
      p.edgeU.push_back(base + u);
      p.edgeV.push_back(base + v);
      p.edgeWeight.push_back(weight);
    }
}

std::vector<int> argmaxLabels(const Eigen::MatrixXd& prob) {
  std::vector<int> out(prob.rows());
  for (Eigen::Index f = 0; f < prob.rows(); ++f) {
    Eigen::Index l;
    prob.row(f).maxCoeff(&l);
    out[f] = static_cast<int>(l);
  }
  return out;
}

GraphLabelingResult solve(const LabelingProblem& p, const RunControl& control) {
  GraphLabelingOptions go;
  go.maxCycles = 6;  // swap converges in 2-4 cycles on these energies; 6 bounds the worst case
  go.relativeTolerance = 1e-4;
  return alphaBetaSwap(p, go, control);
}

}  // namespace

// ----------------------------------------------------------------------------------- training

Eigen::MatrixXd labelCompatibility(const std::vector<TrainingShape>& shapes, int K) {
  Eigen::MatrixXd N = Eigen::MatrixXd::Zero(K, K);
  for (const TrainingShape& s : shapes) {
    const FaceAdjacency& adj = s.mesh->adjacency();
    const auto& lab = s.labels->faceLabels;
    for (int u = 0; u < s.mesh->numFaces(); ++u)
      for (int e = adj.offsets[u]; e < adj.offsets[u + 1]; ++e) {
        const int v = adj.neighbours[e];
        const int a = lab[u], b = lab[v];
        if (v <= u || a == b || a < 0 || b < 0 || a >= K || b >= K) continue;
        // Edge length relative to the shape's scale, so that every shape counts alike.
        const double len = adj.edgeLength[e] / std::sqrt(s.mesh->totalArea());
        N(a, b) += len;
        N(b, a) += len;
      }
  }
  const double total = N.sum();
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(K, K);
  if (K < 2) return L;
  // Smoothing: every pair gets 1e-3 of the total, so unseen pairs are expensive but finite.
  const double eps = 1e-3 * std::max(total, 1e-12);
  double pmax = 0.0;
  for (int a = 0; a < K; ++a)
    for (int b = 0; b < K; ++b)
      if (a != b) pmax = std::max(pmax, N(a, b) + eps);
  for (int a = 0; a < K; ++a)
    for (int b = 0; b < K; ++b)
      if (a != b) L(a, b) = 1.0 + std::log(pmax / (N(a, b) + eps));
  return L;
}

namespace {
// One-vs-rest GentleBoost over the sampled faces (rows of X, labels y, shape of each row).
// Balancing: positives and negatives carry 1/2 each; inside each side, every shape alike. A label
// without positives (or negatives) among the rows gets an empty classifier (score 0): this
// happens only in the label-context folds, for a label that lives in the left-out shapes only.
std::vector<StumpBoostModel> trainOneVsRest(const Eigen::MatrixXd& X, const std::vector<int>& y,
                                            const std::vector<int>& sampleShape, int S, int K,
                                            const StumpBoostOptions& boost, const RunControl& control) {
  const int n = static_cast<int>(y.size());
  std::vector<StumpBoostModel> out(K);
  for (int l = 0; l < K; ++l) {
    std::vector<double> posCount(S, 0), negCount(S, 0);
    for (int i = 0; i < n; ++i) (y[i] == l ? posCount : negCount)[sampleShape[i]] += 1;
    const double posShapes = std::count_if(posCount.begin(), posCount.end(), [](double c) { return c > 0; });
    const double negShapes = std::count_if(negCount.begin(), negCount.end(), [](double c) { return c > 0; });
    if (posShapes == 0 || negShapes == 0) continue;
    std::vector<std::uint8_t> yy(n);
    std::vector<double> w(n);
    for (int i = 0; i < n; ++i) {
      const bool pos = y[i] == l;
      yy[i] = pos;
      w[i] = pos ? 0.5 / (posShapes * posCount[sampleShape[i]]) : 0.5 / (negShapes * negCount[sampleShape[i]]);
    }
    out[l] = trainStumpBoost(X, yy, w, boost, control.sub(double(l) / K, double(l + 1) / K));
  }
  return out;
}

// p(l | x) = softmax over 2 F_l(x), per row of X.
Eigen::MatrixXd softmaxScores(const std::vector<StumpBoostModel>& classifiers, const Eigen::MatrixXd& X) {
  const int F = static_cast<int>(X.rows()), K = static_cast<int>(classifiers.size());
  Eigen::MatrixXd P(F, K);
  tbb::parallel_for(0, F, [&](int f) {
    Eigen::VectorXd s(K);
    for (int l = 0; l < K; ++l) s[l] = 2.0 * classifiers[l].scoreRow(X.row(f));
    const double mx = s.maxCoeff();
    s = (s.array() - mx).exp();
    P.row(f) = (s / s.sum()).transpose();
  });
  return P;
}

}  // namespace

SupervisedTrainResult trainSupervised(const std::vector<TrainingShape>& shapesIn,
                                      const std::vector<std::string>& vocabulary, const SupervisedTrainOptions& options,
                                      std::vector<FaceDescriptors> descriptors, const RunControl& control) {
  if (shapesIn.empty()) throw InvalidInput("supervised training needs at least 1 labelled shape");
  if (options.maxFacesPerShape < 10 || options.minFacesPerLabel < 1)
    throw InvalidInput("supervised training: maxFacesPerShape must be >= 10 and minFacesPerLabel >= 1");
  if (!pairingInRange(options.pairing)) throw InvalidInput("supervised training: pairing options out of range");
  validateWeights(options.weights);
  if (!descriptors.empty() && descriptors.size() != shapesIn.size())
    throw InvalidInput("supervised training: one descriptor set per shape expected");
  if (std::set<std::string>(vocabulary.begin(), vocabulary.end()).size() != vocabulary.size())
    throw InvalidInput("supervised training: the label names must be distinct (labels are matched by name)");
  const int V = static_cast<int>(vocabulary.size());
  SupervisedTrainResult result;
  // Which labels occur, and in how many shapes.
  std::vector<int> shapesWith(V, 0);
  for (const TrainingShape& s : shapesIn) {
    if (!s.mesh || !s.labels) throw InvalidInput("supervised training: shape '" + s.name + "' has no mesh or labels");
    if (static_cast<int>(s.labels->faceLabels.size()) != s.mesh->numFaces())
      throw InvalidInput("supervised training: labels of '" + s.name + "' have " +
                         std::to_string(s.labels->faceLabels.size()) + " entries for " +
                         std::to_string(s.mesh->numFaces()) + " faces");
    std::vector<char> has(V, 0);
    int labelled = 0;
    for (int l : s.labels->faceLabels) {
      if (l < kUnlabelled || l >= V)
        throw InvalidInput("supervised training: shape '" + s.name + "' has a label id outside the vocabulary");
      if (l >= 0) {
        has[l] = 1;
        ++labelled;
      }
    }
    if (labelled == 0) throw InvalidInput("supervised training: shape '" + s.name + "' has no labelled face");
    for (int l = 0; l < V; ++l) shapesWith[l] += has[l];
  }
  // The model's vocabulary: the labels that occur (absent ones cannot be learned).
  std::vector<int> toModel(V, -1);
  SupervisedModel& model = result.model;
  for (int l = 0; l < V; ++l) {
    if (shapesWith[l] == 0) {
      result.warnings.push_back("label '" + vocabulary[l] + "' occurs in no training shape; left out of the model");
      continue;
    }
    if (shapesWith[l] == 1)
      result.warnings.push_back("label '" + vocabulary[l] + "' occurs in one training shape only");
    toModel[l] = static_cast<int>(model.labels.size());
    model.labels.push_back(vocabulary[l]);
    model.colours.push_back(defaultLabelColour(l));
  }
  const int K = static_cast<int>(model.labels.size());
  if (K < 2) throw InvalidInput("supervised training: the training shapes use fewer than 2 labels");
  // Remapped labelings (model ids).
  std::vector<Labeling> remapped(shapesIn.size());
  std::vector<TrainingShape> shapes = shapesIn;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    remapped[i].names = model.labels;
    remapped[i].colours = model.colours;
    remapped[i].faceLabels.resize(shapes[i].labels->faceLabels.size());
    for (std::size_t f = 0; f < remapped[i].faceLabels.size(); ++f) {
      const int l = shapes[i].labels->faceLabels[f];
      remapped[i].faceLabels[f] = l >= 0 ? toModel[l] : kUnlabelled;
    }
    shapes[i].labels = &remapped[i];
  }
  model.descriptors = options.descriptors;
  model.descriptors.cacheDir.clear();
  model.weights = options.weights;
  model.pairing = options.pairing;
  model.trainingShapes = static_cast<int>(shapes.size());

  // Stage 1: descriptors (cached per mesh).
  auto t0 = Clock::now();
  if (descriptors.empty()) {
    for (std::size_t i = 0; i < shapes.size(); ++i)
      descriptors.push_back(computeFaceDescriptors(
          *shapes[i].mesh, options.descriptors, control.sub(0.5 * i / shapes.size(), 0.5 * (i + 1) / shapes.size())));
  }
  // The model records options.descriptors and recomputes descriptors with them at inference, so
  // precomputed descriptors must have that layout (e.g. not lack the Spin block when it is on).
  std::array<int, kNumDescriptorBlocks> wantBegin{}, wantSize{};
  descriptorLayout(options.descriptors, wantBegin, wantSize);
  model.descriptorDims = wantBegin.back() + wantSize.back();
  for (std::size_t i = 0; i < shapes.size(); ++i)
    if (descriptors[i].dims() != model.descriptorDims || descriptors[i].blockSize != wantSize ||
        descriptors[i].values.rows() != shapes[i].mesh->numFaces())
      throw InvalidInput("supervised training: descriptors of '" + shapes[i].name +
                         "' do not fit the descriptor options (" + std::to_string(descriptors[i].dims()) + " vs " +
                         std::to_string(model.descriptorDims) + " columns)");
  result.seconds.descriptors = since(t0);

  // Stage 2: face subsampling + per-label one-vs-rest GentleBoost.
  t0 = Clock::now();
  std::vector<int> sampleShape, sampleFace;
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    std::mt19937_64 rng(options.seed * 0x9E3779B97F4A7C15ull + s + 1);
    const auto& lab = shapes[s].labels->faceLabels;
    std::vector<std::vector<int>> byLabel(K);
    for (int f = 0; f < static_cast<int>(lab.size()); ++f)
      if (lab[f] >= 0) byLabel[lab[f]].push_back(f);
    int labelled = 0;
    for (const auto& v : byLabel) labelled += static_cast<int>(v.size());
    const int M = std::min(labelled, options.maxFacesPerShape);
    for (int l = 0; l < K; ++l) {
      const int c = static_cast<int>(byLabel[l].size());
      if (c == 0) continue;
      const int quota = std::min(
          c, std::max(std::min(c, options.minFacesPerLabel), static_cast<int>(std::lround(double(M) * c / labelled))));
      for (int i : sampleIndices(c, quota, rng)) {
        sampleShape.push_back(static_cast<int>(s));
        sampleFace.push_back(byLabel[l][i]);
      }
    }
  }
  const int n = static_cast<int>(sampleFace.size());
  result.sampledFaces = n;
  Eigen::MatrixXd X(n, model.descriptorDims);
  std::vector<int> y(n);
  for (int i = 0; i < n; ++i) {
    X.row(i) = descriptors[sampleShape[i]].values.row(sampleFace[i]);
    y[i] = shapes[sampleShape[i]].labels->faceLabels[sampleFace[i]];
  }
  const int S = static_cast<int>(shapes.size());
  const RunControl stage1 = options.labelContext ? control.sub(0.5, 0.6) : control.sub(0.5, 0.8);
  model.labelClassifiers = trainOneVsRest(X, y, sampleShape, S, K, options.labelBoost, stage1);
  result.seconds.labelClassifiers = since(t0);

  // Stage 2b (optional, label_context.h): out-of-fold stage-1 probabilities on the training
  // shapes, context columns, and the second-stage classifiers on [descriptors | context].
  // One training shape: the label context (out-of-fold probabilities) and the pair classifier (pairs
  // of training shapes) cannot be trained, so the model is the thesis's single stage without
  // inter-mesh arcs.
  const bool oneShape = shapes.size() == 1;
  if (oneShape && (options.labelContext || options.trainPairClassifier))
    result.warnings.push_back(
        "one training shape: no label context and no pair classifier (both need two shapes); single-stage model");
  if (options.labelContext && !oneShape) {
    t0 = Clock::now();
    const LabelContextOptions& co = options.context;
    if (co.folds < 2 || co.radii.empty())
      throw InvalidInput("supervised training: label context needs >= 2 folds and >= 1 radius");
    for (double r : co.radii)
      if (!(r > 0.0)) throw InvalidInput("supervised training: label-context radii must be > 0");
    const int folds = std::min(co.folds, S);
    std::vector<int> order(S), foldOf(S);
    std::iota(order.begin(), order.end(), 0);
    std::mt19937_64 rng(options.seed ^ 0xA5C0FFEEull);
    std::shuffle(order.begin(), order.end(), rng);
    for (int i = 0; i < S; ++i) foldOf[order[i]] = i % folds;
    std::vector<Eigen::MatrixXd> ctx(S);
    for (int k = 0; k < folds; ++k) {
      std::vector<int> rows;
      for (int i = 0; i < n; ++i)
        if (foldOf[sampleShape[i]] != k) rows.push_back(i);
      Eigen::MatrixXd Xk(static_cast<Eigen::Index>(rows.size()), X.cols());
      std::vector<int> yk(rows.size()), shapeK(rows.size());
      for (std::size_t i = 0; i < rows.size(); ++i) {
        Xk.row(static_cast<Eigen::Index>(i)) = X.row(rows[i]);
        yk[i] = y[rows[i]];
        shapeK[i] = sampleShape[rows[i]];
      }
      const std::vector<StumpBoostModel> cls = trainOneVsRest(
          Xk, yk, shapeK, S, K, options.labelBoost, control.sub(0.6 + 0.15 * k / folds, 0.6 + 0.15 * (k + 1) / folds));
      for (int sh = 0; sh < S; ++sh)
        if (foldOf[sh] == k)
          ctx[sh] = labelContextFeatures(*shapes[sh].mesh, softmaxScores(cls, descriptors[sh].values), co);
    }
    const Eigen::Index C = ctx.front().cols();
    Eigen::MatrixXd X2(n, X.cols() + C);
    for (int i = 0; i < n; ++i) {
      X2.row(i).head(X.cols()) = X.row(i);
      X2.row(i).tail(C) = ctx[sampleShape[i]].row(sampleFace[i]);
    }
    model.labelContext = true;
    model.context = co;
    model.contextClassifiers = trainOneVsRest(X2, y, sampleShape, S, K, options.labelBoost, control.sub(0.75, 0.8));
    result.seconds.labelContext = since(t0);
  }

  // Stage 3: label compatibility.
  t0 = Clock::now();
  model.compatibility = labelCompatibility(shapes, K);
  result.seconds.compatibility = since(t0);

  // Stage 4: true/false assignment classifier on similarity vectors of training pairs.
  t0 = Clock::now();
  if (options.trainPairClassifier && !oneShape) {
    std::vector<std::pair<int, int>> pairs;
    for (int a = 0; a < S; ++a)
      for (int b = 0; b < S; ++b)
        if (a != b) pairs.emplace_back(a, b);
    std::mt19937_64 rng(options.seed ^ 0x5bd1e995ull);
    std::shuffle(pairs.begin(), pairs.end(), rng);
    pairs.resize(std::min<std::size_t>(pairs.size(), options.pairing.trainingPairs));
    std::vector<Eigen::MatrixXd> sims;
    std::vector<std::uint8_t> yy;
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      control.checkpoint(p, pairs.size(), "pair classifier: candidates");
      const auto [a, b] = pairs[p];
      std::vector<int> queries;
      {
        // Query faces among the labelled faces of A.
        std::vector<int> labelled;
        for (int f = 0; f < shapes[a].mesh->numFaces(); ++f)
          if (shapes[a].labels->faceLabels[f] >= 0) labelled.push_back(f);
        for (int i : sampleIndices(static_cast<int>(labelled.size()), options.pairing.trainingQueryFaces, rng))
          queries.push_back(labelled[i]);
      }
      std::vector<Candidate> cands;
      Eigen::MatrixXd sim;
      pairCandidates(descriptors[a], descriptors[b], queries, options.pairing.k, cands, sim);
      std::vector<int> keep;
      for (std::size_t i = 0; i < cands.size(); ++i) {
        const int la = shapes[a].labels->faceLabels[cands[i].a], lb = shapes[b].labels->faceLabels[cands[i].b];
        if (lb < 0) continue;
        keep.push_back(static_cast<int>(i));
        yy.push_back(la == lb);
      }
      Eigen::MatrixXd kept(keep.size(), sim.cols());
      for (std::size_t i = 0; i < keep.size(); ++i) kept.row(i) = sim.row(keep[i]);
      sims.push_back(std::move(kept));
    }
    int total = 0;
    for (const auto& m : sims) total += static_cast<int>(m.rows());
    const auto nPairFeatures = static_cast<Eigen::Index>(activeBlocks(descriptors.front().blockSize).size());
    Eigen::MatrixXd PX(total, nPairFeatures);
    int r = 0;
    for (const auto& m : sims) {
      PX.middleRows(r, m.rows()) = m;
      r += static_cast<int>(m.rows());
    }
    const double pos = std::count(yy.begin(), yy.end(), 1), neg = total - pos;
    result.pairSamples = total;
    if (pos > 0 && neg > 0) {
      std::vector<double> w(total);
      for (int i = 0; i < total; ++i) w[i] = yy[i] ? 0.5 / pos : 0.5 / neg;
      model.pairClassifier = trainStumpBoost(PX, yy, w, options.pairBoost, control.sub(0.8, 1.0));
    } else {
      result.warnings.push_back("pair classifier not trained: candidate assignments are all true or all false");
    }
  }
  result.seconds.pairClassifier = since(t0);
  control.checkpoint(1, 1, "training done");
  return result;
}

// ---------------------------------------------------------------------------------- model file

namespace {
constexpr const char* kModelFormat = "partscope-supervised-model";

nlohmann::json boostToJson(const StumpBoostModel& m) {
  nlohmann::json a = nlohmann::json::array();
  for (const Stump& s : m.stumps) {
    // Infinite thresholds (constant stumps) are stored as null.
    nlohmann::json t = std::isfinite(s.threshold) ? nlohmann::json(s.threshold) : nlohmann::json(nullptr);
    a.push_back({s.feature, t, s.left, s.right});
  }
  return a;
}
StumpBoostModel boostFromJson(const nlohmann::json& a, int dims) {
  StumpBoostModel m;
  for (const auto& s : a) {
    Stump st;
    st.feature = jsonInt(s.at(0), "stump feature");
    st.threshold = s.at(1).is_null() ? std::numeric_limits<double>::infinity() : s.at(1).get<double>();
    st.left = s.at(2).get<double>();
    st.right = s.at(3).get<double>();
    if (st.feature < 0 || st.feature >= dims || !std::isfinite(st.left) || !std::isfinite(st.right))
      throw std::runtime_error("stump out of range");
    m.stumps.push_back(st);
  }
  return m;
}
std::string checksumOf(const nlohmann::json& payload) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(Hasher().text(payload.dump()).digest()));
  return buf;
}
}  // namespace

void writeSupervisedModel(const std::filesystem::path& path, const SupervisedModel& m) {
  nlohmann::json p;
  p["labels"] = m.labels;
  std::vector<std::string> colours;
  for (const Rgb& c : m.colours) colours.push_back(colourToHex(c));
  p["colours"] = colours;
  const FaceDescriptorOptions& d = m.descriptors;
  p["descriptors"] = {{"pca_radii", d.pcaRadii},
                      {"curvature_radii", d.curvatureRadii},
                      {"sdf_rays", d.sdfRays},
                      {"geodesic_samples", d.geodesicSamples},
                      {"gsc_distance_bins", d.gscDistanceBins},
                      {"gsc_angle_bins", d.gscAngleBins},
                      {"seed", d.seed},
                      {"dims", m.descriptorDims}};
  // Written only when on, so a default model file is byte-identical to the earlier format and an
  // older reader, which would ignore the keys, gets version 2 and refuses the file.
  if (d.spinImages)
    p["descriptors"]["spin_images"] = {
        {"radius", d.spinRadius}, {"alpha_bins", d.spinAlphaBins}, {"beta_bins", d.spinBetaBins}};
  p["label_classifiers"] = nlohmann::json::array();
  for (const auto& c : m.labelClassifiers) p["label_classifiers"].push_back(boostToJson(c));
  p["pair_classifier"] = boostToJson(m.pairClassifier);
  nlohmann::json L = nlohmann::json::array();
  for (int a = 0; a < m.compatibility.rows(); ++a) {
    std::vector<double> row(m.compatibility.cols());
    for (int b = 0; b < m.compatibility.cols(); ++b) row[b] = m.compatibility(a, b);
    L.push_back(row);
  }
  p["compatibility"] = L;
  p["weights"] = {{"theta", m.weights.theta}, {"length", m.weights.length}, {"eta", m.weights.eta}};
  p["pairing"] = {{"k", m.pairing.k},
                  {"top_fraction", m.pairing.topFraction},
                  {"query_faces", m.pairing.queryFaces},
                  {"training_pairs", m.pairing.trainingPairs},
                  {"training_query_faces", m.pairing.trainingQueryFaces}};
  p["training_shapes"] = m.trainingShapes;
  // Written only when on (version 3 then), like the Spin block.
  if (m.labelContext) {
    p["label_context"] = {
        {"radii", m.context.radii}, {"folds", m.context.folds}, {"classifiers", nlohmann::json::array()}};
    for (const auto& c : m.contextClassifiers) p["label_context"]["classifiers"].push_back(boostToJson(c));
  }
  nlohmann::json j;
  j["format"] = kModelFormat;
  j["version"] = m.labelContext ? 3 : d.spinImages ? 2 : 1;
  j["payload"] = p;
  j["checksum"] = checksumOf(p);
  writeTextFileAtomically(path, j.dump(1) + "\n");
}

SupervisedModel readSupervisedModel(const std::filesystem::path& path) {
  const std::string file = path.string();
  const std::string text = readFileToString(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw IoError(file, std::string("not a PartScope supervised model (JSON: ") + e.what() + ")");
  }
  if (!j.is_object() || j.value("format", std::string()) != kModelFormat)
    throw IoError(file, "not a PartScope supervised model (format tag missing)");
  if (!j.contains("version") || !j["version"].is_number_integer())
    throw IoError(file, "supervised model without a version");
  if (int version = 0; !jsonToInt(j["version"], version) || version > SupervisedModel::kFormatVersion || version < 1)
    throw IoError(file, "supervised model version " + jsonShown(j["version"]) +
                            " is not supported (this build reads version " +
                            std::to_string(SupervisedModel::kFormatVersion) + ")");
  if (!j.contains("payload") || !j.contains("checksum") || !j["checksum"].is_string())
    throw IoError(file, "supervised model without payload or checksum");
  const nlohmann::json& p = j["payload"];
  if (checksumOf(p) != j["checksum"].get<std::string>())
    throw IoError(file, "supervised model checksum mismatch (file modified or damaged)");
  SupervisedModel m;
  try {
    m.labels = p.at("labels").get<std::vector<std::string>>();
    for (const auto& c : p.at("colours").get<std::vector<std::string>>()) m.colours.push_back(colourFromHex(c));
    const auto& d = p.at("descriptors");
    m.descriptors.pcaRadii = d.at("pca_radii").get<std::vector<double>>();
    m.descriptors.curvatureRadii = d.at("curvature_radii").get<std::vector<double>>();
    m.descriptors.sdfRays = jsonInt(d.at("sdf_rays"), "sdf_rays");
    m.descriptors.geodesicSamples = jsonInt(d.at("geodesic_samples"), "geodesic_samples");
    m.descriptors.gscDistanceBins = jsonInt(d.at("gsc_distance_bins"), "gsc_distance_bins");
    m.descriptors.gscAngleBins = jsonInt(d.at("gsc_angle_bins"), "gsc_angle_bins");
    m.descriptors.seed = jsonUint64(d.at("seed"), "seed");
    if (d.contains("spin_images")) {
      const auto& sp = d.at("spin_images");
      m.descriptors.spinImages = true;
      m.descriptors.spinRadius = sp.at("radius").get<double>();
      m.descriptors.spinAlphaBins = jsonInt(sp.at("alpha_bins"), "alpha_bins");
      m.descriptors.spinBetaBins = jsonInt(sp.at("beta_bins"), "beta_bins");
      if (!(m.descriptors.spinRadius > 0.0) || m.descriptors.spinAlphaBins < 1 || m.descriptors.spinBetaBins < 1)
        throw std::runtime_error("spin-image options invalid");
    }
    // descriptorLayout multiplies the bin counts: bounded first, so the product cannot overflow an int.
    constexpr int kMaxBins = 4096;
    for (const int bins : {m.descriptors.gscDistanceBins, m.descriptors.gscAngleBins, m.descriptors.spinAlphaBins,
                           m.descriptors.spinBetaBins})
      if (bins < 1 || bins > kMaxBins)
        throw std::runtime_error("descriptor bin counts must be in [1, " + std::to_string(kMaxBins) + "]");
    // The ranges of FaceDescriptorOptions: a model outside them would fail (or worse) only when used.
    for (const auto* radii : {&m.descriptors.pcaRadii, &m.descriptors.curvatureRadii}) {
      if (radii->empty()) throw std::runtime_error("descriptor radii must not be empty");
      for (double r : *radii)
        if (!(r > 0.0) || !std::isfinite(r)) throw std::runtime_error("descriptor radii must be finite and > 0");
    }
    if (m.descriptors.sdfRays < 1 || m.descriptors.geodesicSamples < 8)
      throw std::runtime_error("sdf_rays must be >= 1 and geodesic_samples >= 8");
    m.descriptorDims = jsonInt(d.at("dims"), "dims");
    std::array<int, kNumDescriptorBlocks> b{}, s{};
    descriptorLayout(m.descriptors, b, s);
    if (b.back() + s.back() != m.descriptorDims) throw std::runtime_error("descriptor dims inconsistent");
    const int pairDims = static_cast<int>(activeBlocks(s).size());
    const int K = static_cast<int>(m.labels.size());
    if (K < 2 || static_cast<int>(m.colours.size()) != K) throw std::runtime_error("label list invalid");
    if (std::set<std::string>(m.labels.begin(), m.labels.end()).size() != m.labels.size())
      throw std::runtime_error("label names must be distinct");  // labels are matched to palettes by name
    for (const auto& c : p.at("label_classifiers")) m.labelClassifiers.push_back(boostFromJson(c, m.descriptorDims));
    if (static_cast<int>(m.labelClassifiers.size()) != K) throw std::runtime_error("one classifier per label expected");
    m.pairClassifier = boostFromJson(p.at("pair_classifier"), pairDims);
    const auto& L = p.at("compatibility");
    if (static_cast<int>(L.size()) != K) throw std::runtime_error("compatibility size");
    m.compatibility.resize(K, K);
    for (int a = 0; a < K; ++a) {
      if (static_cast<int>(L[a].size()) != K) throw std::runtime_error("compatibility size");
      for (int c = 0; c < K; ++c) m.compatibility(a, c) = L[a][c].get<double>();
    }
    // The label cost of the joint labeling (eq. 3.4): zero on the diagonal, >= 0, symmetric (as
    // labelCompatibility writes it and graph labeling requires).
    for (int a = 0; a < K; ++a)
      for (int c = 0; c < K; ++c)
        if (!(m.compatibility(a, c) >= 0.0) || !std::isfinite(m.compatibility(a, c)) ||
            (a == c && m.compatibility(a, c) != 0.0) || m.compatibility(a, c) != m.compatibility(c, a))
          throw std::runtime_error("compatibility must be symmetric, finite, >= 0 and 0 on the diagonal");
    const auto& w = p.at("weights");
    m.weights = {w.at("theta").get<double>(), w.at("length").get<double>(), w.at("eta").get<double>()};
    const auto& pr = p.at("pairing");
    m.pairing.k = jsonInt(pr.at("k"), "k");
    m.pairing.topFraction = pr.at("top_fraction").get<double>();
    m.pairing.queryFaces = jsonInt(pr.at("query_faces"), "query_faces");
    m.pairing.trainingPairs = jsonInt(pr.at("training_pairs"), "training_pairs");
    m.pairing.trainingQueryFaces = jsonInt(pr.at("training_query_faces"), "training_query_faces");
    if (!pairingInRange(m.pairing)) throw std::runtime_error("pairing options out of range");
    validateWeights(m.weights);  // "joint labeling weights must be finite and >= 0"
    m.trainingShapes = jsonInt(p.at("training_shapes"), "training_shapes");
    if (m.trainingShapes < 1) throw std::runtime_error("training_shapes must be >= 1");
    if (p.contains("label_context")) {
      const auto& lc = p.at("label_context");
      m.labelContext = true;
      m.context.radii = lc.at("radii").get<std::vector<double>>();
      m.context.folds = jsonInt(lc.at("folds"), "folds");
      if (m.context.radii.empty() || m.context.folds < 2) throw std::runtime_error("label-context options invalid");
      for (double r : m.context.radii)
        if (!(r > 0.0)) throw std::runtime_error("label-context radius invalid");
      const int dims2 = m.descriptorDims + K * static_cast<int>(1 + m.context.radii.size());
      for (const auto& c : lc.at("classifiers")) m.contextClassifiers.push_back(boostFromJson(c, dims2));
      if (static_cast<int>(m.contextClassifiers.size()) != K)
        throw std::runtime_error("one label-context classifier per label expected");
    }
  } catch (const std::exception& e) {
    throw IoError(file, std::string("malformed supervised model: ") + e.what());
  }
  return m;
}

// ---------------------------------------------------------------------------------- inference

Eigen::MatrixXd labelProbabilities(const SupervisedModel& model, const FaceDescriptors& d) {
  if (d.dims() != model.descriptorDims)
    throw InvalidInput("supervised: descriptors have " + std::to_string(d.dims()) + " dims, the model expects " +
                       std::to_string(model.descriptorDims));
  if (model.labelContext)
    throw InvalidInput("supervised: the model uses label context; its probabilities need the mesh");
  return softmaxScores(model.labelClassifiers, d.values);
}

Eigen::MatrixXd labelProbabilities(const SupervisedModel& model, const Mesh& mesh, const FaceDescriptors& d) {
  checkDescriptors(model, d, mesh);
  const Eigen::MatrixXd P1 = softmaxScores(model.labelClassifiers, d.values);
  if (!model.labelContext) return P1;
  const Eigen::MatrixXd C = labelContextFeatures(mesh, P1, model.context);
  Eigen::MatrixXd X2(d.values.rows(), d.values.cols() + C.cols());
  X2 << d.values, C;
  return softmaxScores(model.contextClassifiers, X2);
}

std::vector<InterArc> pairFeatures(const SupervisedModel& model, const Mesh& meshA, const FaceDescriptors& da,
                                   const Mesh& meshB, const FaceDescriptors& db, std::uint64_t seed,
                                   const RunControl& control) {
  if (model.pairClassifier.stumps.empty()) throw InvalidInput("supervised: the model has no pair classifier");
  checkDescriptors(model, da, meshA);
  checkDescriptors(model, db, meshB);
  std::mt19937_64 rng(seed);
  const std::vector<int> queries = sampleIndices(meshA.numFaces(), model.pairing.queryFaces, rng);
  control.throwIfCancelled();
  std::vector<Candidate> cands;
  Eigen::MatrixXd sim;
  pairCandidates(da, db, queries, model.pairing.k, cands, sim);
  std::vector<double> score(cands.size());
  tbb::parallel_for(0, static_cast<int>(cands.size()),
                    [&](int i) { score[i] = model.pairClassifier.scoreRow(sim.row(i)); });
  std::vector<int> order(cands.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return score[a] > score[b]; });
  const std::size_t keep = static_cast<std::size_t>(std::ceil(model.pairing.topFraction * cands.size()));
  std::vector<InterArc> arcs;
  for (std::size_t i = 0; i < keep && i < order.size(); ++i) {
    const int c = order[i];
    arcs.push_back({cands[c].a, cands[c].b, 1.0 / (1.0 + std::exp(-2.0 * score[c]))});
  }
  return arcs;
}

JointLabelingResult jointLabeling(const SupervisedModel& model, const Mesh& meshA, const Eigen::MatrixXd& probA,
                                  const Mesh& meshB, const Eigen::MatrixXd& probB, const std::vector<InterArc>& arcs,
                                  const JointWeights& weights, bool useInterArcs, const RunControl& control) {
  validateWeights(weights);
  const auto t0 = Clock::now();
  const int FA = meshA.numFaces(), FB = meshB.numFaces(), K = static_cast<int>(model.labels.size());
  LabelingProblem p;
  p.numNodes = FA + FB;
  p.numLabels = K;
  p.unary.resize(p.numNodes, K);
  addMesh(p, meshA, probA, 0, weights);
  addMesh(p, meshB, probB, FA, weights);
  JointLabelingResult r;
  if (useInterArcs && weights.eta > 0) {
    for (const InterArc& a : arcs) {
      if (a.faceA < 0 || a.faceA >= FA || a.faceB < 0 || a.faceB >= FB)
        throw InvalidInput("supervised: inter-mesh arc outside the meshes");
      p.edgeU.push_back(a.faceA);
      p.edgeV.push_back(FA + a.faceB);
      p.edgeWeight.push_back(weights.eta * a.eta);
    }
    r.arcs = arcs;
  }
  p.labelCost = model.compatibility;
  const GraphLabelingResult g = solve(p, control);
  r.labelsA.assign(g.labels.begin(), g.labels.begin() + FA);
  r.labelsB.assign(g.labels.begin() + FA, g.labels.end());
  r.energy = g.energy;
  r.seconds = since(t0);
  return r;
}

MeshLabeling labelMeshWithModel(const SupervisedModel& model, const Mesh& mesh,
                                const std::filesystem::path& descriptorCache, const RunControl& control) {
  FaceDescriptorOptions d = model.descriptors;
  d.cacheDir = descriptorCache;
  const FaceDescriptors desc = computeFaceDescriptors(mesh, d, control.sub(0.0, 0.9));
  MeshLabeling out;
  out.descriptorsFromCache = desc.fromCache;
  out.probabilities = labelProbabilities(model, mesh, desc);
  out.labels = labelShape(model, mesh, out.probabilities, model.weights, control.sub(0.9, 1.0));
  return out;
}

Labeling modelLabeling(const SupervisedModel& model, std::vector<int> labels) {
  Labeling l;
  l.names = model.labels;
  l.colours = model.colours;
  l.faceLabels = std::move(labels);
  return l;
}

std::vector<int> labelShape(const SupervisedModel& model, const Mesh& mesh, const Eigen::MatrixXd& prob,
                            const JointWeights& weights, const RunControl& control) {
  validateWeights(weights);
  LabelingProblem p;
  p.numNodes = mesh.numFaces();
  p.numLabels = static_cast<int>(model.labels.size());
  p.unary.resize(p.numNodes, p.numLabels);
  addMesh(p, mesh, prob, 0, weights);
  if (p.edgeU.empty()) return argmaxLabels(prob);
  p.labelCost = model.compatibility;
  return solve(p, control).labels;
}

// --------------------------------------------------------------------------------- grid search

namespace {
std::vector<double> refine(double best, const std::vector<double>& grid, double factor) {
  if (best > 0) return {best / factor, best, best * factor};
  double smallest = 0;
  for (double g : grid)
    if (g > 0 && (smallest == 0 || g < smallest)) smallest = g;
  return smallest > 0 ? std::vector<double>{0.0, smallest / (factor * factor), smallest / factor}
                      : std::vector<double>{0.0};
}
}  // namespace

GridSearchResult gridSearchWeights(const SupervisedModel& model, const std::vector<ValidationShape>& shapes,
                                   const GridSearchOptions& options, const RunControl& control) {
  if (shapes.empty()) throw InvalidInput("grid search needs at least one validation shape");
  if (options.thetaGrid.empty() || options.lengthGrid.empty() || options.etaGrid.empty() ||
      !(options.refineFactor > 1.0) || options.maxPairs < 1)
    throw InvalidInput("grid search: empty grid, refineFactor <= 1 or maxPairs < 1");
  std::vector<Eigen::MatrixXd> prob;
  for (const ValidationShape& s : shapes) {
    checkDescriptors(model, s.descriptors, *s.mesh);
    prob.push_back(labelProbabilities(model, *s.mesh, s.descriptors));
  }
  GridSearchResult r;
  r.best = model.weights;
  // Stage A: (w_theta, w_l) by single-shape labelings; mean accuracy over the shapes.
  auto evalSingle = [&](double th, double le) {
    JointWeights w{th, le, 0.0};
    std::vector<double> acc(shapes.size());
    tbb::parallel_for(0, static_cast<int>(shapes.size()), [&](int i) {
      acc[i] = areaAccuracy(*shapes[i].mesh, labelShape(model, *shapes[i].mesh, prob[i], w, control),
                            shapes[i].truth->faceLabels);
    });
    ++r.evaluations;
    return std::accumulate(acc.begin(), acc.end(), 0.0) / acc.size();
  };
  double bestAcc = -1, bt = r.best.theta, bl = r.best.length;
  auto searchAB = [&](const std::vector<double>& tg, const std::vector<double>& lg) {
    for (double t : tg)
      for (double l : lg) {
        control.checkpoint(r.evaluations, 60, "grid search");
        const double a = evalSingle(t, l);
        if (a > bestAcc + 1e-12) {
          bestAcc = a;
          bt = t;
          bl = l;
        }
      }
  };
  searchAB(options.thetaGrid, options.lengthGrid);
  searchAB(refine(bt, options.thetaGrid, options.refineFactor), refine(bl, options.lengthGrid, options.refineFactor));
  r.best.theta = bt;
  r.best.length = bl;
  r.bestLabelingAccuracy = bestAcc;
  // Stage B: w_eta by joint labelings of validation pairs (needs a pair classifier and 2 shapes).
  if (shapes.size() < 2 || model.pairClassifier.stumps.empty()) return r;
  std::vector<std::pair<int, int>> pairs;
  for (int a = 0; a < static_cast<int>(shapes.size()); ++a)
    for (int b = a + 1; b < static_cast<int>(shapes.size()); ++b) pairs.emplace_back(a, b);
  if (static_cast<int>(pairs.size()) > options.maxPairs) pairs.resize(options.maxPairs);
  std::vector<std::vector<InterArc>> arcs(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i)
    arcs[i] = pairFeatures(model, *shapes[pairs[i].first].mesh, shapes[pairs[i].first].descriptors,
                           *shapes[pairs[i].second].mesh, shapes[pairs[i].second].descriptors, 1 + i, control);
  auto evalPairs = [&](double eta) {
    JointWeights w{bt, bl, eta};
    std::vector<double> acc(pairs.size());
    tbb::parallel_for(0, static_cast<int>(pairs.size()), [&](int i) {
      const auto& A = shapes[pairs[i].first];
      const auto& B = shapes[pairs[i].second];
      const JointLabelingResult j = jointLabeling(model, *A.mesh, prob[pairs[i].first], *B.mesh, prob[pairs[i].second],
                                                  arcs[i], w, true, control);
      acc[i] = 0.5 * (areaAccuracy(*A.mesh, j.labelsA, A.truth->faceLabels) +
                      areaAccuracy(*B.mesh, j.labelsB, B.truth->faceLabels));
    });
    ++r.evaluations;
    return std::accumulate(acc.begin(), acc.end(), 0.0) / acc.size();
  };
  double bestJ = -1, be = r.best.eta;
  auto searchEta = [&](const std::vector<double>& eg) {
    for (double e : eg) {
      control.checkpoint(r.evaluations, 60, "grid search");
      const double a = evalPairs(e);
      if (a > bestJ + 1e-12) {
        bestJ = a;
        be = e;
      }
    }
  };
  searchEta(options.etaGrid);
  searchEta(refine(be, options.etaGrid, options.refineFactor));
  r.best.eta = be;
  r.bestJointAccuracy = bestJ;
  return r;
}

}  // namespace partscope
