#include "methods/coseg/coseg.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <set>
#include <tuple>
#include <utility>

#include "eval/labeling_accuracy.h"
#include "labeling/graph_labeling.h"
#include "learning/clustering.h"
#include "learning/emd.h"
#include "learning/kmeans.h"
#include "learning/subspace_affinity.h"
#include "learning/label_sync.h"
#include "learning/mean_shift.h"
#include "learning/principal_components.h"
#include "methods/supervised/supervised.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/hash.h"
#include "util/sampling.h"

namespace partscope {
namespace {
constexpr double kPi = 3.14159265358979323846;

void validate(const CosegOptions& o) {
  auto bad = [](const char* what) { throw InvalidInput(std::string("coseg options: ") + what); };
  if (o.numLabels < 1) bad("numLabels must be >= 1");
  if (o.segmentationDiffusionTime < 0) bad("segmentationDiffusionTime must be >= 0");
  if (!(o.segmentationAffinity > 0.0)) bad("segmentationAffinity must be > 0");
  if (!(o.meanShiftBandwidth > 0.0 && o.meanShiftBandwidth <= 1.0)) bad("meanShiftBandwidth must be in (0, 1]");
  if (!(o.minSegmentArea >= 0.0 && o.minSegmentArea < 1.0)) bad("minSegmentArea must be in [0, 1)");
  if (o.maxSegmentsPerShape < 1) bad("maxSegmentsPerShape must be >= 1");
  if (o.histogramBins < 1) bad("histogramBins must be >= 1");
  if (o.spectralScalingNeighbour < 1) bad("spectralScalingNeighbour must be >= 1");
  if (!(o.minClusterCoverage >= 0.0 && o.minClusterCoverage <= 1.0)) bad("minClusterCoverage must be in [0, 1]");
  if (!(o.minClusterFraction >= 0.0 && o.minClusterFraction < 1.0)) bad("minClusterFraction must be in [0, 1)");
  if (!(o.dataWeight > 0.0) || !(o.smoothnessWeight >= 0.0)) bad("dataWeight > 0 and smoothnessWeight >= 0 required");
  if (!(o.minDihedral > 0.0 && o.minDihedral < kPi)) bad("minDihedral must be in (0, pi)");
  if (!(o.convexAngleScale > 0.0 && o.convexAngleScale <= 1.0)) bad("convexAngleScale must be in (0, 1]");
  if (!(o.maxDataCost > 0.0)) bad("maxDataCost must be > 0");
  if (o.maxExpansionCycles < 1) bad("maxExpansionCycles must be >= 1");
  if (o.refineRounds < 1) bad("refineRounds must be >= 1");
  if (o.gaussian.components < 1) bad("gaussian.components must be >= 1");
  if (o.richModelDimensions < 0) bad("richModelDimensions must be >= 0");
  if (o.richModelDimensions > 0) {
    // Checked against the columns the supervised descriptors will have, before any of them is computed.
    std::array<int, kNumDescriptorBlocks> begin{}, size{};
    descriptorLayout(o.selfTrainDescriptors, begin, size);
    int cols = 0;
    for (int s : size) cols += s;
    if (o.richModelDimensions > cols)
      throw InvalidInput("coseg: the rich class models ask for " + std::to_string(o.richModelDimensions) +
                         " principal components of the " + std::to_string(cols) +
                         " supervised descriptor columns (at most " + std::to_string(cols) + ")");
  }
  if (o.ensembleRuns < 1) bad("ensembleRuns must be >= 1");
  if (o.mapAffinity && o.mapSamples < o.mapOptions.finalSize)
    bad("mapSamples must be >= mapOptions.finalSize (ZoomOut's pseudo-inverse)");
  if (o.baggingRounds < 0) bad("baggingRounds must be >= 0");
  if (!(o.baggingFraction > 0.0 && o.baggingFraction <= 1.0)) bad("baggingFraction must be in (0, 1]");
  if (o.baggingRounds > 0 && (o.clustering != CosegOptions::Clustering::CentroidLinkage || o.minClusterCoverage > 0.0))
    bad("baggingRounds needs centroid linkage without minClusterCoverage");
  if (o.overclusterFactor < 1) bad("overclusterFactor must be >= 1");
  if (!(o.overclusterBorderShare > 0.0 && o.overclusterBorderShare <= 1.0))
    bad("overclusterBorderShare must be in (0, 1]");
  if (o.overclusterFactor > 1 && (o.clustering != CosegOptions::Clustering::CentroidLinkage || o.baggingRounds > 0))
    bad("overclusterFactor needs centroid linkage without bagging");
  if (!(o.oppositeSideShare > 0.0 && o.oppositeSideShare <= 1.0)) bad("oppositeSideShare must be in (0, 1]");
  if (o.selfTrainFolds < 2) bad("selfTrainFolds must be >= 2");
  if (o.selfTrainFacesPerShape < 10) bad("selfTrainFacesPerShape must be >= 10");
  if (o.selfTrainBoost.rounds < 1 || !(o.selfTrainBoost.shrinkage > 0.0 && o.selfTrainBoost.shrinkage <= 1.0))
    bad("selfTrainBoost needs rounds >= 1 and shrinkage in (0, 1]");
}

// s2 + weight x sum_d EMD^2(a_d, b_d) over two segments' histogram lists (bins over [0, 1], EMD in
// descriptor units), summed term by term in order.
template <class Histograms>
double addSquaredEmds(double s2, const Histograms& a, const Histograms& b, double weight) {
  for (std::size_t d = 0; d < a.size(); ++d) {
    const double e = earthMoversDistance1D(a[d], b[d], 1.0 / static_cast<double>(a[d].size()));
    s2 += weight * e * e;  // weight 1: e * e exactly
  }
  return s2;
}

// eq. 4.3 between all segments of the set (n x n, zero diagonal). Term by term, so that the median of
// each term over the pairs can be reported (medians, when not null) and, with balance, divide that
// term (a term that is zero for most pairs, e.g. a constant descriptor, keeps weight 1).
// rich (CosegOptions::SegmentFeatures::Supervised): per segment, one histogram per column; the
// face-descriptor terms are then replaced by sqrt((3 / columns) sum_c EMD_c^2) in term 0 (1, 2 = 0).
Eigen::MatrixXd segmentDissimilarities(const std::vector<CosegSegmentDescriptor>& segDesc, bool balance,
                                       std::array<double, kCosegDissimilarityTerms>* medians,
                                       const std::vector<std::vector<Eigen::VectorXd>>* rich = nullptr) {
  const int n = static_cast<int>(segDesc.size());
  const std::size_t pairs = static_cast<std::size_t>(n) * (n - 1) / 2;
  std::array<std::vector<double>, kCosegDissimilarityTerms> terms;
  for (auto& t : terms) t.reserve(pairs);
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      auto t = cosegSegmentDissimilarityTerms(segDesc[a], segDesc[b]);
      if (rich) {
        const std::size_t cols = (*rich)[a].size();
        const double s2 = addSquaredEmds(0.0, (*rich)[a], (*rich)[b], 1.0);
        for (int d = 0; d < kCosegFaceDescriptors; ++d) t[d] = 0.0;
        t[0] = std::sqrt(kCosegFaceDescriptors * s2 / static_cast<double>(std::max<std::size_t>(1, cols)));
      }
      for (int k = 0; k < kCosegDissimilarityTerms; ++k) terms[k].push_back(t[k]);
    }
  std::array<double, kCosegDissimilarityTerms> scale;
  scale.fill(1.0);
  for (int k = 0; k < kCosegDissimilarityTerms && pairs > 0 && (balance || medians); ++k) {
    std::vector<double> v = terms[k];
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    const double median = v[v.size() / 2];
    if (medians) (*medians)[k] = median;
    if (balance && median > 1e-12) scale[k] = 1.0 / median;
  }
  Eigen::MatrixXd Dm = Eigen::MatrixXd::Zero(n, n);
  std::size_t q = 0;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b, ++q) {
      double s2 = 0.0;
      for (int k = 0; k < kCosegDissimilarityTerms; ++k) s2 += (scale[k] * terms[k][q]) * (scale[k] * terms[k][q]);
      Dm(a, b) = Dm(b, a) = std::sqrt(s2);
    }
  return Dm;
}

// Floor of p(c | f) in the self-trained data term (the supervised pipeline's floor, supervised.h).
constexpr double kSelfTrainMinProbability = 1e-4;

// The self-trained data term (CosegOptions::DataTerm::SelfTrained): per shape, log max(p(c | f),
// 1e-4) as a faces x L matrix, from classifiers trained on the other folds' shapes and their
// `labels` (nullptr = shape not used). An empty matrix means "no self-trained term for this shape"
// (the caller then uses the Gaussians); the reason is added to notes.
std::vector<Eigen::MatrixXd> selfTrainedLogPosteriors(const std::vector<const Mesh*>& meshes,
                                                      const std::vector<FaceDescriptors>& desc,
                                                      const std::vector<const std::vector<int>*>& labels, int L,
                                                      const CosegOptions& o, std::vector<std::string>& notes,
                                                      const RunControl& control) {
  const std::size_t S = meshes.size();
  std::vector<Eigen::MatrixXd> out(S);
  std::vector<std::size_t> usable;
  for (std::size_t i = 0; i < S; ++i)
    if (labels[i] && meshes[i] && desc[i].values.rows() == meshes[i]->numFaces() && desc[i].values.rows() > 0)
      usable.push_back(i);
  if (usable.size() < 2) {
    notes.push_back("self-trained data term needs 2 shapes with descriptors: Gaussian data term used");
    return out;
  }
  // Seeded fold assignment, with our own Fisher-Yates draws (std::shuffle's use of the engine is
  // left to the library, so it could differ between standard libraries).
  std::mt19937_64 rng(o.seed * 0x9E3779B97F4A7C15ull + 0x5E1F7);
  for (std::size_t k = usable.size(); k > 1; --k) std::swap(usable[k - 1], usable[rng() % k]);
  const int folds = std::min(o.selfTrainFolds, static_cast<int>(usable.size()));
  std::vector<std::string> vocabulary(L);
  for (int c = 0; c < L; ++c) vocabulary[c] = "c" + std::to_string(c);
  std::vector<Labeling> labelings(S);
  for (std::size_t i : usable) {
    labelings[i].names = vocabulary;
    for (int c = 0; c < L; ++c) labelings[i].colours.push_back(defaultLabelColour(c));
    labelings[i].faceLabels = *labels[i];
  }
  SupervisedTrainOptions to;
  to.descriptors = o.selfTrainDescriptors;
  to.labelBoost = o.selfTrainBoost;
  to.maxFacesPerShape = o.selfTrainFacesPerShape;
  to.trainPairClassifier = false;
  to.labelContext = false;
  to.seed = o.seed;
  const double logFloor = std::log(kSelfTrainMinProbability);
  for (int k = 0; k < folds; ++k) {
    std::vector<TrainingShape> train;
    std::vector<FaceDescriptors> trainDesc;
    std::vector<std::size_t> test;
    for (std::size_t j = 0; j < usable.size(); ++j) {
      const std::size_t i = usable[j];
      if (static_cast<int>(j % folds) == k) {
        test.push_back(i);
      } else {
        train.push_back({meshes[i]->name(), meshes[i], &labelings[i]});
        trainDesc.push_back(desc[i]);
      }
    }
    SupervisedModel model;
    try {
      model = trainSupervised(train, vocabulary, to, std::move(trainDesc),
                              control.sub(double(k) / folds, double(k + 1) / folds))
                  .model;
    } catch (const InvalidInput& e) {
      notes.push_back("self-trained data term, fold " + std::to_string(k + 1) + ": " + e.what() +
                      ": Gaussian data term for its " + std::to_string(test.size()) + " shapes");
      continue;
    }
    std::vector<int> clusterOf(model.labels.size());
    for (std::size_t m = 0; m < model.labels.size(); ++m) clusterOf[m] = std::stoi(model.labels[m].substr(1));
    for (std::size_t i : test) {
      const Eigen::MatrixXd P = labelProbabilities(model, desc[i]);
      Eigen::MatrixXd lp = Eigen::MatrixXd::Constant(P.rows(), L, logFloor);
      for (std::size_t m = 0; m < clusterOf.size(); ++m)
        lp.col(clusterOf[m]) = P.col(static_cast<Eigen::Index>(m)).array().max(kSelfTrainMinProbability).log();
      out[i] = std::move(lp);
    }
  }
  return out;
}

