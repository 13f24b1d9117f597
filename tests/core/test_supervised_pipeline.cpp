// Supervised part correspondence (thesis chapter 3): GentleBoost stumps, eq. 3.5 against brute
// force, label compatibility, model file round trip and bad files, and an accuracy threshold of
// the whole pipeline on a small real subset (Glasses, the 8 smallest shapes).
#include <tbb/global_control.h>

#include <QtTest>
#include <functional>
#include <algorithm>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "eval/correspondence_accuracy.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/shape_set.h"
#include "methods/supervised/label_context.h"
#include "methods/supervised/supervised.h"
#include "methods/supervised/supervised_eval.h"
#include "grid_search_values.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/hash.h"

using namespace partscope;
namespace fs = std::filesystem;

namespace {

Mesh strip(int n) {  // n x 1 quads in the plane, 2n triangles, unit squares
  Mesh::Vertices V(2 * (n + 1), 3);
  for (int i = 0; i <= n; ++i) {
    V.row(2 * i) << i, 0, 0;
    V.row(2 * i + 1) << i, 1, 0;
  }
  Mesh::Faces F(2 * n, 3);
  for (int i = 0; i < n; ++i) {
    F.row(2 * i) << 2 * i, 2 * i + 2, 2 * i + 1;
    F.row(2 * i + 1) << 2 * i + 1, 2 * i + 2, 2 * i + 3;
  }
  return Mesh(V, F, {}, "strip");
}

fs::path tempDir(const char* name) {
  const fs::path d = fs::temp_directory_path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Exact equality: the search only multiplies and divides.
bool reachableFromGrid(double x, const std::vector<double>& grid, double f) {
  const std::vector<double> v = partscope::test::gridSearchReachable(grid, f);
  return std::find(v.begin(), v.end(), x) != v.end();
}

// A small but complete model by training on a synthetic pair (labels by x coordinate).
SupervisedTrainResult tinyTraining(bool spinImages) {
  static const Mesh a = strip(40), b = strip(30);
  static Labeling la, lb;
  la.names = lb.names = {"left", "right"};
  la.faceLabels.clear();
  lb.faceLabels.clear();
  for (int f = 0; f < a.numFaces(); ++f) la.faceLabels.push_back(a.faceCentroids()(f, 0) < 20 ? 0 : 1);
  for (int f = 0; f < b.numFaces(); ++f) lb.faceLabels.push_back(b.faceCentroids()(f, 0) < 15 ? 0 : 1);
  SupervisedTrainOptions o;
  o.descriptors.geodesicSamples = 8;
  o.labelBoost.rounds = 10;
  o.pairBoost.rounds = 10;
  o.pairing.trainingQueryFaces = 20;
  o.descriptors.spinImages = spinImages;
  o.labelContext = false;  // the single-stage model (label context has its own tests)
  return trainSupervised({{"a", &a, &la}, {"b", &b, &lb}}, {"left", "right"}, o);
}
SupervisedModel tinyModel() { return tinyTraining(false).model; }

}  // namespace

class TestSupervisedPipeline : public QObject {
  Q_OBJECT
 private slots:
  void boostSeparatesThreshold() {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    const int n = 400;
    Eigen::MatrixXd X(n, 3);
    std::vector<std::uint8_t> y(n);
    for (int i = 0; i < n; ++i) {
      X.row(i) << u(rng), u(rng), u(rng);
      y[i] = X(i, 1) > 0.3 && X(i, 2) < 0.8;  // an AND of two thresholds: needs two stumps
    }
    const StumpBoostModel m = trainStumpBoost(X, y, std::vector<double>(n, 1.0), {30});
    int wrong = 0;
    for (int i = 0; i < n; ++i) wrong += (m.scoreRow(X.row(i)) > 0) != bool(y[i]);
    QCOMPARE(wrong, 0);
    std::vector<int> used;
    for (const Stump& s : m.stumps) used.push_back(s.feature);
    QVERIFY(std::find(used.begin(), used.end(), 0) == used.end() || m.stumps.size() > 2);  // feature 0 is noise
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    const StumpBoostModel m1 = trainStumpBoost(X, y, std::vector<double>(n, 1.0), {30});
    QCOMPARE(m1.stumps.size(), m.stumps.size());
    for (std::size_t i = 0; i < m.stumps.size(); ++i) {
      QCOMPARE(m1.stumps[i].feature, m.stumps[i].feature);
      QCOMPARE(m1.stumps[i].threshold, m.stumps[i].threshold);
    }
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainStumpBoost(X, y, std::vector<double>(n - 1, 1.0)));
  }