// Candidate BG (CosegOptions::baggingRounds): evidence accumulation over seeded subsets ("bags") of the
// shapes. Each bag runs the default stage 3 on its own segments (Dm restricted to them, the diffusion
// map with sigma chosen from the bag, centroid linkage with the size rule); the co-association of two
// segments is the share of the bags holding both that put them in one cluster, and the final grouping
// is average linkage on 1 - co-association with the same size rule. A bag with fewer than
// max(3, L) segments is skipped. Deterministic for a seed (own Fisher-Yates draws).
std::vector<int> baggedGrouping(const Eigen::MatrixXd& Dm, const std::vector<int>& segmentShape, int L,
                                const CosegOptions& o, const RunControl& control, int* bagsUsed) {
  const int n = static_cast<int>(Dm.rows());
  std::vector<int> shapes = segmentShape;
  std::sort(shapes.begin(), shapes.end());
  shapes.erase(std::unique(shapes.begin(), shapes.end()), shapes.end());
  const int numShapes = static_cast<int>(shapes.size());
  const int bagShapes =
      std::clamp(static_cast<int>(std::ceil(o.baggingFraction * numShapes - 1e-9)), 1, std::max(1, numShapes));
  const int maxShape = shapes.empty() ? 0 : shapes.back();
  Eigen::MatrixXd together = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd both = Eigen::MatrixXd::Zero(n, n);
  *bagsUsed = 0;
  for (int b = 0; b < o.baggingRounds; ++b) {
    control.throwIfCancelled();
    std::seed_seq seq{static_cast<std::uint32_t>(o.seed), static_cast<std::uint32_t>(o.seed >> 32),
                      static_cast<std::uint32_t>(b)};
    std::mt19937_64 rng(seq);
    std::vector<int> order = shapes;
    for (std::size_t k = order.size(); k > 1; --k) std::swap(order[k - 1], order[rng() % k]);
    std::vector<char> inBag(maxShape + 1, 0);
    for (int k = 0; k < bagShapes; ++k) inBag[order[k]] = 1;
    std::vector<int> idx;
    for (int a = 0; a < n; ++a)
      if (inBag[segmentShape[a]]) idx.push_back(a);
    const int m = static_cast<int>(idx.size());
    if (m < std::max(3, L)) continue;
    Eigen::MatrixXd sub(m, m);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) sub(i, j) = Dm(idx[i], idx[j]);
    DiffusionMapOptions dm = o.diffusion;
    dm.dimensions = std::min(dm.dimensions, m - 1);
    const DiffusionMapResult emb = diffusionMap(sub, dm, control);
    const int minSize = std::max(1, static_cast<int>(std::floor(o.minClusterFraction * m)));
    const std::vector<int> lab = agglomerativeCentroidClustering(emb.coordinates, L, std::min(minSize, m / L)).labels;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) {
        both(idx[i], idx[j]) += 1.0;
        if (lab[i] == lab[j]) together(idx[i], idx[j]) += 1.0;
      }
    ++*bagsUsed;
  }
  Eigen::MatrixXd distance(n, n);
  for (int a = 0; a < n; ++a)
    for (int c = 0; c < n; ++c)
      distance(a, c) = a == c ? 0.0 : 1.0 - (both(a, c) > 0.0 ? together(a, c) / both(a, c) : 0.0);
  const int minSize = std::max(1, static_cast<int>(std::floor(o.minClusterFraction * n)));
  return agglomerativeAverageClustering(distance, L, std::min(minSize, n / L)).labels;
}

// The 1st and 99th percentiles of v (reordered), the range of the set-wide segment histograms.
// Pre: v not empty.
std::pair<double, double> percentileRange(std::vector<double>& v) {
  const std::size_t k1 = v.size() / 100, k99 = std::min(v.size() - 1, v.size() * 99 / 100);
  std::nth_element(v.begin(), v.begin() + k1, v.end());
  const double lo = v[k1];
  std::nth_element(v.begin(), v.begin() + k99, v.end());
  return {lo, v[k99]};
}

// Area-weighted histogram of value(f) over `faces`, `bins` bins over [lo, hi] (values outside go to
// the end bins; a face of zero area still counts a little, so no histogram of a segment is empty).
template <typename Value>
Eigen::VectorXd areaHistogram(const std::vector<int>& faces, const Eigen::VectorXd& area, double lo, double hi,
                              int bins, Value value) {
  Eigen::VectorXd h = Eigen::VectorXd::Zero(bins);
  const double width = hi > lo ? hi - lo : 1.0;
  for (int f : faces) {
    const double x = (value(f) - lo) / width;
    h[std::clamp(static_cast<int>(x * bins), 0, bins - 1)] += std::max(area[f], 1e-300);
  }
  return h;
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class F>
void forEachShape(std::size_t n, bool parallel, F&& f) {
  if (parallel) {
    // Grain 1: shapes are few and uneven in size.
    tbb::parallel_for(std::size_t(0), n, std::size_t(1), [&](std::size_t i) { f(i); });
  } else {
    for (std::size_t i = 0; i < n; ++i) f(i);
  }
}

// t steps of a lazy random walk on the dual graph: x <- (x + P x) / 2 with P_uv proportional to
// edge length * exp(-|d_u - d_v|^2 / (2 h^2)) (the descriptor affinity keeps the walk from
// crossing part boundaries, where the descriptors jump).
Eigen::MatrixXd diffuseDescriptors(const Mesh& mesh, const Eigen::MatrixXd& D, int t, double h) {
  const FaceAdjacency& adj = mesh.adjacency();
  const int F = mesh.numFaces();
  std::vector<double> w(adj.neighbours.size());
  for (int u = 0; u < F; ++u)
    for (int k = adj.offsets[u]; k < adj.offsets[u + 1]; ++k) {
      const int v = adj.neighbours[k];
      w[k] = adj.edgeLength[k] * std::exp(-(D.row(u) - D.row(v)).squaredNorm() / (2.0 * h * h));
    }
  Eigen::MatrixXd X = D, Y(D.rows(), D.cols());
  for (int step = 0; step < t; ++step) {
    for (int u = 0; u < F; ++u) {
      double s = 0.0;
      Eigen::RowVectorXd acc = Eigen::RowVectorXd::Zero(D.cols());
      for (int k = adj.offsets[u]; k < adj.offsets[u + 1]; ++k) {
        s += w[k];
        acc += w[k] * X.row(adj.neighbours[k]);
      }
      Y.row(u) = s > 0.0 ? Eigen::RowVectorXd(0.5 * X.row(u) + 0.5 * acc / s) : Eigen::RowVectorXd(X.row(u));
    }
    X.swap(Y);
  }
  return X;
}

// Candidate segments are cached next to the descriptors: they depend on the mesh, the descriptor
// options and the segmentation options, not on L, so re-running with another L skips stage 2.
std::filesystem::path segmentCachePath(const std::filesystem::path& folder, const Mesh& mesh, const CosegOptions& o,
                                       const CosegFaceDescriptorOptions& d) {
  Hasher h;
  h.text("coseg-segments").value(std::uint32_t{1}).value(mesh.contentHash()).value(mesh.numFaces());
  h.value(d.hash());
  h.value(o.segmentationDiffusionTime)
      .value(o.segmentationAffinity)
      .value(o.meanShiftBandwidth)
      .value(o.minSegmentArea);
  h.value(o.maxSegmentsPerShape);
  char name[64];
  std::snprintf(name, sizeof name, "coseg-seg-%016llx.bin", static_cast<unsigned long long>(h.digest()));
  return folder / name;
}

std::optional<std::vector<int>> loadSegments(const std::filesystem::path& path, int numFaces) {
  const std::optional<std::string> file = readFileIfPresent(path);
  if (!file) return std::nullopt;
  const std::string& data = *file;
  if (data.size() != 4 * (static_cast<std::size_t>(numFaces) + 1)) return std::nullopt;
  std::int32_t F;
  std::memcpy(&F, data.data(), 4);
  if (F != numFaces) return std::nullopt;
  std::vector<int> seg(numFaces);
  std::memcpy(seg.data(), data.data() + 4, 4 * static_cast<std::size_t>(numFaces));
  // Valid ids 0..k-1, every id used.
  int k = 0;
  for (int s : seg) {
    if (s < 0 || s >= numFaces) return std::nullopt;
    k = std::max(k, s + 1);
  }
  std::vector<char> used(k, 0);
  for (int s : seg) used[s] = 1;
  if (std::find(used.begin(), used.end(), 0) != used.end()) return std::nullopt;
  return seg;
}

void storeSegments(const std::filesystem::path& path, const std::vector<int>& seg) {
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  const std::int32_t F = static_cast<std::int32_t>(seg.size());
  writeFileAtomically(
      path,
      [&](std::ostream& os) {
        os.write(reinterpret_cast<const char*>(&F), 4);
        os.write(reinterpret_cast<const char*>(seg.data()), 4 * static_cast<std::streamsize>(seg.size()));
      },
      true);
}

// Candidate FMA's point maps of a whole set (CosegRun::mapAffinity): per used shape, why it has no map ("" = it has
// them); per ordered pair (si, sj) of the shapes with maps, si != sj, in the order of the set, the source sample
// (of si) each target sample (of sj) goes to, and the map's coverage.
struct SetPointMaps {
  std::vector<std::string> failure;
  std::vector<std::vector<int>> targetToSource;  // [si * M + sj]
  std::vector<double> coverage;                  // [si * M + sj]
};

constexpr char kPointMapsMagic[8] = {'P', 'S', 'F', 'M', 'A', 'P', 'S', '1'};

// Every input of the maps: the used shapes' meshes and drawn faces (they carry the seed), the basis, signature and
// map options.
std::uint64_t pointMapsKey(const std::vector<std::size_t>& used, const std::vector<Mesh>& meshes,
                           const std::vector<std::vector<int>>& drawn, const CosegOptions& o) {
  Hasher h;
  h.text("coseg-point-maps").value(std::uint32_t{1}).value(used.size());
  for (std::size_t i : used) {
    h.value(meshes[i].contentHash()).value(meshes[i].numFaces()).value(drawn[i].size());
    h.bytes(drawn[i].data(), drawn[i].size() * sizeof(int));
  }
  h.value(o.mapBasis.numEigenpairs).value(o.mapBasis.mollifyFactor).value(o.mapBasis.shift);
  h.value(o.mapOptions.initialSize).value(o.mapOptions.finalSize).value(o.mapOptions.step);
  h.value(o.mapOptions.commutativityWeight);
  h.text("wks-100-7");  // waveKernelSignature's defaults, as mapAffinity calls it
  // The even draw's samples weigh their Voronoi areas, not their faces' (the random draw's key is as before it existed,
  // so its cached maps stay valid).
  if (o.mapDraw == CosegOptions::MapDraw::Even) h.text("even-draw-voronoi-weights");
  return h.digest();
}

std::filesystem::path pointMapsPath(const std::filesystem::path& folder, std::uint64_t key) {
  char name[64];
  std::snprintf(name, sizeof name, "coseg-maps-%016llx.bin", static_cast<unsigned long long>(key));
  return folder / name;
}

// Layout: magic[8], key u64, U u32 (used shapes), per used shape a u32 length and that many bytes of its failure,
// then per ordered pair of the shapes with maps a coverage f64 and the target's samples' source ids i32[samples].
// nullopt when absent, foreign, truncated, or not consistent with the drawn faces.
std::optional<SetPointMaps> loadPointMaps(const std::filesystem::path& folder, std::uint64_t key,
                                          const std::vector<std::size_t>& used,
                                          const std::vector<std::vector<int>>& drawn) {
  const std::optional<std::string> file = readFileIfPresent(pointMapsPath(folder, key));
  if (!file) return std::nullopt;
  const std::string& data = *file;
  std::size_t at = 0;
  const auto read = [&](void* out, std::size_t bytes) {
    if (data.size() - at < bytes) return false;
    std::memcpy(out, data.data() + at, bytes);
    at += bytes;
    return true;
  };
  char magic[8];
  std::uint64_t k = 0;
  std::uint32_t U = 0;
  if (!read(magic, 8) || std::memcmp(magic, kPointMapsMagic, 8) != 0 || !read(&k, 8) || k != key || !read(&U, 4) ||
      U != used.size())
    return std::nullopt;
  SetPointMaps m;
  std::vector<std::size_t> ok;
  for (std::size_t u = 0; u < used.size(); ++u) {
    std::uint32_t len = 0;
    if (!read(&len, 4) || data.size() - at < len) return std::nullopt;
    m.failure.emplace_back(data.data() + at, len);
    at += len;
    if (m.failure.back().empty()) ok.push_back(used[u]);
  }
  const std::size_t M = ok.size();
  m.targetToSource.assign(M * M, {});
  m.coverage.assign(M * M, 0.0);
  for (std::size_t pair = 0; pair < M * M; ++pair) {
    const std::size_t si = pair / M, sj = pair % M;
    if (si == sj) continue;
    const std::size_t sources = drawn[ok[si]].size(), targets = drawn[ok[sj]].size();
    std::vector<int>& t = m.targetToSource[pair];
    t.resize(targets);
    if (!read(&m.coverage[pair], 8) || !(m.coverage[pair] >= 0.0 && m.coverage[pair] <= 1.0) ||
        !read(t.data(), 4 * targets))
      return std::nullopt;
    for (int p : t)
      if (p < 0 || static_cast<std::size_t>(p) >= sources) return std::nullopt;
  }
  if (at != data.size()) return std::nullopt;
  return m;
}

void storePointMaps(const std::filesystem::path& folder, std::uint64_t key, const SetPointMaps& m) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw IoError(folder.string(), "cannot create cache folder: " + ec.message());
  writeFileAtomically(
      pointMapsPath(folder, key),
      [&](std::ostream& os) {
        os.write(kPointMapsMagic, 8);
        os.write(reinterpret_cast<const char*>(&key), 8);
        const auto U = static_cast<std::uint32_t>(m.failure.size());
        os.write(reinterpret_cast<const char*>(&U), 4);
        std::size_t M = 0;
        for (const std::string& f : m.failure) {
          const auto len = static_cast<std::uint32_t>(f.size());
          os.write(reinterpret_cast<const char*>(&len), 4);
          os.write(f.data(), len);
          M += f.empty();
        }
        for (std::size_t pair = 0; pair < M * M; ++pair) {
          if (pair / M == pair % M) continue;
          os.write(reinterpret_cast<const char*>(&m.coverage[pair]), 8);
          os.write(reinterpret_cast<const char*>(m.targetToSource[pair].data()),
                   4 * static_cast<std::streamsize>(m.targetToSource[pair].size()));
        }
      },
      true);
}

}  // namespace

std::vector<int> cosegPerObjectSegmentation(const Mesh& mesh, const Eigen::MatrixXd& D, const CosegOptions& o) {
  validate(o);
  if (D.rows() != mesh.numFaces() || D.cols() != kCosegFaceDescriptors)
    throw InvalidInput("per-object segmentation: descriptors do not fit the mesh");
  const Eigen::MatrixXd X = diffuseDescriptors(mesh, D, o.segmentationDiffusionTime, o.segmentationAffinity);
  MeanShiftOptions ms;
  ms.bandwidthFraction = o.meanShiftBandwidth;
  const MeanShiftResult r = meanShift(X, mesh.faceAreas(), ms);
  return mergeSmallSegments(mesh, splitByConnectivity(mesh, r.labels), o.minSegmentArea, o.maxSegmentsPerShape);
}

namespace {
// The working state of one run of the pipeline (stages 1-5) over the set, with each stage a member
// function that run() calls in order. A plain record, not a class with invariants: each field is
// what one stage computes for the later ones, named as in the thesis where it has a name there.
struct CosegRun {
  CosegRun(const std::vector<CosegInputShape>& input, const CosegOptions& o, const RunControl& control)
      : input(input),
        o(o),
        control(control),
        S(input.size()),
        stageClock(std::chrono::steady_clock::now()),
        normalized(S),
        faceDesc(S),
        errors(S),
        cache(o.cacheFolder),
        cachePtr(o.cacheFolder.empty() ? nullptr : &cache) {
    res.shapes.resize(S);
  }
  CosegRun(const CosegRun&) = delete;  // cachePtr points into the object
  CosegRun& operator=(const CosegRun&) = delete;

  CosegResult run() {
    checkInput();
    faceDescriptorStage();
    positionStage();
    segmentationStage();
    segmentDescriptorStage();
    clusteringStage();
    richModelStage();
    modelStage();
    refinementStage();
    return std::move(res);
  }

  void endStage(const char* name) {
    res.timings.push_back({name, secondsSince(stageClock)});
    stageClock = std::chrono::steady_clock::now();
  }
  void checkInput();              // skip what cannot be processed, warn about what the descriptors tolerate
  void faceDescriptorStage();     // stage 1, after the scale normalisation and the optional co-alignment
  void positionStage();           // stage 1: the co-aligned face positions (positionFeatures)
  void segmentationStage();       // stage 2
  void segmentDescriptorStage();  // stage 3: the segment descriptors of the whole set
  void clusteringStage();         // stage 3: eq. 4.3-4.6 and the clustering, or the guided propagation
  void richModelStage();          // stage 4: the principal components of the supervised columns (RG)
  void modelStage();              // stage 4
  void refinementStage();         // stage 5
  void computeSelfDescriptors(double from, double to, const char* useName, const char* fallback);
  const CoalignResult& coalign(const std::vector<const Mesh*>& meshes, const std::vector<std::size_t>& ids,
                               const RunControl& c);
  Eigen::MatrixXd dissimilarities(bool balance, std::array<double, kCosegDissimilarityTerms>* medians) const;
  std::vector<int> propagate(const Eigen::MatrixXd& Dm) const;
  Eigen::MatrixXd mapAffinity();
  std::vector<int> mergeOverclusters(const std::vector<int>& cluster, int K, const Eigen::MatrixXd& coordinates);
  void fitModels(std::vector<int> CosegShapeResult::*labelsOf);
  void adaptModelsToShapes(std::vector<int> CosegShapeResult::*labelsOf);
  Eigen::MatrixXd modelLogPosteriors(std::size_t shape) const;
  void trainSelf(std::vector<int> CosegShapeResult::*labelsOf, const RunControl& c);
  void refineAll(const RunControl& refControl);