  void correspondenceAccuracyMatchesBruteForce() {
    const Mesh a = strip(25), b = strip(17);
    std::mt19937_64 rng(5);
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<int> la(a.numFaces()), ta(a.numFaces()), lb(b.numFaces()), tb(b.numFaces());
      for (auto* v : {&la, &ta})
        for (int& x : *v) x = static_cast<int>(rng() % 3);
      for (auto* v : {&lb, &tb})
        for (int& x : *v) x = static_cast<int>(rng() % 3);
      const double fast = correspondenceAccuracy(a, la, ta, b, lb, tb);
      QVERIFY(std::abs(fast - correspondenceAccuracyBruteForce(a, la, ta, b, lb, tb)) < 1e-12);
      // Perfect result scores 1, and renaming computed labels consistently changes nothing.
      QVERIFY(std::abs(correspondenceAccuracy(a, ta, ta, b, tb, tb) - 1.0) < 1e-12);
      std::vector<int> ra = la, rb = lb;
      for (int& x : ra) x = (x + 1) % 3;
      for (int& x : rb) x = (x + 1) % 3;
      QVERIFY(std::abs(correspondenceAccuracy(a, ra, ta, b, rb, tb) - fast) < 1e-12);
    }
    // One label for everything: right exactly for the pairs with equal truth.
    std::vector<int> ta(a.numFaces()), tb(b.numFaces());
    for (int f = 0; f < a.numFaces(); ++f) ta[f] = f < a.numFaces() / 2 ? 0 : 1;  // unit-area faces: halves
    for (int f = 0; f < b.numFaces(); ++f) tb[f] = 0;
    QVERIFY(std::abs(correspondenceAccuracy(a, std::vector<int>(a.numFaces(), 0), ta, b,
                                            std::vector<int>(b.numFaces(), 0), tb) -
                     0.5) < 1e-12);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, correspondenceAccuracy(a, {}, ta, b, tb, tb));
  }

  void compatibility() {
    const Mesh m = strip(12);
    Labeling l;
    l.names = {"a", "b", "c"};
    for (int f = 0; f < m.numFaces(); ++f) l.faceLabels.push_back(f < 8 ? 0 : (f < 16 ? 1 : 2));
    const Eigen::MatrixXd L = labelCompatibility({{"s", &m, &l}}, 3);
    for (int i = 0; i < 3; ++i) QCOMPARE(L(i, i), 0.0);
    QVERIFY((L - L.transpose()).cwiseAbs().maxCoeff() < 1e-12);
    // a-b and b-c touch (once each, same length): cost 1; a-c never touch: expensive.
    QVERIFY(std::abs(L(0, 1) - 1.0) < 1e-9 && std::abs(L(1, 2) - 1.0) < 1e-9);
    QVERIFY(L(0, 2) > 3.0);
  }

  void modelFileRoundTripAndBadFiles() {
    const SupervisedModel m = tinyModel();
    const fs::path dir = tempDir("partscope_test_model");
    const fs::path p = dir / "m.json";
    writeSupervisedModel(p, m);
    const SupervisedModel r = readSupervisedModel(p);
    QCOMPARE(r.labels, m.labels);
    QCOMPARE(r.descriptorDims, m.descriptorDims);
    QCOMPARE(r.labelClassifiers.size(), m.labelClassifiers.size());
    QCOMPARE(r.labelClassifiers[0].stumps.size(), m.labelClassifiers[0].stumps.size());
    QVERIFY((r.compatibility - m.compatibility).norm() == 0.0);
    QCOMPARE(r.pairClassifier.stumps.size(), m.pairClassifier.stumps.size());
    // Tampered payload: checksum mismatch.
    std::string text = readFileToString(p);
    const auto pos = text.find("\"training_shapes\": 2");
    QVERIFY(pos != std::string::npos);
    text.replace(pos, 20, "\"training_shapes\": 3");
    writeTextFileAtomically(dir / "tampered.json", text);
    QVERIFY_THROWS_EXCEPTION(IoError, readSupervisedModel(dir / "tampered.json"));
    writeTextFileAtomically(dir / "foreign.json", "{\"format\": \"something-else\", \"version\": 1}");
    QVERIFY_THROWS_EXCEPTION(IoError, readSupervisedModel(dir / "foreign.json"));
    writeTextFileAtomically(dir / "garbage.json", "not json at all");
    QVERIFY_THROWS_EXCEPTION(IoError, readSupervisedModel(dir / "garbage.json"));
    std::string newer = readFileToString(p);
    newer.replace(newer.find("\"version\": 1"), 12, "\"version\": 9");
    writeTextFileAtomically(dir / "newer.json", newer);
    QVERIFY_THROWS_EXCEPTION(IoError, readSupervisedModel(dir / "newer.json"));
    QVERIFY_THROWS_EXCEPTION(IoError, readSupervisedModel(dir / "missing.json"));
    fs::remove_all(dir);
  }

  // Label context kernels (label_context.h): the iteration rule, diffusion that keeps constants
  // and row sums, stays inside a connected component and spreads a step symmetrically; the column
  // layout of labelContextFeatures (radii in any order); bad input.
  void labelContextKernels() {
    QCOMPARE(contextDiffusionIterations(0.05, 20000), 85);     // ceil(1.7 * 0.0025 * 20000)
    QCOMPARE(contextDiffusionIterations(0.15, 20000), 765);    // ceil(1.7 * 0.0225 * 20000)
    QCOMPARE(contextDiffusionIterations(1.0, 1000000), 3000);  // cap
    QCOMPARE(contextDiffusionIterations(0.01, 1), 1);          // at least one step
    const Mesh m = strip(40);                                  // 80 faces of equal area
    const int F = m.numFaces();
    Eigen::MatrixXd P(F, 2);
    for (int f = 0; f < F; ++f) P.row(f) << (f < F / 2 ? 1.0 : 0.0), (f < F / 2 ? 0.0 : 1.0);
    const Eigen::MatrixXd D = diffuseOverFaces(m, P, 30);
    QVERIFY(((D.rowwise().sum().array() - 1.0).abs() < 1e-12).all());
    QVERIFY(D(0, 0) > 0.99 && D(F - 1, 1) > 0.99);                                      // far from the step: unchanged
    QVERIFY(D(F / 2 - 1, 0) < 0.9 && D(F / 2, 0) > 0.1);                                // at the step: mixed
    for (int f = 0; f < F; ++f) QVERIFY(std::abs(D(f, 0) - D(F - 1 - f, 1)) < 1e-9);    // mirror symmetry
    for (int f = 1; f < F; ++f) QVERIFY(D(f, 0) <= D(f - 1, 0) + 1e-12 || f % 2 == 1);  // decreasing in x (per quad)
    const Eigen::MatrixXd ones = Eigen::MatrixXd::Constant(F, 3, 0.25);
    QVERIFY((diffuseOverFaces(m, ones, 50).array() - 0.25).abs().maxCoeff() < 1e-12);
    // Two components never exchange mass.
    Mesh::Vertices V(2 * m.numVertices(), 3);
    V << m.vertices(), m.vertices().rowwise() + Eigen::RowVector3d(0, 5, 0);
    Mesh::Faces T(2 * F, 3);
    T << m.faces(), m.faces().array() + m.numVertices();
    const Mesh two(V, T);
    Eigen::MatrixXd Q(2 * F, 2);
    for (int f = 0; f < 2 * F; ++f) Q.row(f) << (f < F ? 1.0 : 0.0), (f < F ? 0.0 : 1.0);
    QCOMPARE(diffuseOverFaces(two, Q, 200), Q);
    // Columns: [P | P at radius 0.15 | P at radius 0.05] for radii {0.15, 0.05}.
    LabelContextOptions o;
    o.radii = {0.15, 0.05};
    const Eigen::MatrixXd C = labelContextFeatures(m, P, o);
    QCOMPARE(C.cols(), Eigen::Index(6));
    QCOMPARE(Eigen::MatrixXd(C.leftCols(2)), P);
    QCOMPARE(Eigen::MatrixXd(C.middleCols(2, 2)), diffuseOverFaces(m, P, contextDiffusionIterations(0.15, F)));
    QCOMPARE(Eigen::MatrixXd(C.rightCols(2)), diffuseOverFaces(m, P, contextDiffusionIterations(0.05, F)));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, diffuseOverFaces(m, Eigen::MatrixXd(F - 1, 2), 1));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, labelContextFeatures(m, Eigen::MatrixXd(F + 1, 2), {}));
    o.radii = {0.1, 0.0};
    QVERIFY_THROWS_EXCEPTION(InvalidInput, labelContextFeatures(m, P, o));
  }

  // A label-context model on 5 example glasses: second-stage classifiers over 70 + 3 K columns,
  // deterministic, labels the 6th glasses well (> 80% of the area, the bar of the GUI test), file
  // version 3 that round-trips to the same probabilities; the descriptor-only overload refuses it;
  // a model without it stays version 1 without the key; a damaged context section is refused.
  void labelContextModel() {
    const fs::path dir = test::examples() / "glasses";
    if (!fs::is_regular_file(dir / "46.off")) QSKIP("examples/glasses not found");
    std::vector<Mesh> meshes;
    std::vector<Labeling> labels;
    std::vector<std::string> vocabulary;
    for (const char* id : {"46", "47", "52", "53", "58"}) {
      meshes.push_back(readMesh(dir / (std::string(id) + ".off")));
      labels.push_back(readLabels(dir / (std::string(id) + "_labels.txt"), meshes.back()));
    }
    for (const Labeling& l : labels)
      for (const auto& n : l.names)
        if (std::find(vocabulary.begin(), vocabulary.end(), n) == vocabulary.end()) vocabulary.push_back(n);
    for (Labeling& l : labels) {
      for (int& f : l.faceLabels)
        if (f >= 0)
          f = static_cast<int>(std::find(vocabulary.begin(), vocabulary.end(), l.names[f]) - vocabulary.begin());
      l.names = vocabulary;
    }
    std::vector<TrainingShape> shapes;
    for (std::size_t i = 0; i < meshes.size(); ++i) shapes.push_back({std::to_string(i), &meshes[i], &labels[i]});
    const fs::path cache = tempDir("partscope_test_context_cache");
    SupervisedTrainOptions o;
    o.labelBoost.rounds = 30;
    o.maxFacesPerShape = 300;
    o.trainPairClassifier = false;
    o.descriptors.cacheDir = cache;
    QVERIFY(o.labelContext);  // the default
    o.labelContext = false;
    const SupervisedModel plain = trainSupervised(shapes, vocabulary, o).model;
    o.labelContext = true;
    const SupervisedTrainResult ctx = trainSupervised(shapes, vocabulary, o);
    const SupervisedModel& m = ctx.model;
    const int K = static_cast<int>(m.labels.size());
    QVERIFY(m.labelContext);
    QVERIFY(ctx.seconds.labelContext > 0.0);
    QCOMPARE(int(m.contextClassifiers.size()), K);
    bool usesContext = false;
    for (const auto& c : m.contextClassifiers)
      for (const Stump& st : c.stumps) {
        QVERIFY(st.feature >= 0 && st.feature < 70 + 3 * K);
        usesContext = usesContext || st.feature >= 70;
      }
    QVERIFY2(usesContext, "no second-stage stump uses a context column");
    // Stage 1 is the plain model's classifiers, trained on the same faces.
    for (int l = 0; l < K; ++l) QCOMPARE(m.labelClassifiers[l].stumps.size(), plain.labelClassifiers[l].stumps.size());
    const SupervisedModel again = trainSupervised(shapes, vocabulary, o).model;
    for (int l = 0; l < K; ++l)
      for (std::size_t k = 0; k < m.contextClassifiers[l].stumps.size(); ++k) {
        QCOMPARE(again.contextClassifiers[l].stumps[k].feature, m.contextClassifiers[l].stumps[k].feature);
        QCOMPARE(again.contextClassifiers[l].stumps[k].threshold, m.contextClassifiers[l].stumps[k].threshold);
      }
    // The 6th glasses.
    const Mesh q = readMesh(dir / "60.off");
    Labeling truth = readLabels(dir / "60_labels.txt", q);
    for (int& f : truth.faceLabels)
      if (f >= 0) f = static_cast<int>(std::find(m.labels.begin(), m.labels.end(), truth.names[f]) - m.labels.begin());
    const FaceDescriptors dq = computeFaceDescriptors(q, o.descriptors);
    const Eigen::MatrixXd P = labelProbabilities(m, q, dq);
    QCOMPARE(P.cols(), Eigen::Index(K));
    QVERIFY(((P.rowwise().sum().array() - 1.0).abs() < 1e-12).all());
    const double acc = supervisedLabelingAccuracy(q, labelShape(m, q, P, m.weights), truth.faceLabels);
    QVERIFY2(acc > 0.8, qPrintable(QString::number(acc)));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, labelProbabilities(m, dq));
    QCOMPARE(labelProbabilities(plain, q, dq), labelProbabilities(plain, dq));  // plain: both overloads agree
    // File.
    const fs::path out = tempDir("partscope_test_context_model");
    writeSupervisedModel(out / "ctx.model", m);
    writeSupervisedModel(out / "plain.model", plain);
    QVERIFY(readFileToString(out / "ctx.model").find("\"version\": 3") != std::string::npos);
    QVERIFY(readFileToString(out / "plain.model").find("\"version\": 1") != std::string::npos);
    QVERIFY(readFileToString(out / "plain.model").find("label_context") == std::string::npos);
    const SupervisedModel r = readSupervisedModel(out / "ctx.model");
    QVERIFY(r.labelContext);
    QCOMPARE(r.context.radii, m.context.radii);
    QCOMPARE(r.context.folds, m.context.folds);
    QCOMPARE(labelProbabilities(r, q, dq), P);
    nlohmann::json j = nlohmann::json::parse(readFileToString(out / "ctx.model"));
    j["payload"]["label_context"]["classifiers"].erase(0);
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016llx",
                  static_cast<unsigned long long>(Hasher().text(j["payload"].dump()).digest()));
    j["checksum"] = buf;
    std::ofstream(out / "bad.model") << j.dump(1);
    QVERIFY_THROWS_EXCEPTION(IoError, readSupervisedModel(out / "bad.model"));
    fs::remove_all(out);
    fs::remove_all(cache);
  }

  void spinImagesModelAndMismatch() {
    const SupervisedTrainResult plain = tinyTraining(false), spin = tinyTraining(true);
    QCOMPARE(plain.model.descriptorDims, 70);
    QCOMPARE(spin.model.descriptorDims, 95);
    QVERIFY(spin.model.descriptors.spinImages);
    // The Spin block takes part in the pairing: its k nearest faces join the candidates (same
    // pairs and query faces, so the candidate set can only grow), and the pair classifier sees a
    // sixth similarity entry.
    QVERIFY2(spin.pairSamples > plain.pairSamples, "spin block adds no pairing candidates");
    for (const Stump& st : spin.model.pairClassifier.stumps) QVERIFY(st.feature >= 0 && st.feature < 6);
    for (const Stump& st : plain.model.pairClassifier.stumps) QVERIFY(st.feature >= 0 && st.feature < 5);
    // Model file: the descriptor configuration round-trips; version 2 only with spin images.
    const fs::path dir = tempDir("partscope_test_spin_model");
    writeSupervisedModel(dir / "spin.json", spin.model);
    writeSupervisedModel(dir / "plain.json", plain.model);
    QVERIFY(readFileToString(dir / "spin.json").find("\"version\": 2") != std::string::npos);
    QVERIFY(readFileToString(dir / "plain.json").find("\"version\": 1") != std::string::npos);
    QVERIFY(readFileToString(dir / "plain.json").find("spin") == std::string::npos);
    const SupervisedModel r = readSupervisedModel(dir / "spin.json");
    QVERIFY(r.descriptors.spinImages);
    QCOMPARE(r.descriptors.spinRadius, spin.model.descriptors.spinRadius);
    QCOMPARE(r.descriptors.spinAlphaBins, spin.model.descriptors.spinAlphaBins);
    QCOMPARE(r.descriptors.spinBetaBins, spin.model.descriptors.spinBetaBins);
    QCOMPARE(r.descriptorDims, 95);
    QCOMPARE(r.descriptors.hash(), spin.model.descriptors.hash());
    QVERIFY(!readSupervisedModel(dir / "plain.json").descriptors.spinImages);
    // Inference with the model's own configuration works; descriptors without the Spin block are
    // refused with a clear error, at labelling and at pairing.
    const Mesh a = strip(20), b = strip(24);
    const FaceDescriptors da = computeFaceDescriptors(a, r.descriptors), db = computeFaceDescriptors(b, r.descriptors);
    QCOMPARE(da.dims(), 95);
    QVERIFY(((labelProbabilities(r, a, da).rowwise().sum().array() - 1.0).abs() < 1e-12).all());
    QVERIFY(!pairFeatures(r, a, da, b, db, 1).empty());
    const FaceDescriptors d70 = computeFaceDescriptors(a, plain.model.descriptors);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, labelProbabilities(r, a, d70));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, pairFeatures(r, a, d70, b, db, 1));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, labelProbabilities(plain.model, a, da));
    // Training with spin options on precomputed descriptors that lack the block: refused.
    Labeling la;
    la.faceLabels.assign(a.numFaces(), 0);
    for (int f = 0; f < a.numFaces() / 2; ++f) la.faceLabels[f] = 1;
    SupervisedTrainOptions o;
    o.descriptors = r.descriptors;
    o.labelBoost.rounds = 3;
    o.trainPairClassifier = false;
    QVERIFY_THROWS_EXCEPTION(InvalidInput,
                             trainSupervised({{"a", &a, &la}, {"b", &a, &la}}, {"x", "y"}, o, {d70, d70}));
    // Edited models with a valid checksum: `resealed` writes j with the checksum of its payload, and
    // `refusedWith` reads a file that must be refused with `what` in the message.
    auto resealed = [&](nlohmann::json j, const char* name) {
      char sum[20];
      std::snprintf(sum, sizeof sum, "%016llx",
                    static_cast<unsigned long long>(Hasher().text(j["payload"].dump()).digest()));
      j["checksum"] = std::string(sum);
      writeTextFileAtomically(dir / name, j.dump(1));
      return dir / name;
    };
    auto refusedWith = [](const fs::path& p, const std::string& what) {
      try {
        readSupervisedModel(p);
        return false;
      } catch (const IoError& e) {
        if (std::string(e.what()).find(what) != std::string::npos) return true;
        qWarning("%s", e.what());
        return false;
      }
    };
    // A spin-image model whose spin options disagree with its stored dims (here 4 x 5 bins = 90
    // columns vs 95) is refused as malformed.
    nlohmann::json j = nlohmann::json::parse(readFileToString(dir / "spin.json"));
    j["payload"]["descriptors"]["spin_images"]["alpha_bins"] = 4;
    QVERIFY_THROWS_EXCEPTION(IoError, readSupervisedModel(resealed(j, "inconsistent.json")));
    // Without the spin_images entry the same file reads as a 70-column model: dims 95 disagree.
    j["payload"]["descriptors"].erase("spin_images");
    QVERIFY_THROWS_EXCEPTION(IoError, readSupervisedModel(resealed(j, "dropped.json")));
    // Numbers that do not fit an int: refused, naming the field (get<int>() would cast 1e300,
    // undefined behaviour, and wrap 4294967300 to 4).
    for (const auto& [key, value] :
         std::vector<std::pair<std::string, nlohmann::json>>{{"sdf_rays", 1e300}, {"dims", 4294967300ull}}) {
      nlohmann::json k = nlohmann::json::parse(readFileToString(dir / "spin.json"));
      k["payload"]["descriptors"][key] = value;
      QVERIFY2(refusedWith(resealed(k, "wide.json"), key + " must be a whole number"), key.c_str());
    }
    // Bin counts whose product overflows an int (65536 x 65536) are refused before the layout is computed.
    nlohmann::json k = nlohmann::json::parse(readFileToString(dir / "spin.json"));
    k["payload"]["descriptors"]["gsc_distance_bins"] = 65536;
    k["payload"]["descriptors"]["gsc_angle_bins"] = 65536;
    QVERIFY(refusedWith(resealed(k, "bins.json"), "bin counts must be in [1, 4096]"));
    // Values outside the documented ranges, which used to pass the reader and fail (a negative
    // top_fraction: a negative double cast to size_t, undefined behaviour) only when the model was used.
    using Edit = std::function<void(nlohmann::json&)>;
    const std::vector<std::pair<Edit, std::string>> outOfRange = {
        {[](nlohmann::json& p) { p["pairing"]["top_fraction"] = -1.0; }, "pairing options out of range"},
        {[](nlohmann::json& p) { p["pairing"]["top_fraction"] = 1e300; }, "pairing options out of range"},
        {[](nlohmann::json& p) { p["pairing"]["k"] = 0; }, "pairing options out of range"},
        {[](nlohmann::json& p) { p["pairing"]["query_faces"] = -5; }, "pairing options out of range"},
        {[](nlohmann::json& p) { p["descriptors"]["pca_radii"] = nlohmann::json::array(); }, "radii must not be empty"},
        {[](nlohmann::json& p) { p["descriptors"]["curvature_radii"][0] = -0.01; }, "radii must be finite and > 0"},
        {[](nlohmann::json& p) { p["descriptors"]["sdf_rays"] = 0; }, "sdf_rays must be >= 1"},
        {[](nlohmann::json& p) { p["descriptors"]["geodesic_samples"] = 4; }, "geodesic_samples >= 8"},
        {[](nlohmann::json& p) { p["labels"][1] = p["labels"][0]; }, "label names must be distinct"},
        {[](nlohmann::json& p) { p["compatibility"][0][1] = 7.5; }, "compatibility must be symmetric"},
        {[](nlohmann::json& p) { p["compatibility"][0][0] = 1.0; }, "compatibility must be symmetric"},
        {[](nlohmann::json& p) {
           p["compatibility"][0][1] = -1.0;
           p["compatibility"][1][0] = -1.0;
         },
         "compatibility must be symmetric"},
        {[](nlohmann::json& p) { p["weights"]["theta"] = -1.0; }, "weights must be finite and >= 0"},
        {[](nlohmann::json& p) { p["training_shapes"] = 0; }, "training_shapes must be >= 1"},
    };
    for (const auto& [edit, what] : outOfRange) {
      nlohmann::json e = nlohmann::json::parse(readFileToString(dir / "spin.json"));
      edit(e["payload"]);
      QVERIFY2(refusedWith(resealed(e, "range.json"), what), what.c_str());
    }
    // The unedited file, resealed the same way, still reads (the edits alone are refused).
    QCOMPARE(readSupervisedModel(resealed(nlohmann::json::parse(readFileToString(dir / "spin.json")), "same.json"))
                 .labels.size(),
             readSupervisedModel(dir / "spin.json").labels.size());
    fs::remove_all(dir);
  }

  void badTrainingInput() {
    const Mesh a = strip(10);
    Labeling good, shortL;
    good.faceLabels.assign(a.numFaces(), 0);
    for (int f = 0; f < a.numFaces() / 2; ++f) good.faceLabels[f] = 1;
    shortL.faceLabels.assign(a.numFaces() - 1, 0);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainSupervised({}, {"x", "y"}));
    // One shape: the thesis's single stage, with a warning; no label context, no pair classifier.
    SupervisedTrainOptions one;
    one.labelBoost.rounds = 10;
    one.maxFacesPerShape = 200;
    const SupervisedTrainResult r1 = trainSupervised({{"a", &a, &good}}, {"x", "y"}, one);
    QCOMPARE(r1.model.trainingShapes, 1);
    QVERIFY(!r1.model.labelContext);
    QVERIFY(r1.model.pairClassifier.stumps.empty());
    QCOMPARE(static_cast<int>(r1.model.labelClassifiers.size()), 2);
    QVERIFY(std::any_of(r1.warnings.begin(), r1.warnings.end(),
                        [](const std::string& w) { return w.find("one training shape") != std::string::npos; }));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainSupervised({{"a", &a, &good}, {"b", &a, &shortL}}, {"x", "y"}));
    // Two labels of one name: the model file could not be read back (names must be distinct there).
    try {
      trainSupervised({{"a", &a, &good}, {"b", &a, &good}}, {"x", "x"});
      QFAIL("two labels named x were accepted");
    } catch (const InvalidInput& e) {
      QVERIFY2(std::string(e.what()).find("distinct") != std::string::npos, e.what());
    }
    Labeling outOfRange = good;
    outOfRange.faceLabels[0] = 5;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainSupervised({{"a", &a, &good}, {"b", &a, &outOfRange}}, {"x", "y"}));
    // A label in one shape only is reported; a vocabulary label in no shape is left out.
    Labeling third = good;
    third.faceLabels[0] = 2;
    SupervisedTrainOptions o;
    o.descriptors.geodesicSamples = 8;
    o.labelBoost.rounds = 5;
    o.trainPairClassifier = false;
    const SupervisedTrainResult r = trainSupervised({{"a", &a, &good}, {"b", &a, &third}}, {"x", "y", "z", "w"}, o);
    QCOMPARE(r.model.labels, (std::vector<std::string>{"x", "y", "z"}));
    bool once = false, absent = false;
    for (const auto& w : r.warnings) {
      once |= w.find("'z' occurs in one training shape only") != std::string::npos;
      absent |= w.find("'w' occurs in no training shape") != std::string::npos;
    }
    QVERIFY(once && absent);
    QVERIFY(r.model.pairClassifier.stumps.empty());
    FaceDescriptors d = computeFaceDescriptors(a, o.descriptors);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, pairFeatures(r.model, a, d, a, d));
  }

  void jointLabelingInvariants() {
    const SupervisedModel m = tinyModel();
    const Mesh a = strip(20), b = strip(24);
    FaceDescriptorOptions o = m.descriptors;
    const FaceDescriptors da = computeFaceDescriptors(a, o), db = computeFaceDescriptors(b, o);
    const Eigen::MatrixXd pa = labelProbabilities(m, a, da), pb = labelProbabilities(m, b, db);
    QVERIFY(((pa.rowwise().sum().array() - 1.0).abs() < 1e-12).all());
    const std::vector<InterArc> arcs = pairFeatures(m, a, da, b, db, 1);
    QVERIFY(!arcs.empty());
    for (const auto& arc : arcs)
      QVERIFY(arc.eta > 0 && arc.eta < 1 && arc.faceA < a.numFaces() && arc.faceB < b.numFaces());
    const JointLabelingResult j = jointLabeling(m, a, pa, b, pb, arcs, m.weights);
    QCOMPARE(int(j.labelsA.size()), a.numFaces());
    QCOMPARE(int(j.labelsB.size()), b.numFaces());
    // Deterministic.
    const JointLabelingResult j2 = jointLabeling(m, a, pa, b, pb, pairFeatures(m, a, da, b, db, 1), m.weights);
    QVERIFY(j.labelsA == j2.labelsA && j.labelsB == j2.labelsB);
    // Huge smoothness: one label per (connected) shape.
    const std::vector<int> s = labelShape(m, a, pa, {100.0, 100.0, 0.0});
    QVERIFY(std::all_of(s.begin(), s.end(), [&](int l) { return l == s[0]; }));
    // Wrong descriptor size is rejected.
    FaceDescriptors bad = da;
    bad.values.conservativeResize(Eigen::NoChange, bad.values.cols() - 1);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, labelProbabilities(m, a, bad));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, jointLabeling(m, a, pa, b, pb, arcs, {-1.0, 0.1, 0.1}));
  }

  void deterministicTrainingAndCancel() {
    const SupervisedModel a = tinyModel(), b = tinyModel();
    QCOMPARE(a.labelClassifiers.size(), b.labelClassifiers.size());
    for (std::size_t l = 0; l < a.labelClassifiers.size(); ++l) {
      QCOMPARE(a.labelClassifiers[l].stumps.size(), b.labelClassifiers[l].stumps.size());
      for (std::size_t i = 0; i < a.labelClassifiers[l].stumps.size(); ++i) {
        QCOMPARE(a.labelClassifiers[l].stumps[i].feature, b.labelClassifiers[l].stumps[i].feature);
        QCOMPARE(a.labelClassifiers[l].stumps[i].threshold, b.labelClassifiers[l].stumps[i].threshold);
      }
    }
    auto token = std::make_shared<CancelToken>();
    token->cancel();
    const RunControl cancelled([](double, std::string_view) {}, token);
    const Mesh m = strip(30);
    QVERIFY_THROWS_EXCEPTION(Cancelled, computeFaceDescriptors(m, {}, cancelled));
  }

  void gridSearchPicksFromGrid() {
    const SupervisedModel m = tinyModel();
    const Mesh a = strip(40), b = strip(30);
    Labeling la, lb;
    for (int f = 0; f < a.numFaces(); ++f) la.faceLabels.push_back(a.faceCentroids()(f, 0) < 20 ? 0 : 1);
    for (int f = 0; f < b.numFaces(); ++f) lb.faceLabels.push_back(b.faceCentroids()(f, 0) < 15 ? 0 : 1);
    FaceDescriptorOptions o = m.descriptors;
    std::vector<ValidationShape> vs{{&a, &la, computeFaceDescriptors(a, o)}, {&b, &lb, computeFaceDescriptors(b, o)}};
    GridSearchOptions g;
    g.thetaGrid = {0.0, 1.0};
    g.lengthGrid = {0.0, 1.0};
    g.etaGrid = {0.0, 1.0};
    const GridSearchResult r = gridSearchWeights(m, vs, g);
    // 4 + 9 single-shape evaluations, 2 + 3 pair evaluations.
    QCOMPARE(r.evaluations, 18);
    QVERIFY(r.bestLabelingAccuracy >= 0.0 && r.bestLabelingAccuracy <= 1.0);
    QVERIFY(r.best.theta >= 0 && r.best.length >= 0 && r.best.eta >= 0);
    QVERIFY(reachableFromGrid(r.best.theta, g.thetaGrid, g.refineFactor));
    QVERIFY(reachableFromGrid(r.best.length, g.lengthGrid, g.refineFactor));
    QVERIFY(reachableFromGrid(r.best.eta, g.etaGrid, g.refineFactor));
    // The best found is at least as good as any level-1 point (here: no smoothing at all).
    double plain = 0;
    for (const auto& v : vs)
      plain += supervisedLabelingAccuracy(
          *v.mesh, labelShape(m, *v.mesh, labelProbabilities(m, *v.mesh, v.descriptors), {0, 0, 0}),
          v.truth->faceLabels);
    QVERIFY(r.bestLabelingAccuracy >= plain / 2 - 1e-12);
  }

  void gridSearchEvalWithinGridAndDeterministic() {
    // The whole protocol with the grid search on examples/glasses (6 shapes, in the repository):
    // learnFraction 0.5 gives 2 learn + 2 grid-search shapes (so the w_eta stage has a validation
    // pair) and 2 test shapes per run. Reduced boosting and a small non-default grid keep it fast
    // and check that the grid options reach the search.
    const fs::path src = test::examples() / "glasses";
    if (!fs::is_regular_file(src / "46.off")) QSKIP("examples/glasses not found");
    const ShapeSet set = loadShapeSet(src);
    QCOMPARE(set.numLoaded(), 6);
    const fs::path cache = tempDir("partscope_test_grid_eval");
    SupervisedEvalOptions o;
    o.runs = 2;
    o.seed = 11;
    o.gridSearch = true;
    o.learnFraction = 0.5;
    o.train.descriptors.cacheDir = cache;
    o.train.maxFacesPerShape = 300;
    o.train.labelBoost.rounds = 30;
    o.train.pairBoost.rounds = 20;
    o.train.pairing.queryFaces = 300;
    o.train.pairing.trainingQueryFaces = 100;
    o.grid.thetaGrid = {0.0, 0.3, 3.0};
    o.grid.lengthGrid = {0.0, 0.3};
    o.grid.etaGrid = {0.0, 1.0};
    o.grid.refineFactor = 2.0;
    const SupervisedEvalResult a = evaluateSupervised(set, o);
    QCOMPARE(int(a.runs.size()), 2);
    for (const SupervisedRunResult& run : a.runs) {
      QCOMPARE(int(run.trainShapes.size()), 2);
      QCOMPARE(int(run.validationShapes.size()), 2);
      QCOMPARE(int(run.testShapes.size()), 2);
      QVERIFY2(reachableFromGrid(run.weights.theta, o.grid.thetaGrid, o.grid.refineFactor),
               qPrintable(QString("w_theta %1").arg(run.weights.theta)));
      QVERIFY2(reachableFromGrid(run.weights.length, o.grid.lengthGrid, o.grid.refineFactor),
               qPrintable(QString("w_l %1").arg(run.weights.length)));
      QVERIFY2(reachableFromGrid(run.weights.eta, o.grid.etaGrid, o.grid.refineFactor),
               qPrintable(QString("w_eta %1").arg(run.weights.eta)));
    }
    // Same seed: the same splits, weights and accuracies, bit for bit, also on one thread (the
    // descriptors now come from the cache, so this also checks cached == computed).
    auto same = [](const SupervisedEvalResult& x, const SupervisedEvalResult& y) {
      if (x.runs.size() != y.runs.size()) return false;
      for (std::size_t i = 0; i < x.runs.size(); ++i) {
        const SupervisedRunResult &p = x.runs[i], &q = y.runs[i];
        if (p.trainShapes != q.trainShapes || p.validationShapes != q.validationShapes ||
            p.testShapes != q.testShapes || p.weights.theta != q.weights.theta ||
            p.weights.length != q.weights.length || p.weights.eta != q.weights.eta ||
            p.correspondenceMean != q.correspondenceMean ||
            p.knowledgeOnlyCorrespondenceMean != q.knowledgeOnlyCorrespondenceMean ||
            p.labelingMean != q.labelingMean || p.knowledgeOnlyLabelingMean != q.knowledgeOnlyLabelingMean)
          return false;
      }
      return x.correspondenceMean == y.correspondenceMean && x.labelingMean == y.labelingMean;
    };
    QVERIFY2(same(a, evaluateSupervised(set, o)), "same seed, different result");
    {
      const tbb::global_control oneThread(tbb::global_control::max_allowed_parallelism, 1);
      QVERIFY2(same(a, evaluateSupervised(set, o)), "one thread gives a different result");
    }
    // A different seed gives different splits (the seed is not ignored).
    o.seed = 12;
    const SupervisedEvalResult c = evaluateSupervised(set, o);
    QVERIFY(c.runs[0].testShapes != a.runs[0].testShapes || c.runs[1].testShapes != a.runs[1].testShapes ||
            c.runs[0].trainShapes != a.runs[0].trainShapes);
    fs::remove_all(cache);
  }

  void realSubsetAccuracy() {
    PARTSCOPE_REQUIRE_SHARED_DATA();
    // The 8 smallest Glasses (3.1K-5.7K faces) in a folder of their own: 5 learn, 3 test.
    const fs::path dir = tempDir("partscope_test_glasses");
    for (const char* id : {"52", "58", "47", "60", "46", "53", "55", "51"}) {
      fs::copy_file(test::sharedData() / "labeledDb/Glasses" / (std::string(id) + ".off"),
                    dir / (std::string(id) + ".off"));
      fs::copy_file(test::sharedData() / "labeledDb/Glasses" / (std::string(id) + "_labels.txt"),
                    dir / (std::string(id) + "_labels.txt"));
    }
    const ShapeSet set = loadShapeSet(dir);
    QCOMPARE(set.numLoaded(), 8);
    SupervisedEvalOptions o;
    o.runs = 1;
    o.seed = 3;
    o.gridSearch = false;
    o.train.descriptors.cacheDir = dir / "cache";
    o.train.maxFacesPerShape = 1000;
    o.train.labelBoost.rounds = 100;
    o.train.pairBoost.rounds = 50;
    o.train.pairing.queryFaces = 600;
    const SupervisedEvalResult r = evaluateSupervised(set, o);
    QCOMPARE(int(r.runs.size()), 1);
    QCOMPARE(int(r.runs[0].testShapes.size()), 3);
    QCOMPARE(int(r.runs[0].pairs.size()), 3);
    qInfo("Glasses subset: correspondence %.3f (knowledge only %.3f), labeling %.3f (knowledge only %.3f)",
          r.correspondenceMean, r.knowledgeOnlyCorrespondenceMean, r.labelingMean, r.knowledgeOnlyLabelingMean);
    // Full options on these 8 shapes gave 90.5-94.8% over 4 seeds (eval supervised --runs 4).
    QVERIFY2(r.correspondenceMean > 0.85, "joint correspondence accuracy below 85%");
    QVERIFY2(r.labelingMean > 0.85, "labeling accuracy below 85%");
    QVERIFY2(r.knowledgeOnlyCorrespondenceMean > 0.85, "knowledge-only correspondence below 85%");
    // Same seed, same numbers (descriptors now come from the cache).
    const SupervisedEvalResult r2 = evaluateSupervised(set, o);
    QCOMPARE(r2.correspondenceMean, r.correspondenceMean);
    fs::remove_all(dir);
  }
};

QTEST_GUILESS_MAIN(TestSupervisedPipeline)
#include "test_supervised_pipeline.moc"