  const std::vector<CosegInputShape>& input;
  const CosegOptions& o;
  const RunControl& control;
  const std::size_t S;
  CosegResult res;
  std::chrono::steady_clock::time_point stageClock;
  bool guided = false;  // some shape carries example labels
  // Stages 1-2, per shape.
  std::vector<Mesh> normalized;  // unit area
  std::vector<Eigen::MatrixXd> faceDesc;
  std::vector<std::string> errors;
  CosegDescriptorCache cache;
  const CosegDescriptorCache* cachePtr;  // null: no cache folder
  std::vector<CosegFaceDescriptorOptions> shapeOpt;
  std::vector<FaceDescriptors> selfDesc;   // the supervised descriptors, when a variant needs them
  std::optional<CoalignResult> alignment;  // coalign(): the last alignment, of the shapes alignedIds
  std::vector<std::size_t> alignedIds;
  // The features of stages 4-5 when a variant adds to the face descriptors, per used shape: [face
  // descriptors | co-aligned position (positionFeatures) | principal components (richModelDimensions)];
  // empty when both are off or failed (then faceDesc is used).
  std::vector<Eigen::MatrixXd> modelDesc;
  const Eigen::MatrixXd& modelFeatures(std::size_t i) const { return modelDesc.empty() ? faceDesc[i] : modelDesc[i]; }
  // Stage 3, per segment of the set.
  std::vector<CosegSegmentDescriptor> segDesc;
  std::vector<std::vector<std::vector<int>>> segFaces;                      // [shape][segment] -> faces
  std::vector<std::vector<Eigen::VectorXd>> richHist;                       // SegmentFeatures::Supervised
  std::vector<std::array<Eigen::VectorXd, kCosegFaceDescriptors>> context;  // segmentContext
  std::vector<std::array<Eigen::VectorXd, 3>> positionHist;                 // positionFeatures
  int n = 0;                                                                // segments of the set
  int usedShapes = 0;
  int L = 0;                      // clusters
  std::vector<int> exampleLabel;  // guided mode, per segment (-1 = none)
  // Stages 4-5.
  std::vector<GaussianMixture> models;
  std::vector<char> haveModel;
  std::vector<std::vector<Eigen::VectorXd>> modelShift;  // shapeAdaptedModels: [shape][class] translation (empty: none)
  std::vector<Eigen::MatrixXd> selfLogP;
};

// Candidate CM: the K clusters of the set's segments merged down to L where they meet without a crease.
std::vector<int> CosegRun::mergeOverclusters(const std::vector<int>& cluster, int K,
                                             const Eigen::MatrixXd& coordinates) {
  std::vector<std::vector<int>> faceCluster(S);
  std::vector<const Mesh*> meshes(S, nullptr);
  std::vector<const std::vector<int>*> labels(S, nullptr);
  int g = 0;
  for (std::size_t i = 0; i < S; ++i) {
    const CosegShapeResult& sr = res.shapes[i];
    if (!sr.used) continue;
    faceCluster[i].resize(sr.segments.size());
    for (std::size_t f = 0; f < sr.segments.size(); ++f) faceCluster[i][f] = cluster[g + sr.segments[f]];
    g += sr.numSegments;
    meshes[i] = &normalized[i];
    labels[i] = &faceCluster[i];
  }
  Eigen::MatrixXd centroids = Eigen::MatrixXd::Zero(K, coordinates.cols());
  Eigen::VectorXd counts = Eigen::VectorXd::Zero(K);
  for (int s = 0; s < n; ++s) {
    centroids.row(cluster[s]) += coordinates.row(s);
    counts[cluster[s]] += 1.0;
  }
  for (int c = 0; c < K; ++c)
    if (counts[c] > 0.0) centroids.row(c) /= counts[c];
  const std::vector<int> map =
      mergeClustersAcrossSmoothBorders(meshes, labels, K, L, centroids, counts.cwiseMax(1.0), o.overclusterBorderShare);
  std::vector<int> merged(cluster.size());
  for (std::size_t s = 0; s < cluster.size(); ++s) merged[s] = map[cluster[s]];
  res.notes.push_back("stage 3: " + std::to_string(K) + " clusters merged to " + std::to_string(L) +
                      " across borders that are not creases");
  return merged;
}

void CosegRun::checkInput() {
  // Input checks: skip what cannot be processed, warn about what the descriptors tolerate.
  for (std::size_t i = 0; i < S; ++i) {
    CosegShapeResult& sr = res.shapes[i];
    sr.name = input[i].name;
    const Mesh* m = input[i].mesh;
    if (!m) {
      sr.status = "skipped: " + (input[i].loadError.empty() ? std::string("mesh not loaded") : input[i].loadError);
      continue;
    }
    if (!m->hasSurface()) {
      sr.status = "skipped: mesh has no faces or zero area";
      continue;
    }
    if (m->numComponents() > 1)
      sr.warnings.push_back(std::to_string(m->numComponents()) +
                            " connected components (the base distance is continued across the gaps)");
    if (!m->boundaryLoops().empty())
      sr.warnings.push_back(std::to_string(m->boundaryLoops().size()) + " boundary loops (holes: SDF rays may escape)");
    int degenerate = 0;
    for (int f = 0; f < m->numFaces(); ++f)
      if (m->faceNormals().row(f).squaredNorm() < 0.5) ++degenerate;
    if (degenerate)
      sr.warnings.push_back(std::to_string(degenerate) + " degenerate faces (descriptors filled from neighbours)");
    sr.used = true;
    sr.status = "ok";
    if (const std::vector<int>* ex = input[i].exampleLabels) {
      bool fits = static_cast<int>(ex->size()) == m->numFaces(), any = false;
      for (int l : *ex) {
        fits = fits && l >= -1 && l < o.numLabels;
        any = any || l >= 0;
      }
      if (!fits)
        sr.warnings.push_back("example labels ignored: they need one id in [-1, " + std::to_string(o.numLabels) +
                              ") per face (" + std::to_string(ex->size()) + " given for " +
                              std::to_string(m->numFaces()) + " faces)");
      else if (!any)
        sr.warnings.push_back("example labels ignored: no face is labelled");
      sr.example = fits && any;
    }
  }
  guided = std::any_of(res.shapes.begin(), res.shapes.end(),
                       [](const CosegShapeResult& sr) { return sr.used && sr.example; });
  res.guided = guided;
}

void CosegRun::faceDescriptorStage() {
  // Stage 1 per shape. Meshes are scale-normalised (unit area) first: the descriptors are
  // scale-free already, but the SDF and PCA see the same units across the set.
  CosegFaceDescriptorOptions dopt = o.descriptors;
  dopt.sdf.seed = o.seed;
  shapeOpt.assign(S, dopt);
  std::atomic<std::size_t> done{0};
  const RunControl descControl = control.sub(0.0, 0.7);
  forEachShape(S, o.parallel, [&](std::size_t i) {
    if (!res.shapes[i].used) return;
    try {
      NormalizeOptions no;
      no.scale = ScaleMode::UnitArea;
      normalized[i] = normalizeMesh(*input[i].mesh, no).mesh;
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
  });
  // Set-consistent up (see CosegOptions::coalignSet). Shapes whose own estimate fails keep theirs.
  if (o.coalignSet && dopt.set != CosegDescriptorSet::Intrinsic) {
    std::vector<const Mesh*> meshes;
    std::vector<std::size_t> ids;
    std::vector<Eigen::Vector3d> own;
    for (std::size_t i = 0; i < S; ++i) {
      // A shape without area (all faces degenerate) cannot be sampled: it keeps its own estimate.
      if (!res.shapes[i].used || !errors[i].empty() || !(normalized[i].faceAreas().sum() > 0.0)) continue;
      try {
        const Eigen::Vector3d u = cosegUpEstimate(normalized[i], dopt.upright);
        own.push_back(o.snapUpToFileAxes ? snapToAxis(u) : u);
        meshes.push_back(&normalized[i]);
        ids.push_back(i);
      } catch (const std::exception&) {
      }
    }
    if (meshes.size() >= 2) {
      try {
        const CoalignResult& al = coalign(meshes, ids, control.sub(0.0, 0.05));
        const std::vector<Eigen::Vector3d> ups = coalignedUpVectors(al, own);
        for (std::size_t k = 0; k < ids.size(); ++k) {
          shapeOpt[ids[k]].upright.method = CosegUprightMethod::Given;
          shapeOpt[ids[k]].upright.up = o.snapUpToFileAxes ? snapToAxis(ups[k]) : ups[k];
        }
      } catch (const InvalidInput& e) {
        res.notes.push_back(std::string("co-alignment failed, every shape keeps its own up: ") + e.what());
      }
    } else {
      res.notes.push_back("co-alignment needs two usable shapes: every shape keeps its own up");
    }
    endStage("co-alignment (incl. scale normalisation)");
  }
  forEachShape(S, o.parallel, [&](std::size_t i) {
    CosegShapeResult& sr = res.shapes[i];
    if (!sr.used || !errors[i].empty()) return;
    try {
      // The cache key uses the content of the input mesh (normalisation is deterministic).
      CosegFaceDescriptors d = cachedCosegFaceDescriptors(normalized[i], shapeOpt[i], cachePtr, RunControl{});
      sr.up = d.upright.up;
      descControl.throwIfCancelled();
      sr.descriptorsFromCache = d.fromCache;
      sr.filledDescriptorFaces = d.filledFaces;
      faceDesc[i] = std::move(d.values);
    } catch (const Cancelled&) {
      throw;
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
    descControl.checkpoint(++done, S, "coseg: face descriptors");
  });
  for (std::size_t i = 0; i < S; ++i)
    if (!errors[i].empty()) {
      res.shapes[i].used = false;
      res.shapes[i].status = "skipped: descriptors failed: " + errors[i];
    }
  endStage("face descriptors");
}

// coalignShapes with the run's seed and threading over `meshes` (the shapes ids of the set); each
// shape's residual and the reference are recorded in the result. Computed once per set of shapes:
// with both the set-consistent up and the position features on, the second call gets the first's
// alignment (the same shapes, seed and options give the same result). Throws what coalignShapes throws.
const CoalignResult& CosegRun::coalign(const std::vector<const Mesh*>& meshes, const std::vector<std::size_t>& ids,
                                       const RunControl& c) {
  if (alignment && alignedIds == ids) return *alignment;
  CoalignOptions co = o.coalign;
  co.seed = o.seed;
  co.parallel = o.parallel;
  alignment = coalignShapes(meshes, co, c);
  alignedIds = ids;
  for (std::size_t k = 0; k < ids.size(); ++k) res.shapes[ids[k]].coalignResidual = alignment->residual[k];
  res.coalignReference = static_cast<int>(ids[static_cast<std::size_t>(alignment->reference)]);
  return *alignment;
}

void CosegRun::positionStage() {
  if (!o.positionFeatures) return;
  std::vector<const Mesh*> meshes;
  std::vector<std::size_t> ids;
  for (std::size_t i = 0; i < S; ++i)
    if (res.shapes[i].used) {
      meshes.push_back(&normalized[i]);
      ids.push_back(i);
    }
  if (meshes.size() < 2) {
    res.notes.push_back("position features need two usable shapes: the thesis features are used");
    return;
  }
  try {
    const CoalignResult& al = coalign(meshes, ids, control.sub(0.70, 0.72));
    const std::vector<Eigen::MatrixXd> pos = coalignedFacePositions(meshes, al);
    modelDesc.assign(S, {});
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const std::size_t i = ids[k];
      modelDesc[i].resize(faceDesc[i].rows(), faceDesc[i].cols() + 3);
      modelDesc[i] << faceDesc[i], pos[k];
    }
  } catch (const InvalidInput& e) {
    modelDesc.clear();
    res.notes.push_back(std::string("co-alignment for the position features failed, the thesis features are used: ") +
                        e.what());
  }
  endStage("position features (co-alignment)");
}

void CosegRun::segmentationStage() {
  forEachShape(S, o.parallel, [&](std::size_t i) {
    CosegShapeResult& sr = res.shapes[i];
    if (!sr.used) return;
    try {
      std::filesystem::path cachePath;
      if (cachePtr) {
        cachePath = segmentCachePath(o.cacheFolder, normalized[i], o, shapeOpt[i]);
        if (auto seg = loadSegments(cachePath, normalized[i].numFaces())) sr.segments = std::move(*seg);
      }
      if (sr.segments.empty()) {
        sr.segments = cosegPerObjectSegmentation(normalized[i], faceDesc[i], o);
        if (cachePtr) storeSegments(cachePath, sr.segments);
      }
      // Not cached: the cached stage-2 segments stay those of the thesis pipeline.
      if (o.mergeOppositeSides) sr.segments = mergeOppositeSides(normalized[i], sr.segments, o.oppositeSideShare);
      sr.numSegments = sr.segments.empty() ? 0 : *std::max_element(sr.segments.begin(), sr.segments.end()) + 1;
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
  });
  for (std::size_t i = 0; i < S; ++i)
    if (!errors[i].empty() && res.shapes[i].used) {
      res.shapes[i].used = false;
      res.shapes[i].status = "skipped: segmentation failed: " + errors[i];
    }
  control.checkpoint(75, 100, "coseg: per-object segmentation");
  endStage("per-object segmentation");
}

// Orientation-free supervised descriptors (cached per mesh), for the self-trained data term and
// the rich segment features. They are computed on the input mesh (its faces are the normalised
// mesh's faces; every block is scale-free), so the cache is shared with the supervised commands.
// A shape whose descriptors fail keeps an empty matrix and a warning.
void CosegRun::computeSelfDescriptors(double from, double to, const char* useName, const char* fallback) {
  FaceDescriptorOptions fo = o.selfTrainDescriptors;
  if (fo.cacheDir.empty()) fo.cacheDir = o.cacheFolder;
  fo.seed = o.seed;
  selfDesc.resize(S);
  for (std::size_t i = 0; i < S; ++i) {
    if (!res.shapes[i].used) continue;
    try {
      selfDesc[i] = computeFaceDescriptors(*input[i].mesh, fo,
                                           control.sub(from + (to - from) * i / S, from + (to - from) * (i + 1) / S));
    } catch (const Cancelled&) {
      throw;
    } catch (const std::exception& e) {
      res.shapes[i].warnings.push_back(std::string(useName) + ": descriptors failed (" + e.what() + "): " + fallback);
    }
  }
}

void CosegRun::segmentDescriptorStage() {
  // Stage 3: segment descriptors of the whole set.
  segFaces.assign(S, {});
  for (std::size_t i = 0; i < S; ++i) {
    const CosegShapeResult& sr = res.shapes[i];
    if (!sr.used) continue;
    segFaces[i].resize(sr.numSegments);
    for (int f = 0; f < normalized[i].numFaces(); ++f) segFaces[i][sr.segments[f]].push_back(f);
    for (int s = 0; s < sr.numSegments; ++s) {
      segDesc.push_back(computeCosegSegmentDescriptor(normalized[i], faceDesc[i], segFaces[i][s], o.histogramBins));
      res.segmentShape.push_back(static_cast<int>(i));
    }
  }
  n = static_cast<int>(segDesc.size());
  res.numSegments = n;
  if (n == 0) {
    std::string why;
    for (const auto& sr : res.shapes) why += " " + sr.name + ": " + sr.status + ";";
    throw InvalidInput("coseg: no usable shape in the set:" + why);
  }
  // Rich segment features (SegmentFeatures::Supervised or Both): per segment, one area-weighted histogram
  // per supervised column, over the column's 1st-99th percentile range among the set's faces. A
  // shape without descriptors gets uniform histograms (and its warning says why).
  if (o.segmentFeatures != CosegOptions::SegmentFeatures::Thesis) {
    computeSelfDescriptors(0.75, 0.78, "rich segment features", "uniform histograms used");
    int cols = 0;
    for (std::size_t i = 0; i < S; ++i)
      if (res.shapes[i].used && selfDesc[i].values.rows() == normalized[i].numFaces())
        cols = std::max(cols, selfDesc[i].dims());
    std::vector<double> lo(cols, 0.0), hi(cols, 1.0);
    for (int c = 0; c < cols; ++c) {
      std::vector<double> v;
      for (std::size_t i = 0; i < S; ++i)
        if (res.shapes[i].used && selfDesc[i].values.rows() == normalized[i].numFaces() && selfDesc[i].dims() == cols)
          for (Eigen::Index f = 0; f < selfDesc[i].values.rows(); ++f) v.push_back(selfDesc[i].values(f, c));
      if (!v.empty()) std::tie(lo[c], hi[c]) = percentileRange(v);
    }
    const int bins = o.histogramBins;
    for (std::size_t i = 0; i < S; ++i) {
      const CosegShapeResult& sr = res.shapes[i];
      if (!sr.used) continue;
      const bool have = selfDesc[i].values.rows() == normalized[i].numFaces() && selfDesc[i].dims() == cols;
      const Eigen::VectorXd& area = normalized[i].faceAreas();
      for (int s = 0; s < sr.numSegments; ++s) {
        std::vector<Eigen::VectorXd> h(cols, Eigen::VectorXd::Constant(bins, 1.0));
        if (have)
          for (int c = 0; c < cols; ++c)
            h[c] = areaHistogram(segFaces[i][s], area, lo[c], hi[c], bins,
                                 [&](int f) { return selfDesc[i].values(f, c); });
        richHist.push_back(std::move(h));
      }
    }
  }
  // Candidate CTX (CosegOptions::segmentContext): per set segment, the context histograms.
  if (o.segmentContext) {
    int g = 0;
    for (std::size_t i = 0; i < S; ++i) {
      const CosegShapeResult& sr = res.shapes[i];
      if (!sr.used) continue;
      const std::vector<CosegSegmentDescriptor> own(segDesc.begin() + g, segDesc.begin() + g + sr.numSegments);
      for (auto& h : segmentContextHistograms(normalized[i], sr.segments, own)) context.push_back(std::move(h));
      g += sr.numSegments;
    }
  }
  // Candidate POS (CosegOptions::positionFeatures): per set segment, the histograms of its faces'
  // co-aligned coordinates, each over the coordinate's 1st-99th percentile among the set's faces.
  if (!modelDesc.empty()) {
    std::array<double, 3> lo{}, hi{};
    for (int k = 0; k < 3; ++k) {
      std::vector<double> v;
      for (std::size_t i = 0; i < S; ++i)
        if (res.shapes[i].used) {
          const Eigen::MatrixXd& X = modelDesc[i];
          for (Eigen::Index f = 0; f < X.rows(); ++f) v.push_back(X(f, kCosegFaceDescriptors + k));
        }
      std::tie(lo[k], hi[k]) = percentileRange(v);
    }
    const int bins = o.histogramBins;
    for (std::size_t i = 0; i < S; ++i) {
      const CosegShapeResult& sr = res.shapes[i];
      if (!sr.used) continue;
      const Eigen::VectorXd& area = normalized[i].faceAreas();
      for (int s = 0; s < sr.numSegments; ++s) {
        std::array<Eigen::VectorXd, 3> h;
        for (int k = 0; k < 3; ++k)
          h[k] = areaHistogram(segFaces[i][s], area, lo[k], hi[k], bins,
                               [&](int f) { return modelDesc[i](f, kCosegFaceDescriptors + k); });
        positionHist.push_back(std::move(h));
      }
    }
  }
  usedShapes = 0;
  for (const auto& sr : res.shapes) usedShapes += sr.used ? 1 : 0;
  for (auto& sr : res.shapes)
    if (sr.used && sr.numSegments < o.numLabels)
      sr.warnings.push_back("fewer candidate segments (" + std::to_string(sr.numSegments) + ") than labels (" +
                            std::to_string(o.numLabels) + ")");
  endStage("segment descriptors");
}

// eq. 4.3 of every pair of segments, with the extra terms of CTX, POS and RSB when they are on.
Eigen::MatrixXd CosegRun::dissimilarities(bool balance, std::array<double, kCosegDissimilarityTerms>* medians) const {
  const bool replace = o.segmentFeatures == CosegOptions::SegmentFeatures::Supervised && !richHist.empty();
  Eigen::MatrixXd Dm = segmentDissimilarities(segDesc, balance, medians, replace ? &richHist : nullptr);
  // Extra EMD terms (context of CTX, positions of POS, the rich block of RSB):
  // D' = sqrt(D^2 + weight x sum of EMD^2).
  auto addTerms = [&](const auto& hist, double weight) {
    if (hist.empty()) return;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        Dm(a, b) = Dm(b, a) = std::sqrt(addSquaredEmds(Dm(a, b) * Dm(a, b), hist[a], hist[b], weight));
  };
  addTerms(context, 1.0);
  addTerms(positionHist, 1.0);
  // RSB: the 70 columns together weigh as much as the thesis's three histogram terms.
  if (o.segmentFeatures == CosegOptions::SegmentFeatures::Both && !richHist.empty())
    addTerms(richHist, kCosegFaceDescriptors / static_cast<double>(std::max<std::size_t>(1, richHist.front().size())));
  return Dm;
}

// Candidate LRR's segment feature vectors, one column per segment (CosegOptions::Clustering::Subspace):
// per face descriptor the cumulative histogram / sqrt(bins), then a_i, then g_i. The 1-D EMD of eq. 4.3 is
// the mean absolute difference of two cumulative histograms; these columns differ by its root-mean-square
// counterpart, so the scales of the five terms stay eq. 4.3's.
Eigen::MatrixXd segmentFeatureColumns(const std::vector<CosegSegmentDescriptor>& segDesc) {
  Eigen::Index rows = 4;
  for (const Eigen::VectorXd& h : segDesc.front().histograms) rows += h.size();
  Eigen::MatrixXd X(rows, static_cast<Eigen::Index>(segDesc.size()));
  for (std::size_t s = 0; s < segDesc.size(); ++s) {
    const CosegSegmentDescriptor& sd = segDesc[s];
    Eigen::Index r = 0;
    for (const Eigen::VectorXd& h : sd.histograms) {
      const double mass = h.sum();
      const double scale = 1.0 / std::sqrt(static_cast<double>(h.size()));
      double cumulative = 0.0;
      for (Eigen::Index k = 0; k < h.size(); ++k) {
        cumulative += mass > 0.0 ? h[k] / mass : 0.0;
        X(r++, static_cast<Eigen::Index>(s)) = cumulative * scale;
      }
    }
    X(r++, static_cast<Eigen::Index>(s)) = sd.areaFraction;
    for (int k = 0; k < 3; ++k) X(r++, static_cast<Eigen::Index>(s)) = sd.geometry[k];
  }
  return X;
}

void CosegRun::clusteringStage() {
  // Diffusion map of all segments, then clustering.
  // Guided: the label ids are the examples', so L is never reduced.
  L = guided ? o.numLabels : std::min(o.numLabels, n);
  if (L < o.numLabels)
    res.notes.push_back("only " + std::to_string(n) + " segments in the set: L reduced from " +
                        std::to_string(o.numLabels) + " to " + std::to_string(L));
  std::vector<int> cluster(n, 0);
  // Guided mode: each example segment's area-majority example label (-1 = none of its faces labelled).
  exampleLabel.assign(n, -1);
  if (guided) {
    int g = 0;
    for (std::size_t i = 0; i < S; ++i) {
      const CosegShapeResult& sr = res.shapes[i];
      if (!sr.used) continue;
      if (sr.example) {
        const std::vector<int>& ex = *input[i].exampleLabels;
        for (int s = 0; s < sr.numSegments; ++s) {
          std::vector<double> area(L, 0.0);
          for (int f : segFaces[i][s])
            if (ex[f] >= 0) area[ex[f]] += normalized[i].faceAreas()[f];
          const auto best = std::max_element(area.begin(), area.end());
          if (*best > 0.0) exampleLabel[g + s] = static_cast<int>(best - area.begin());
        }
      }
      g += sr.numSegments;
    }
  }
  if (n >= 3) {
    Eigen::MatrixXd Dm = dissimilarities(o.balanceDissimilarityTerms, &res.dissimilarityTermMedians);
    // Diagnostic: does a segment's nearest neighbour in another shape carry the same part? (eval)
    res.segmentNearest.assign(n, -1);
    for (int a = 0; a < n; ++a) {
      double best = std::numeric_limits<double>::infinity();
      for (int b = 0; b < n; ++b)
        if (res.segmentShape[b] != res.segmentShape[a] && Dm(a, b) < best) {
          best = Dm(a, b);
          res.segmentNearest[a] = b;
        }
    }
    DiffusionMapOptions dm = o.diffusion;
    if (o.clustering == CosegOptions::Clustering::KMeans) dm.dimensions = std::max(dm.dimensions, L);
    dm.dimensions = std::min(dm.dimensions, n - 1);
    if (o.mapAffinity && !guided) {
      dm.extraAffinity = mapAffinity();
      endStage("functional maps");
    }
    const DiffusionMapResult emb = diffusionMap(Dm, dm, control);
    res.sigma = emb.sigma;
    res.mapAffinityScale = emb.extraAffinityScale;
    res.eigenvalues = emb.eigenvalues.head(std::min<Eigen::Index>(10, emb.eigenvalues.size()));
    res.disconnectedAffinity = emb.disconnected;
    if (emb.disconnected)
      res.notes.push_back("segment affinity graph is disconnected (" + std::to_string(emb.numNearUnitEigenvalues) +
                          " eigenvalues ~1): clusters follow the components");
    res.embedding = emb.coordinates;
    endStage("diffusion map");
    const int minSize = std::max(1, static_cast<int>(std::floor(o.minClusterFraction * n)));
    Eigen::VectorXd areaWeight(n);
    for (int a = 0; a < n; ++a) areaWeight[a] = std::max(segDesc[a].areaFraction, 1e-9);
    // Area-weighted k-means++ with the run's seed: the rounding of KMeans (on the diffusion coordinates) and of
    // Spectral, Subspace and Matches (on the NJW rows of their affinity).
    auto kMeansClusters = [&](const Eigen::MatrixXd& points) {
      KMeansOptions ko;
      ko.seed = o.seed;
      return weightedKMeans(points, areaWeight, L, ko).labels;
    };
    auto spectralClusters = [&](const Eigen::MatrixXd& affinity) {
      return kMeansClusters(normalizedSpectralEmbedding(affinity, L));
    };
    if (guided) {
      cluster = propagate(Dm);
    } else if (o.clustering == CosegOptions::Clustering::KMeans) {
      cluster = kMeansClusters(emb.coordinates);
    } else if (o.clustering == CosegOptions::Clustering::Ward) {
      cluster = agglomerativeWardClustering(emb.coordinates, areaWeight, L).labels;
    } else if (o.clustering == CosegOptions::Clustering::Spectral) {
      cluster = spectralClusters(locallyScaledAffinity(Dm, std::min(o.spectralScalingNeighbour, n - 1)));
    } else if (o.clustering == CosegOptions::Clustering::Subspace) {
      // Rank L: each part class one 1-D subspace, the direction of its mean feature vector (the vectors are
      // not centred). Chosen on the pipeline test's five-octopus subset (docs/RESULTS.md, "Segments in
      // linear subspaces"), where Gavish and Donoho's threshold for the rank kept 18 of 52 values.
      SubspaceAffinityOptions so;
      so.rank = L;
      const SubspaceAffinityResult sub = subspaceAffinity(segmentFeatureColumns(segDesc), so);
      const double energy = sub.singularValues.squaredNorm();
      res.notes.push_back(
          "stage 3 (subspace): rank " + std::to_string(sub.rank) + " of " + std::to_string(sub.singularValues.size()) +
          ", " + std::to_string(100.0 * sub.singularValues.head(sub.rank).squaredNorm() / energy) + "% of the energy");
      cluster = spectralClusters(sub.affinity);
    } else if (o.clustering == CosegOptions::Clustering::Matches) {
      cluster = spectralClusters(crossGroupMatchGraph(Dm, res.segmentShape));
    } else if (o.baggingRounds > 0) {
      int bags = 0;
      cluster = baggedGrouping(Dm, res.segmentShape, L, o, control, &bags);
      res.notes.push_back("stage 3: consensus of " + std::to_string(bags) + " of " + std::to_string(o.baggingRounds) +
                          " bags of the shapes (average linkage on 1 - co-association)");
    } else {
      const int minShapes = static_cast<int>(std::ceil(o.minClusterCoverage * usedShapes - 1e-9));
      const int K = o.overclusterFactor > 1 ? std::min(n, o.overclusterFactor * L) : L;
      cluster = agglomerativeCentroidClustering(emb.coordinates, K, std::min(minSize, n / K), res.segmentShape,
                                                std::max(1, minShapes))
                    .labels;
      if (K > L) cluster = mergeOverclusters(cluster, K, emb.coordinates);
    }
    if (!guided && o.synchronizeLabels) {
      const LabelSyncResult sync =
          synchronizeGroupLabels(cluster, res.segmentShape, crossGroupMatches(Dm, res.segmentShape), areaWeight, L);
      cluster = sync.labels;
      res.syncAgreementBefore = sync.agreementBefore;
      res.syncAgreementAfter = sync.agreementAfter;
      res.syncSweeps = sync.sweeps;
      if (!sync.converged)
        res.notes.push_back("label synchronisation stopped after " + std::to_string(sync.sweeps) +
                            " sweeps without converging");
    }
  } else {
    endStage("diffusion map");
    if (guided) {
      cluster = propagate(dissimilarities(false, nullptr));
    } else {
      for (int s = 0; s < n; ++s) cluster[s] = std::min(s, L - 1);
    }
  }
  res.numLabels = L;
  res.segmentCluster = cluster;
  res.clusterSizes.assign(L, 0);
  for (int c : cluster) ++res.clusterSizes[c];
  {
    std::vector<std::set<int>> shapesOf(L);
    for (int s = 0; s < n; ++s) shapesOf[cluster[s]].insert(res.segmentShape[s]);
    res.clusterShapes.resize(L);
    for (int c = 0; c < L; ++c) {
      res.clusterShapes[c] = static_cast<int>(shapesOf[c].size());
      if (!guided && 2 * res.clusterShapes[c] < usedShapes)
        res.notes.push_back("cluster " + std::to_string(c) + " is in only " + std::to_string(res.clusterShapes[c]) +
                            " of the " + std::to_string(usedShapes) +
                            " shapes (a descriptor mode of a few shapes, or L above the parts the set shares)");
    }
  }
  {
    int g = 0;
    for (std::size_t i = 0; i < S; ++i) {
      CosegShapeResult& sr = res.shapes[i];
      if (!sr.used) continue;
      std::vector<int> clusterOfSegment(sr.numSegments);
      for (int s = 0; s < sr.numSegments; ++s) clusterOfSegment[s] = cluster[g++];
      sr.initialLabels.resize(sr.segments.size());
      for (std::size_t f = 0; f < sr.segments.size(); ++f) sr.initialLabels[f] = clusterOfSegment[sr.segments[f]];
      if (sr.example &&
          !o.exampleSegmentsOnly)  // an example keeps its own labels; its unlabelled faces take their segment's
        for (std::size_t f = 0; f < sr.segments.size(); ++f)
          if ((*input[i].exampleLabels)[f] >= 0) sr.initialLabels[f] = (*input[i].exampleLabels)[f];
      sr.refinedLabels = sr.initialLabels;
    }
  }
  control.checkpoint(80, 100, "coseg: clustering");
  endStage("clustering");
}

// Candidate FMA's map term E (CosegOptions::mapAffinity), n x n over the set's segments; see coseg.h. A shape whose
// eigenbasis fails (too few vertices, no convergence) takes no part: its rows stay zero and it is named in
// res.mapFailures. Deterministic for a seed: each shape draws its faces from its own generator, and every pair's
// map is computed on its own. The point maps do not depend on L: with a cache folder they are kept in one file per
// set (SetPointMaps), so that a re-run with another L skips the eigenbases and the maps.
Eigen::MatrixXd CosegRun::mapAffinity() {
  const int n = static_cast<int>(segDesc.size());
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(n, n);
  std::vector<int> offset(S, -1);
  std::vector<std::size_t> used;
  for (std::size_t i = 0, g = 0; i < S; ++i)
    if (res.shapes[i].used) {
      offset[i] = static_cast<int>(g);
      g += static_cast<std::size_t>(res.shapes[i].numSegments);
      used.push_back(i);
    }
  std::vector<std::vector<int>> drawn(S);
  std::vector<Eigen::VectorXd> weight(S);   // per drawn face, the area it stands for (summing to 1 per shape)
  std::vector<std::string> drawFailure(S);  // why a shape's samples have no weights (it then takes no part)
  forEachShape(used.size(), o.parallel, [&](std::size_t u) {
    const std::size_t i = used[u];
    try {
      if (o.mapDraw == CosegOptions::MapDraw::Even) {
        FaceSample sample = evenFaceSample(normalized[i], o.mapSamples);
        drawn[i] = std::move(sample.faces);
        weight[i] = std::move(sample.weights);
      } else {
        const std::uint64_t seed = o.mapSeed != 0 ? o.mapSeed : o.seed;
        std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 0xF3A9u + i);
        drawn[i] = sampleIndices(normalized[i].numFaces(), o.mapSamples, rng);
        weight[i] = sampleFaceWeights(normalized[i], drawn[i]);
      }
    } catch (const InvalidInput& e) {  // e.g. every drawn face of zero area
      drawFailure[i] = e.what();
    }
  });
  const std::uint64_t key = pointMapsKey(used, normalized, drawn, o);
  std::optional<SetPointMaps> maps;
  if (cachePtr) maps = loadPointMaps(o.cacheFolder, key, used, drawn);
  res.mapsFromCache = maps.has_value();
  if (!maps) {
    maps.emplace();
    maps->failure.assign(used.size(), "");
    std::vector<std::optional<SpectralShape>> spectral(S);
    forEachShape(used.size(), o.parallel, [&](std::size_t u) {
      const std::size_t i = used[u];
      if (!drawFailure[i].empty()) {
        maps->failure[u] = drawFailure[i];
        return;
      }
      if (static_cast<int>(drawn[i].size()) < o.mapOptions.finalSize) {
        maps->failure[u] = "only " + std::to_string(drawn[i].size()) + " faces, fewer than the " +
                           std::to_string(o.mapOptions.finalSize) + " samples a map needs";
        return;
      }
      try {
        const LaplaceBasis basis = laplaceBasis(normalized[i], o.mapBasis, control);
        spectral[i] = spectralShapeAtFaces(normalized[i], basis, waveKernelSignature(basis), drawn[i], weight[i]);
      } catch (const Cancelled&) {
        throw;
      } catch (const std::exception& e) {
        maps->failure[u] = e.what();
      }
    });
    control.throwIfCancelled();
    std::vector<std::size_t> ok;
    for (std::size_t u = 0; u < used.size(); ++u)
      if (maps->failure[u].empty()) ok.push_back(used[u]);
    const std::size_t M = ok.size();
    maps->targetToSource.assign(M * M, {});
    maps->coverage.assign(M * M, 0.0);
    forEachShape(M * M, o.parallel, [&](std::size_t pair) {
      const std::size_t si = pair / M, sj = pair % M;
      if (si == sj) return;
      control.throwIfCancelled();
      FunctionalMapResult map = functionalMap(*spectral[ok[si]], *spectral[ok[sj]], o.mapOptions);
      maps->targetToSource[pair] = std::move(map.targetToSource);
      maps->coverage[pair] = map.coverage;
    });
    control.throwIfCancelled();
    if (cachePtr) {
      try {
        storePointMaps(o.cacheFolder, key, *maps);
      } catch (const std::exception& e) {
        res.notes.push_back(std::string("the functional maps were not cached: ") + e.what());
      }
    }
  }
  std::vector<std::size_t> mapped;
  for (std::size_t u = 0; u < used.size(); ++u) {
    if (maps->failure[u].empty())
      mapped.push_back(used[u]);
    else
      res.mapFailures.push_back(res.shapes[used[u]].name + ": " + maps->failure[u]);
  }
  std::vector<std::vector<int>> sampleSegment(S);  // per drawn face, its segment (local id)
  for (std::size_t i : mapped)
    for (int f : drawn[i]) sampleSegment[i].push_back(res.shapes[i].segments[static_cast<std::size_t>(f)]);
  // share[i][j](b, a): of the drawn area of segment b of j, the share the map i -> j sends to segment a of i.
  const std::size_t M = mapped.size();
  std::vector<Eigen::MatrixXd> share(M * M);
  const std::vector<double>& coverage = maps->coverage;
  for (std::size_t pair = 0; pair < M * M; ++pair) {
    const std::size_t si = pair / M, sj = pair % M;
    if (si == sj) continue;
    const std::size_t i = mapped[si], j = mapped[sj];
    const std::vector<int>& targetToSource = maps->targetToSource[pair];
    Eigen::MatrixXd s = Eigen::MatrixXd::Zero(res.shapes[j].numSegments, res.shapes[i].numSegments);
    for (std::size_t q = 0; q < targetToSource.size(); ++q)
      s(sampleSegment[j][q], sampleSegment[i][static_cast<std::size_t>(targetToSource[q])]) +=
          weight[j][static_cast<Eigen::Index>(q)];
    for (Eigen::Index b = 0; b < s.rows(); ++b) {
      const double total = s.row(b).sum();
      if (total > 0.0) s.row(b) /= total;
    }
    share[pair] = std::move(s);
  }
  for (std::size_t si = 0; si < M; ++si)
    for (std::size_t sj = si + 1; sj < M; ++sj) {
      const std::size_t i = mapped[si], j = mapped[sj];
      const Eigen::MatrixXd& ij = share[si * M + sj];  // rows: segments of j; columns: segments of i
      const Eigen::MatrixXd& ji = share[sj * M + si];  // rows: segments of i; columns: segments of j
      const double tau = 0.5 * (coverage[si * M + sj] + coverage[sj * M + si]);
      for (int a = 0; a < res.shapes[i].numSegments; ++a)
        for (int b = 0; b < res.shapes[j].numSegments; ++b)
          E(offset[i] + a, offset[j] + b) = E(offset[j] + b, offset[i] + a) = tau * 0.5 * (ij(b, a) + ji(a, b));
    }
  res.mapCoverage =
      M > 1 ? std::accumulate(coverage.begin(), coverage.end(), 0.0) / static_cast<double>(M * (M - 1)) : 0.0;
  return E;
}

// Spreads exampleLabel to every segment over the cross-shape entries of Dm (see CosegOptions::Guidance).
std::vector<int> CosegRun::propagate(const Eigen::MatrixXd& Dm) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<int> label = exampleLabel;
  std::vector<double> best(n, kInf);
  std::vector<int> from(n, -1);
  auto relax = [&](int b) {  // b labelled: offer its label to the unlabelled segments of other shapes
    for (int a = 0; a < n; ++a)
      if (label[a] < 0 && res.segmentShape[a] != res.segmentShape[b] && Dm(a, b) < best[a]) {
        best[a] = Dm(a, b);
        from[a] = b;
      }
  };
  for (int b = 0; b < n; ++b)
    if (label[b] >= 0) relax(b);
  if (o.guidance == CosegOptions::Guidance::Nearest) {
    for (int a = 0; a < n; ++a)
      if (label[a] < 0 && from[a] >= 0) label[a] = label[from[a]];
  } else {
    for (;;) {  // Prim's order; ties go to the lower segment index
      int next = -1;
      for (int a = 0; a < n; ++a)
        if (label[a] < 0 && from[a] >= 0 && (next < 0 || best[a] < best[next])) next = a;
      if (next < 0) break;
      label[next] = label[from[next]];
      relax(next);
    }
  }
  // Left over: unlabelled segments of an example shape when no other shape has a label. They take
  // the label of their most similar labelled segment, of any shape.
  for (int a = 0; a < n; ++a)
    if (label[a] < 0) {
      int b = -1;
      for (int c = 0; c < n; ++c)
        if (exampleLabel[c] >= 0 && (b < 0 || Dm(a, c) < Dm(a, b))) b = c;
      label[a] = b >= 0 ? exampleLabel[b] : 0;
    }
  return label;
}

// Candidate RG (CosegOptions::richModelDimensions): the class models of stages 4-5 also see the first K
// principal components of the standardised supervised columns, fitted to every face of the used shapes
// (area / shape area weights, as the Gaussians weigh the faces). Stage 3 has run already, so the POS
// histograms above saw the positions alone.
void CosegRun::richModelStage() {
  const int K = o.richModelDimensions;
  if (K <= 0) return;
  if (selfDesc.empty()) {
    computeSelfDescriptors(0.78, 0.80, "rich class models", "the thesis features are used for every shape");
    endStage("rich class model descriptors");
  }
  std::vector<std::size_t> ids;
  std::vector<const Eigen::MatrixXd*> blocks;
  std::vector<Eigen::VectorXd> w;
  for (std::size_t i = 0; i < S; ++i) {
    if (!res.shapes[i].used) continue;
    if (selfDesc[i].values.rows() != normalized[i].numFaces() ||
        (!blocks.empty() && selfDesc[i].dims() != blocks.front()->cols())) {
      res.notes.push_back("rich class models: shape " + res.shapes[i].name +
                          " has no supervised descriptors, so the thesis features are used for every shape");
      return;
    }
    ids.push_back(i);
    blocks.push_back(&selfDesc[i].values);
    w.push_back(normalized[i].faceAreas() / normalized[i].totalArea());
  }
  if (ids.empty()) return;
  const int cols = static_cast<int>(blocks.front()->cols());  // >= K: validate() checked the layout
  std::vector<const Eigen::VectorXd*> wp;
  for (const Eigen::VectorXd& x : w) wp.push_back(&x);
  const PrincipalComponents pc = fitPrincipalComponents(blocks, wp, K);
  std::vector<Eigen::MatrixXd> extended(S);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const std::size_t i = ids[k];
    const Eigen::MatrixXd& base = modelFeatures(i);
    extended[i].resize(base.rows(), base.cols() + K);
    extended[i] << base, pc.project(*blocks[k]);
  }
  modelDesc = std::move(extended);
  char note[160];
  std::snprintf(note, sizeof note,
                "stages 4-5 (rich class models): %d principal components of %d supervised columns, %.1f%% of "
                "their variance",
                K, cols, 100.0 * pc.variances.sum() / pc.totalVariance);
  res.notes.push_back(note);
  endStage("rich class models");
}

void CosegRun::modelStage() {
  // Stage 4: Gaussian per cluster over the face descriptors; faces weighted by area / shape area
  // so each shape counts the same. Prior: summed area fractions of the cluster's segments.
  models.assign(L, {});
  haveModel.assign(L, 0);
  fitModels(&CosegShapeResult::initialLabels);
  {
    double sum = 0.0;
    for (std::size_t i = 0; i < S; ++i) {
      if (!res.shapes[i].used) continue;
      const Mesh& m = normalized[i];
      double shapeSum = 0.0;
      for (int f = 0; f < m.numFaces(); ++f) {
        const Eigen::VectorXd x = modelFeatures(i).row(f).transpose();
        double mx = -std::numeric_limits<double>::infinity();
        std::vector<double> t(L);
        for (int c = 0; c < L; ++c) {
          t[c] = haveModel[c] ? std::log(res.clusterPriors[c]) + models[c].logDensity(x)
                              : -std::numeric_limits<double>::infinity();
          mx = std::max(mx, t[c]);
        }
        double e = 0.0;
        for (double v : t) e += std::exp(v - mx);
        shapeSum += m.faceAreas()[f] / m.totalArea() * (mx + std::log(e));
      }
      sum += shapeSum;
    }
    res.modelLogLikelihood = sum / usedShapes;
  }
  endStage("gaussian models");
}

// The models and priors of stage 4 fitted to the labeling `labelsOf` of every used shape (initial,
// or the previous refinement). A class with fewer than kMinModelFaces faces keeps its previous model
// (none: fitted anyway).
void CosegRun::fitModels(std::vector<int> CosegShapeResult::*labelsOf) {
  std::vector<std::vector<std::pair<int, int>>> members(L);  // (shape, face)
  std::vector<double> priors(L, 0.0);
  for (std::size_t i = 0; i < S; ++i) {
    const CosegShapeResult& sr = res.shapes[i];
    if (!sr.used) continue;
    const std::vector<int>& labels = sr.*labelsOf;
    for (int f = 0; f < static_cast<int>(labels.size()); ++f) {
      members[labels[f]].emplace_back(static_cast<int>(i), f);
      priors[labels[f]] += normalized[i].faceAreas()[f] / normalized[i].totalArea();
    }
  }
  constexpr std::size_t kMinModelFaces = 10;
  GaussianFitOptions go = o.gaussian;
  go.seed = o.seed;
  res.clusterPriors.assign(L, 0.0);
  for (int c = 0; c < L; ++c) {
    res.clusterPriors[c] = std::max(priors[c] / usedShapes, 1e-9);
    if (haveModel[c] && members[c].size() < kMinModelFaces) continue;
    if (members[c].empty()) continue;  // guided mode: a label no shape has; it gets no model
    Eigen::MatrixXd X(members[c].size(), modelFeatures(static_cast<std::size_t>(members[c].front().first)).cols());
    Eigen::VectorXd w(members[c].size());
    for (std::size_t k = 0; k < members[c].size(); ++k) {
      const auto [i, f] = members[c][k];
      X.row(k) = modelFeatures(static_cast<std::size_t>(i)).row(f);
      w[k] = normalized[i].faceAreas()[f] / normalized[i].totalArea() + 1e-12;
    }
    models[c] = fitGaussianMixture(X, w, go);
    haveModel[c] = 1;
  }
  if (o.shapeAdaptedModels) adaptModelsToShapes(labelsOf);
}

// Candidate SA: per used shape and class with a model, the translation of the set's model toward the shape's own
// faces of the class (shapeAdaptedShifts), over the labeling the models were just fitted to; one unit of evidence
// per stage-2 segment (a segment split between classes counts by its area shares).
void CosegRun::adaptModelsToShapes(std::vector<int> CosegShapeResult::*labelsOf) {
  const bool first = modelShift.empty();
  const auto Lz = static_cast<std::size_t>(L);
  modelShift.assign(S, std::vector<Eigen::VectorXd>(Lz));
  // One pass over each shape's faces: its faces of every class, and every class's segments (by area shares).
  std::vector<std::vector<std::vector<int>>> rows(S, std::vector<std::vector<int>>(Lz));
  std::vector<std::vector<double>> units(S, std::vector<double>(Lz, 0.0));
  for (std::size_t i = 0; i < S; ++i) {
    const CosegShapeResult& sr = res.shapes[i];
    if (!sr.used) continue;
    const std::vector<int>& labels = sr.*labelsOf;
    const Eigen::VectorXd& area = normalized[i].faceAreas();
    std::vector<double> segArea(static_cast<std::size_t>(sr.numSegments), 0.0);
    Eigen::MatrixXd segInClass = Eigen::MatrixXd::Zero(sr.numSegments, L);
    for (int f = 0; f < static_cast<int>(labels.size()); ++f) {
      const int g = sr.segments[f];
      segArea[static_cast<std::size_t>(g)] += area[f];
      segInClass(g, labels[f]) += area[f];
      rows[i][static_cast<std::size_t>(labels[f])].push_back(f);
    }
    for (std::size_t c = 0; c < Lz; ++c)
      for (std::size_t g = 0; g < segArea.size(); ++g)
        if (segArea[g] > 0.0)
          units[i][c] += segInClass(static_cast<Eigen::Index>(g), static_cast<Eigen::Index>(c)) / segArea[g];
  }
  std::vector<double> meanAlpha(Lz, 0.0);
  for (std::size_t c = 0; c < Lz; ++c) {
    if (!haveModel[c]) continue;
    std::vector<Eigen::MatrixXd> X(S);
    std::vector<Eigen::VectorXd> w(S);
    std::vector<ShapeClassMembers> members(S);
    bool any = false;
    for (std::size_t i = 0; i < S; ++i) {
      members[i] = {&X[i], &w[i], units[i][c]};
      if (!res.shapes[i].used) continue;
      const std::vector<int>& r = rows[i][c];
      const Eigen::MatrixXd& F = modelFeatures(i);
      X[i].resize(static_cast<Eigen::Index>(r.size()), F.cols());
      w[i].resize(static_cast<Eigen::Index>(r.size()));
      for (std::size_t k = 0; k < r.size(); ++k) {
        X[i].row(static_cast<Eigen::Index>(k)) = F.row(r[k]);
        w[i][static_cast<Eigen::Index>(k)] = normalized[i].faceAreas()[r[k]] / normalized[i].totalArea();
      }
      any = any || !r.empty();
    }
    if (!any) continue;  // guided mode or a kept model: no face of the class now
    const ShapeAdaptation a = shapeAdaptedShifts(members);
    for (std::size_t i = 0; i < S; ++i) {
      if (!res.shapes[i].used) continue;
      modelShift[i][c] = a.shift[i];
      meanAlpha[c] += a.alpha[i].mean() / usedShapes;
    }
  }
  if (first) res.shapeAdaptation = meanAlpha;
}

// log p(c | f) of eq. 4.8 for the faces of one shape over the classes that have a model; a class without one
// (guided mode: no shape has that label) gets -inf, i.e. the capped data cost. Candidate SA: the shape's
// translated models.
Eigen::MatrixXd CosegRun::modelLogPosteriors(std::size_t shape) const {
  const Eigen::MatrixXd& X = modelFeatures(shape);
  const auto model = [&](int c) {
    const auto k = static_cast<std::size_t>(c);
    if (modelShift.empty() || modelShift[shape][k].size() == 0) return models[k];
    return translated(models[k], modelShift[shape][k]);
  };
  std::vector<int> present;
  for (int c = 0; c < L; ++c)
    if (haveModel[c]) present.push_back(c);
  std::vector<GaussianMixture> pm;
  std::vector<double> pp;
  for (int c : present) {
    pm.push_back(model(c));
    pp.push_back(res.clusterPriors[c]);
  }
  if (static_cast<int>(present.size()) == L) return classLogPosteriors(pm, pp, X);
  Eigen::MatrixXd out = Eigen::MatrixXd::Constant(X.rows(), L, -std::numeric_limits<double>::infinity());
  if (present.empty()) return out;
  const Eigen::MatrixXd lp = classLogPosteriors(pm, pp, X);
  for (std::size_t k = 0; k < present.size(); ++k) out.col(present[k]) = lp.col(static_cast<Eigen::Index>(k));
  return out;
}

void CosegRun::trainSelf(std::vector<int> CosegShapeResult::*labelsOf, const RunControl& c) {
  std::vector<const Mesh*> meshes(S, nullptr);
  std::vector<const std::vector<int>*> labels(S, nullptr);
  for (std::size_t i = 0; i < S; ++i)
    if (res.shapes[i].used) {
      meshes[i] = input[i].mesh;
      labels[i] = &(res.shapes[i].*labelsOf);
    }
  selfLogP = selfTrainedLogPosteriors(meshes, selfDesc, labels, L, o, res.notes, c);
}

void CosegRun::refineAll(const RunControl& refControl) {
  std::atomic<std::size_t> refined{0};
  forEachShape(S, o.parallel, [&](std::size_t i) {
    CosegShapeResult& sr = res.shapes[i];
    if (!sr.used || (sr.example && !o.exampleSegmentsOnly)) return;  // guided mode: the examples are the user's labels
    const Mesh& m = normalized[i];
    const int F = m.numFaces();
    LabelingProblem p;
    p.numNodes = F;
    p.numLabels = L;
    const Eigen::MatrixXd lp = selfLogP[i].rows() == F ? selfLogP[i] : modelLogPosteriors(i);
    p.unary = (-o.dataWeight * lp.array().max(-o.maxDataCost)).matrix();
    const FaceAdjacency& adj = m.adjacency();
    double meanLen = 0.0;
    for (double l : adj.edgeLength) meanLen += l;
    meanLen = adj.edgeLength.empty() ? 1.0 : meanLen / adj.edgeLength.size();
    if (!(meanLen > 0.0)) meanLen = 1.0;
    for (int u = 0; u < F; ++u)
      for (int k = adj.offsets[u]; k < adj.offsets[u + 1]; ++k) {
        const int v = adj.neighbours[k];
        if (v <= u) continue;
        // eq. 4.11 with theta = angle between the normals (0 = flat): cutting a flat region is
        // expensive, cutting along a crease cheap; theta is clamped away from 0 (log guard). Candidate CX
        // counts a convex edge's angle at convexAngleScale (1 = the thesis).
        const double angle = adj.concave[k] ? adj.dihedral[k] : o.convexAngleScale * adj.dihedral[k];
        const double theta = std::clamp(angle, o.minDihedral, kPi);
        p.edgeU.push_back(u);
        p.edgeV.push_back(v);
        p.edgeWeight.push_back(o.smoothnessWeight * -std::log(theta / kPi) * adj.edgeLength[k] / meanLen);
      }
    GraphLabelingOptions go;
    go.maxCycles = o.maxExpansionCycles;
    if (o.refineUnit == CosegOptions::RefineUnit::Segments && static_cast<int>(sr.segments.size()) == F) {
      // Whole segments: the contracted energy of a segment labeling is eq. 4.9 of its expansion.
      const int G = sr.numSegments;  // segment ids are in [0, numSegments) (contractLabelingProblem checks)
      const LabelingProblem q = contractLabelingProblem(p, sr.segments, G);
      Eigen::MatrixXi votes = Eigen::MatrixXi::Zero(G, L);
      for (int f = 0; f < F; ++f)
        if (const int l = sr.refinedLabels[f]; l >= 0 && l < L) ++votes(sr.segments[f], l);
      go.initialLabels.resize(G);
      for (int g = 0; g < G; ++g) {
        int best = 0;  // ties: the smallest id
        for (int c = 1; c < L; ++c)
          if (votes(g, c) > votes(g, best)) best = c;
        go.initialLabels[g] = best;
      }
      const GraphLabelingResult r = alphaExpansion(q, go);
      for (int f = 0; f < F; ++f) sr.refinedLabels[f] = r.labels[sr.segments[f]];
      sr.refinedEnergy = r.energy;
    } else {
      go.initialLabels = sr.refinedLabels;
      const GraphLabelingResult r = alphaExpansion(p, go);
      sr.refinedLabels = r.labels;
      sr.refinedEnergy = r.energy;
    }
    refControl.checkpoint(++refined, S, "coseg: refinement");
  });
}

void CosegRun::refinementStage() {
  const bool selfTrained = o.dataTerm == CosegOptions::DataTerm::SelfTrained && o.refine && L > 1;
  if (selfTrained && selfDesc.empty()) {
    computeSelfDescriptors(0.80, 0.83, "self-trained data term", "Gaussian data term used");
    endStage("self-training descriptors");
  }
  selfLogP.assign(S, {});
  // Stage 5: alpha-expansion per shape, starting from the current refined labels (= initial on
  // the first round). Rounds after the first refit the models to the previous round's labels.
  double selfTrainSeconds = 0.0;
  if (o.refine && L > 1) {
    const int rounds = o.refineRounds;
    for (int round = 0; round < rounds; ++round) {
      if (round > 0) fitModels(&CosegShapeResult::refinedLabels);
      // The self-trained term is trained on the labels the round starts from (initial on the first).
      if (selfTrained) {
        const auto t0 = std::chrono::steady_clock::now();
        trainSelf(&CosegShapeResult::refinedLabels,
                  control.sub(0.83 + 0.02 * round / rounds, 0.83 + 0.02 * (round + 1) / rounds));
        selfTrainSeconds += secondsSince(t0);
      }
      const double a = 0.85 + 0.15 * round / rounds, b = 0.85 + 0.15 * (round + 1) / rounds;
      refineAll(control.sub(a, b));
    }
  }
  if (selfTrained) {
    // The classifier training is its own stage; the refinement line is the graph cuts alone.
    res.timings.push_back({"self-training classifiers", selfTrainSeconds});
    res.timings.push_back({"refinement", std::max(0.0, secondsSince(stageClock) - selfTrainSeconds)});
  } else {
    endStage("refinement");
  }
}

// One run of the pipeline (stages 1-5) for one seed; cosegment adds the ensemble over seeds.
CosegResult cosegmentOnce(const std::vector<CosegInputShape>& input, const CosegOptions& o, const RunControl& control) {
  return CosegRun(input, o, control).run();
}

}  // namespace

LabelIdMap alignLabelIds(const std::vector<const std::vector<int>*>& run,
                         const std::vector<const std::vector<int>*>& reference,
                         const std::vector<const Eigen::VectorXd*>& faceAreas, int numLabels) {
  const std::size_t S = run.size();
  if (reference.size() != S || faceAreas.size() != S || numLabels < 1)
    throw InvalidInput("alignLabelIds: one labeling of the run, one of the reference and the face areas per shape");
  std::vector<LabeledShapeView> views;  // found: the run's ids (rows), truth: the reference's (columns)
  for (std::size_t i = 0; i < S; ++i) {
    if (run[i]->size() != reference[i]->size() || static_cast<Eigen::Index>(run[i]->size()) != faceAreas[i]->size())
      throw InvalidInput("alignLabelIds: labelings and face areas of shape " + std::to_string(i) + " differ in size");
    views.push_back({faceAreas[i], run[i], reference[i]});
  }
  const AssignmentResult best = hungarianMaximize(setLabelOverlap(views, numLabels, numLabels));
  return {best.rowToColumn, S > 0 ? best.total / static_cast<double>(S) : 0.0};
}

std::vector<int> voteLabels(const std::vector<const std::vector<int>*>& runs, const std::vector<std::vector<int>>& maps,
                            int numLabels) {
  if (runs.empty() || maps.size() != runs.size() || numLabels < 1)
    throw InvalidInput("voteLabels: at least the reference run, and one id map per run");
  const std::vector<int>& ref = *runs.front();
  for (std::size_t r = 1; r < runs.size(); ++r)
    if (runs[r]->size() != ref.size() || static_cast<int>(maps[r].size()) != numLabels)
      throw InvalidInput("voteLabels: run " + std::to_string(r) + " has another number of faces or no full id map");
  std::vector<int> out(ref.size());
  std::vector<int> count(static_cast<std::size_t>(numLabels));
  for (std::size_t f = 0; f < ref.size(); ++f) {
    std::fill(count.begin(), count.end(), 0);
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const int l = (*runs[r])[f];
      if (l < 0 || l >= numLabels) continue;
      const int mapped = r == 0 ? l : maps[r][static_cast<std::size_t>(l)];
      if (mapped >= 0 && mapped < numLabels) ++count[static_cast<std::size_t>(mapped)];
    }
    const int most = *std::max_element(count.begin(), count.end());
    int label = ref[f];
    if (most > 0 && (label < 0 || label >= numLabels || count[static_cast<std::size_t>(label)] < most))
      label = static_cast<int>(std::find(count.begin(), count.end(), most) - count.begin());
    out[f] = label;
  }
  return out;
}

std::size_t medoidLabeling(const std::vector<std::vector<const std::vector<int>*>>& runs,
                           const std::vector<const Eigen::VectorXd*>& faceAreas, int numLabels,
                           std::vector<double>* meanAgreement) {
  const std::size_t K = runs.size();
  if (K == 0) throw InvalidInput("medoidLabeling: no run");
  std::vector<double> sum(K, 0.0);
  for (std::size_t a = 0; a < K; ++a)
    for (std::size_t b = a + 1; b < K; ++b) {
      const double g = alignLabelIds(runs[a], runs[b], faceAreas, numLabels).agreement;
      sum[a] += g;
      sum[b] += g;
    }
  std::size_t best = 0;
  for (std::size_t k = 1; k < K; ++k)
    if (sum[k] > sum[best]) best = k;
  if (meanAgreement) {
    meanAgreement->clear();
    for (double x : sum) meanAgreement->push_back(K > 1 ? x / static_cast<double>(K - 1) : 1.0);
  }
  return best;
}

CosegResult cosegment(const std::vector<CosegInputShape>& input, const CosegOptions& o, const RunControl& control) {
  validate(o);
  if (o.ensembleRuns <= 1) return cosegmentOnce(input, o, control);
  const int K = o.ensembleRuns;
  const auto t0 = std::chrono::steady_clock::now();
  CosegOptions one = o;
  one.ensembleRuns = 1;
  std::vector<CosegResult> all;  // all[k]: the run with seed o.seed + k; all[0] is the reference
  std::vector<double> runSeconds;
  for (int k = 0; k < K; ++k) {
    const auto tk = std::chrono::steady_clock::now();
    one.seed = o.seed + static_cast<std::uint64_t>(k);
    all.push_back(cosegmentOnce(input, one, control.sub(static_cast<double>(k) / K, static_cast<double>(k + 1) / K)));
    runSeconds.push_back(secondsSince(tk));
  }
  const int L = all[0].numLabels;
  const std::size_t S = all[0].shapes.size();
  std::vector<std::string> notes;
  // A run votes when it has the reference's clusters count and used shapes.
  std::vector<char> votes(static_cast<std::size_t>(K), 1);
  for (int k = 1; k < K; ++k) {
    const CosegResult& r = all[static_cast<std::size_t>(k)];
    bool ok = r.numLabels == L && L > 0;
    for (std::size_t i = 0; i < S && ok; ++i) ok = r.shapes[i].used == all[0].shapes[i].used;
    votes[static_cast<std::size_t>(k)] = ok;
    if (!ok)
      notes.push_back("ensemble: the run with seed " + std::to_string(o.seed + static_cast<std::uint64_t>(k)) +
                      " gave " + std::to_string(r.numLabels) + " clusters (or used other shapes) and did not vote");
  }
  std::vector<const Eigen::VectorXd*> areas;
  for (std::size_t i = 0; i < S; ++i)
    if (all[0].shapes[i].used) areas.push_back(&input[i].mesh->faceAreas());
  auto refinedOf = [&](int k) {
    std::vector<const std::vector<int>*> labels;
    for (std::size_t i = 0; i < S; ++i)
      if (all[0].shapes[i].used) labels.push_back(&all[static_cast<std::size_t>(k)].shapes[i].refinedLabels);
    return labels;
  };

  std::size_t chosen = 0;
  std::vector<double> agreement;
  if (o.ensembleMode == CosegOptions::EnsembleMode::Medoid) {
    // The voting runs' medoid is returned whole.
    std::vector<int> voting;
    std::vector<std::vector<const std::vector<int>*>> labelings;
    for (int k = 0; k < K; ++k)
      if (votes[static_cast<std::size_t>(k)]) {
        voting.push_back(k);
        labelings.push_back(refinedOf(k));
      }
    std::vector<double> mean;
    chosen = static_cast<std::size_t>(voting[medoidLabeling(labelings, areas, L, &mean)]);
    agreement.assign(static_cast<std::size_t>(K), -1.0);
    for (std::size_t v = 0; v < voting.size(); ++v) agreement[static_cast<std::size_t>(voting[v])] = mean[v];
    notes.push_back("ensemble: the run with seed " + std::to_string(o.seed + chosen) + " of seeds " +
                    std::to_string(o.seed) + ".." + std::to_string(o.seed + static_cast<std::uint64_t>(K - 1)) +
                    " agrees best with the others (medoid)");
  } else {
    CosegResult& ref = all[0];              // voted into in place
    std::vector<std::vector<int>> maps(1);  // per voting run: its cluster id -> the reference's (run 0: unused)
    std::vector<std::size_t> voters;
    const std::vector<const std::vector<int>*> reference = refinedOf(0);
    for (int k = 1; k < K; ++k) {
      if (!votes[static_cast<std::size_t>(k)]) {
        agreement.push_back(-1.0);
        continue;
      }
      LabelIdMap m = alignLabelIds(refinedOf(k), reference, areas, L);
      agreement.push_back(m.agreement);
      maps.push_back(std::move(m.toReference));
      voters.push_back(static_cast<std::size_t>(k));
    }
    // Vote into copies first: the alignment above read the reference's labels in place.
    for (std::size_t i = 0; i < S && !voters.empty(); ++i) {  // no run voted: the reference's labels stand
      CosegShapeResult& sr = ref.shapes[i];
      if (!sr.used) continue;
      std::vector<const std::vector<int>*> initial{&sr.initialLabels}, refined{&sr.refinedLabels};
      for (std::size_t k : voters) {
        initial.push_back(&all[k].shapes[i].initialLabels);
        refined.push_back(&all[k].shapes[i].refinedLabels);
      }
      std::vector<int> newInitial = voteLabels(initial, maps, L);
      std::vector<int> newRefined = voteLabels(refined, maps, L);
      sr.initialLabels = std::move(newInitial);
      sr.refinedLabels = std::move(newRefined);
    }
  }
  CosegResult res = std::move(all[chosen]);
  res.ensembleAgreement = std::move(agreement);
  res.ensembleSeed = o.seed + chosen;
  res.notes.insert(res.notes.end(), notes.begin(), notes.end());
  const double others = std::max(0.0, secondsSince(t0) - runSeconds[chosen]);
  res.timings.push_back({o.ensembleMode == CosegOptions::EnsembleMode::Medoid
                             ? "ensemble: the other runs and the medoid"
                             : "ensemble: runs with seeds " + std::to_string(o.seed + 1) + ".." +
                                   std::to_string(o.seed + static_cast<std::uint64_t>(K - 1)) + " and the vote",
                         others});
  return res;
}

}  // namespace partscope
