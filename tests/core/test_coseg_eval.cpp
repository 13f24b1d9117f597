// Hungarian assignment (vs brute force), the set labeling accuracy of thesis eq. 4.12, and the
// comparison of two labelings of one mesh (eval/label_comparison.h).
#include <QtTest>
#include <algorithm>
#include <functional>
#include <numeric>
#include <random>

#include "eval/label_comparison.h"
#include "eval/labeling_accuracy.h"
#include "eval/result_folder.h"
#include "mesh/mesh_io.h"
#include "mesh/shape_set.h"
#include <QTemporaryDir>
#include <filesystem>
#include "test_meshes.h"
#include "util/errors.h"

using namespace partscope;
using partscope::test::planeGrid;
using partscope::test::uvSphere;

class TestCosegEval : public QObject {
  Q_OBJECT
 private slots:
  void hungarianMatchesBruteForce_data() {
    QTest::addColumn<int>("rows");
    QTest::addColumn<int>("cols");
    QTest::addColumn<int>("seed");
    for (int r = 1; r <= 6; ++r)
      for (int c = 1; c <= 6; ++c)
        for (int s = 0; s < 3; ++s) QTest::addRow("%dx%d-%d", r, c, s) << r << c << s;
  }
  void hungarianMatchesBruteForce() {
    QFETCH(int, rows);
    QFETCH(int, cols);
    QFETCH(int, seed);
    std::mt19937 rng(seed * 100 + rows * 10 + cols);
    std::uniform_int_distribution<int> d(-5, 20);  // integers: many ties, negatives
    Eigen::MatrixXd S(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) S(i, j) = d(rng);
    // Brute force over permutations of the larger side.
    double best = -1e300;
    const int n = std::max(rows, cols);
    std::vector<int> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    do {
      double t = 0.0;
      for (int i = 0; i < rows; ++i)
        if (perm[i] < cols) t += S(i, perm[i]);
      best = std::max(best, t);
    } while (std::next_permutation(perm.begin(), perm.end()));
    const AssignmentResult r = hungarianMaximize(S);
    QCOMPARE(r.total, best);
    // One-to-one and consistent with the total.
    std::vector<int> used(cols, 0);
    double t = 0.0;
    int matched = 0;
    for (int i = 0; i < rows; ++i)
      if (r.rowToColumn[i] >= 0) {
        QVERIFY(++used[r.rowToColumn[i]] == 1);
        t += S(i, r.rowToColumn[i]);
        ++matched;
      }
    QCOMPARE(t, best);
    QCOMPARE(matched, std::min(rows, cols));
  }
  void hungarianBadInput() {
    Eigen::MatrixXd S(2, 2);
    S << 1, std::nan(""), 0, 1;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, hungarianMaximize(S));
  }
  void setAccuracyUsesOneMatchingForTheSet() {
    // Shape A: labels swapped relative to truth (found 0 = truth 1); shape B: identity. Any single
    // matching gets one shape fully right and the other fully wrong, so a per-shape matching
    // (which would give 100% each) must not be used.
    Eigen::VectorXd areas = Eigen::VectorXd::Ones(4);
    std::vector<int> tA{0, 0, 1, 1}, fA{1, 1, 0, 0};
    std::vector<int> tB{0, 0, 1, 1}, fB{0, 0, 1, 1};
    // Shape C tips the balance towards the identity.
    std::vector<int> tC{0, 0, 1, 1}, fC{0, 0, 1, 0};
    std::vector<LabeledShapeView> v{{&areas, &fA, &tA}, {&areas, &fB, &tB}, {&areas, &fC, &tC}};
    const SetAccuracyResult r = setLabelingAccuracy(v, 2, 2);
    QCOMPARE(r.foundToTruth, (std::vector<int>{0, 1}));
    QCOMPARE(r.perShape[0], 0.0);
    QCOMPARE(r.perShape[1], 1.0);
    QCOMPARE(r.perShape[2], 0.75);
    QCOMPARE(r.mean, 1.75 / 3.0);
  }
  void accuracyIsAreaWeighted() {
    Eigen::VectorXd areas(3);
    areas << 1.0, 2.0, 5.0;
    std::vector<int> t{0, 1, 1}, f{0, 0, 1};
    QCOMPARE(labelingAccuracy(areas, f, t, {0, 1}), 6.0 / 8.0);
    // Unlabelled truth faces are ignored; unlabelled found faces count as wrong.
    std::vector<int> t2{0, -1, 1}, f2{-1, 0, 1};
    QCOMPARE(labelingAccuracy(areas, f2, t2, {0, 1}), 5.0 / 6.0);
    // More found labels than truth labels: the extra one matches nothing.
    std::vector<LabeledShapeView> v{{&areas, &f, &t}};
    std::vector<int> f3{2, 0, 1};
    v[0].found = &f3;
    const SetAccuracyResult r = setLabelingAccuracy(v, 3, 2);
    // Scores: (2,0) = 1/8, (0,1) = 2/8, (1,1) = 5/8; best: 1 -> 1 and 2 -> 0, label 0 unmatched.
    QCOMPARE(r.foundToTruth, (std::vector<int>{-1, 1, 0}));
    QCOMPARE(r.perShape[0], 6.0 / 8.0);
  }
  // The set overlap: each shape's faces weigh area / the shape's area, ids out of range and unlabelled count
  // nowhere, a shape without area adds nothing.
  void setOverlapWeighsEveryShapeTheSame() {
    Eigen::VectorXd small(3), big(2), none = Eigen::VectorXd::Zero(1);
    small << 1.0, 2.0, 5.0;
    big << 30.0, 10.0;
    std::vector<int> a1{0, 1, 1}, b1{1, 1, -1}, a2{0, 7}, b2{0, 0}, a3{0}, b3{1};
    const Eigen::MatrixXd o = setLabelOverlap({{&small, &a1, &b1}, {&big, &a2, &b2}, {&none, &a3, &b3}}, 2, 2);
    QCOMPARE(o.rows(), Eigen::Index(2));
    QCOMPARE(o(0, 0), 30.0 / 40.0);
    QCOMPARE(o(0, 1), 1.0 / 8.0);
    QCOMPARE(o(1, 1), 2.0 / 8.0);  // face 2 of the first shape is unlabelled in b, face 1 of the second is id 7
    QCOMPARE(o(1, 0), 0.0);
    std::vector<int> shortA{0};
    QVERIFY_THROWS_EXCEPTION(InvalidInput, setLabelOverlap({{&small, &shortA, &b1}}, 2, 2));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, setLabelOverlap({{&small, &a1, &b1}}, -1, 2));
  }
  void badInput() {
    Eigen::VectorXd areas = Eigen::VectorXd::Ones(2);
    std::vector<int> t{0, 1}, f{0, 5};
    std::vector<LabeledShapeView> v{{&areas, &f, &t}};
    QVERIFY_THROWS_EXCEPTION(InvalidInput, setLabelingAccuracy(v, 2, 2));
    std::vector<int> shortF{0};
    v[0].found = &shortF;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, setLabelingAccuracy(v, 2, 2));
  }
  // --- compareLabelings ---
  // A 4 x 4 grid: 32 triangles of equal area; label k covers the faces [8k, 8k + 8).
  static Labeling quarters(const std::vector<std::string>& names, const std::vector<int>& idOfQuarter) {
    Labeling l = Labeling::unlabelled(32);
    for (const auto& n : names) l.labelId(n);
    for (int f = 0; f < 32; ++f)
      l.faceLabels[static_cast<std::size_t>(f)] = idOfQuarter[static_cast<std::size_t>(f / 8)];
    return l;
  }
  void comparisonOfIdenticalAndRenamedLabelings() {
    const Mesh m = planeGrid(4);
    const Labeling ref = quarters({"a", "b", "c", "d"}, {0, 1, 2, 3});
    // Same names, other ids: matched by name.
    const Labeling byName = quarters({"d", "c", "b", "a"}, {3, 2, 1, 0});
    LabelComparisonResult r = compareLabelings(m, byName, ref);
    QCOMPARE(r.matchingUsed, LabelMatching::ByName);
    QCOMPARE(r.agreement, 1.0);
    QCOMPARE(r.differingFaces, 0);
    QVERIFY(r.confusions.empty());
    QCOMPARE(r.labelToReference, (std::vector<int>{3, 2, 1, 0}));
    for (const auto& p : r.parts) QCOMPARE(p.iou, 1.0);
    QVERIFY(std::abs(r.comparedArea - 1.0) < 1e-12);
    // Cluster names the reference does not have: Auto falls back to the best matching.
    const Labeling clusters = quarters({"c0", "c1", "c2", "c3"}, {2, 0, 3, 1});
    r = compareLabelings(m, clusters, ref);
    QCOMPARE(r.matchingUsed, LabelMatching::Best);
    QCOMPARE(r.agreement, 1.0);
    QCOMPARE(r.labelToReference, (std::vector<int>{1, 3, 0, 2}));
    // Forced by name, nothing matches: every face differs.
    r = compareLabelings(m, clusters, ref, {LabelMatching::ByName});
    QCOMPARE(r.agreement, 0.0);
    QCOMPARE(r.differingFaces, 32);
    QCOMPARE(r.labelToReference, (std::vector<int>{-1, -1, -1, -1}));
  }
  void comparisonCountsChangedFacesAndConfusions() {
    const Mesh m = planeGrid(4);
    const Labeling ref = quarters({"a", "b", "c", "d"}, {0, 1, 2, 3});
    Labeling l = ref;
    for (int f : {0, 1, 2}) l.faceLabels[static_cast<std::size_t>(f)] = 1;  // 3 faces of "a" painted "b"
    l.faceLabels[20] = kUnlabelled;                                         // 1 face of "c" unpainted
    const LabelComparisonResult r = compareLabelings(m, l, ref);
    const double a = 1.0 / 32;
    QCOMPARE(r.differingFaces, 4);
    QVERIFY(std::abs(r.agreement - 28.0 / 32) < 1e-12);
    for (int f = 0; f < 32; ++f) QCOMPARE(r.differs[static_cast<std::size_t>(f)] != 0, f <= 2 || f == 20);
    QCOMPARE(r.confusions.size(), std::size_t(2));
    QCOMPARE(r.confusions[0].label, 1);  // the larger confusion first
    QCOMPARE(r.confusions[0].referenceLabel, 0);
    QVERIFY(std::abs(r.confusions[0].area - 3 * a) < 1e-12);
    QCOMPARE(r.confusions[1].label, -1);
    QCOMPARE(r.confusions[1].referenceLabel, 2);
    // IoU: "a" keeps 5 of its 8 faces; "b" covers its 8 plus 3 of "a"; "c" 7 of 8.
    QVERIFY(std::abs(r.parts[0].iou - 5.0 / 8) < 1e-12);
    QVERIFY(std::abs(r.parts[1].iou - 8.0 / 11) < 1e-12);
    QVERIFY(std::abs(r.parts[2].iou - 7.0 / 8) < 1e-12);
    QCOMPARE(r.parts[3].iou, 1.0);
    QVERIFY(std::abs(r.meanIou - (5.0 / 8 + 8.0 / 11 + 7.0 / 8 + 1.0) / 4) < 1e-12);  // the parts' mean
    QVERIFY(std::abs(r.parts[0].agreeing - 5 * a) < 1e-12);
    // The overlap matrix holds every face once, unlabelled in the last row.
    QVERIFY(std::abs(r.overlap.sum() - 1.0) < 1e-12);
    QVERIFY(std::abs(r.overlap(4, 2) - a) < 1e-12);
  }
  void comparisonIgnoresFacesTheReferenceLeavesUnlabelled() {
    const Mesh m = planeGrid(4);
    Labeling ref = quarters({"a", "b"}, {0, 0, 1, 1});
    for (int f = 0; f < 8; ++f) ref.faceLabels[static_cast<std::size_t>(f)] = kUnlabelled;
    const Labeling l = quarters({"b", "a"}, {0, 1, 0, 0});  // faces 0-7 "b": the reference has no opinion
    const LabelComparisonResult r = compareLabelings(m, l, ref);
    QVERIFY(std::abs(r.comparedArea - 0.75) < 1e-12);
    QCOMPARE(r.agreement, 1.0);
    QCOMPARE(r.differingFaces, 0);
    QVERIFY(std::abs(r.parts[1].iou - 16.0 / 24) < 1e-12);  // "b" also claims the 8 unlabelled faces
    QVERIFY(std::abs(r.meanIou - (1.0 + 16.0 / 24) / 2) < 1e-12);
  }
  // The best matching is the injective map with the most agreeing area (brute force over all maps
  // of 3 labels into 4 reference labels, and of 4 into 3), on a sphere's unequal face areas.
  void bestMatchingMatchesBruteForce_data() {
    QTest::addColumn<int>("numLabels");
    QTest::addColumn<int>("numReference");
    QTest::addColumn<int>("seed");
    for (int s = 0; s < 4; ++s) {
      QTest::addRow("3-into-4-%d", s) << 3 << 4 << s;
      QTest::addRow("4-into-3-%d", s) << 4 << 3 << s;
    }
  }
  void bestMatchingMatchesBruteForce() {
    QFETCH(int, numLabels);
    QFETCH(int, numReference);
    QFETCH(int, seed);
    const Mesh m = uvSphere(1.0, 6, 8);
    std::mt19937 rng(static_cast<unsigned>(seed));
    Labeling l = Labeling::unlabelled(m.numFaces()), ref = Labeling::unlabelled(m.numFaces());
    for (int k = 0; k < numLabels; ++k) l.labelId("x" + std::to_string(k));
    for (int k = 0; k < numReference; ++k) ref.labelId("r" + std::to_string(k));
    for (int f = 0; f < m.numFaces(); ++f) {
      // Correlated but noisy, with some unlabelled faces on both sides.
      const int base = f * numReference / m.numFaces();
      ref.faceLabels[static_cast<std::size_t>(f)] = rng() % 10 == 0 ? kUnlabelled : base;
      l.faceLabels[static_cast<std::size_t>(f)] =
          rng() % 10 == 0 ? kUnlabelled : static_cast<int>(rng() % 3 == 0 ? rng() % numLabels : base % numLabels);
    }
    const LabelComparisonResult r = compareLabelings(m, l, ref, {LabelMatching::Best});
    double best = 0.0, total = 0.0;
    for (int f = 0; f < m.numFaces(); ++f)
      if (ref.faceLabels[static_cast<std::size_t>(f)] >= 0) total += m.faceAreas()[f];
    std::vector<int> map(static_cast<std::size_t>(numLabels));
    std::function<void(int, std::vector<char>&)> search = [&](int i, std::vector<char>& used) {
      if (i == numLabels) {
        double good = 0.0;
        for (int f = 0; f < m.numFaces(); ++f) {
          const int x = l.faceLabels[static_cast<std::size_t>(f)], t = ref.faceLabels[static_cast<std::size_t>(f)];
          if (t >= 0 && x >= 0 && map[static_cast<std::size_t>(x)] == t) good += m.faceAreas()[f];
        }
        best = std::max(best, good / total);
        return;
      }
      for (int j = -1; j < numReference; ++j) {
        if (j >= 0 && used[static_cast<std::size_t>(j)]) continue;
        map[static_cast<std::size_t>(i)] = j;
        if (j >= 0) used[static_cast<std::size_t>(j)] = 1;
        search(i + 1, used);
        if (j >= 0) used[static_cast<std::size_t>(j)] = 0;
      }
    };
    std::vector<char> used(static_cast<std::size_t>(numReference), 0);
    search(0, used);
    QVERIFY2(std::abs(r.agreement - best) < 1e-12, qPrintable(QString("%1 vs %2").arg(r.agreement).arg(best)));
    // One-to-one.
    std::vector<int> seen;
    for (int j : r.labelToReference)
      if (j >= 0) seen.push_back(j);
    std::sort(seen.begin(), seen.end());
    QVERIFY(std::adjacent_find(seen.begin(), seen.end()) == seen.end());
  }
  void resultFolderScoredAsASet() {
    // Cubes 1-4 with truth top (faces 0-5) / bottom (6-11), equal areas; 5 has no truth. Results:
    // 1 and 3 as the truth under names A/B, 2 the other way round (its file lists B first), 4 none.
    namespace fs = std::filesystem;
    QTemporaryDir tmp;
    const fs::path truthDir = fs::path(tmp.path().toStdString()) / "truth",
                   out = fs::path(tmp.path().toStdString()) / "out";
    fs::create_directories(truthDir);
    fs::create_directories(out);
    const Mesh cube = test::unitCube();
    auto halves = [](const std::string& first, const std::string& second, bool swap) {
      Labeling l = Labeling::unlabelled(12);
      l.labelId(first);
      l.labelId(second);
      for (int f = 0; f < 12; ++f) l.faceLabels[f] = (f < 6) != swap ? 0 : 1;
      return l;
    };
    for (const char* id : {"1", "2", "3", "4", "5"}) writeMesh(truthDir / (std::string(id) + ".off"), cube);
    for (const char* id : {"1", "2", "3", "4"})
      writeLabels(truthDir / (std::string(id) + "_labels.txt"), cube, halves("top", "bottom", false));
    writeLabels(out / "1.json", cube, halves("A", "B", false));
    writeLabels(out / "2.json", cube, halves("B", "A", false));  // B on the top
    writeLabels(out / "3.json", cube, halves("A", "B", false));
    const ShapeSet truth = loadShapeSet(truthDir);
    const ResultFolderScores s = scoreResultFolder(truth, out, ResultMatching::Set);
    QCOMPARE(s.evaluated, 4);
    QCOMPARE(s.resultVocabulary.names, (std::vector<std::string>{"A", "B"}));
    QCOMPARE(s.foundToTruth, (std::vector<int>{0, 1}));
    const std::vector<double> want{1.0, 0.0, 1.0, 0.0};
    for (int k = 0; k < 4; ++k) QCOMPARE(s.shapes[k].accuracy, want[k]);
    QCOMPARE(s.mean, 0.5);
    for (int k = 0; k < 4; ++k) QCOMPARE(s.shapes[k].meanIou, want[k]);  // both parts right, or both wrong
    QCOMPARE(s.meanIou, 0.5);
    QCOMPARE(s.shapes[1].result.faceLabels[0], 1);  // 2's "B" is id 1 of the merged names
    QCOMPARE(s.shapes[1].result.names, s.resultVocabulary.names);
    QVERIFY2(QString::fromStdString(s.shapes[3].problem).contains("no result file"), s.shapes[3].problem.c_str());
    QVERIFY(s.shapes[3].resultFile.empty());
    QVERIFY(!s.shapes[4].evaluated);
    QCOMPARE(s.shapes[4].problem, std::string("skipped: no ground-truth label file"));
    // In the truth's ids: A is top (0), B bottom (1); shape 2's top is therefore "bottom".
    const ResultsInTruthLabels shown = resultsInTruthLabels(truth, s);
    QCOMPARE(shown.names, truth.vocabulary);
    QCOMPARE(shown.labels[0]->faceLabels, truth.shapes[0].labels->faceLabels);
    QCOMPARE(shown.labels[1]->faceLabels[0], 1);
    QVERIFY(!shown.labels[4]);
    // Per shape, 2 is cut right; by name, nothing matches "top" or "bottom".
    QCOMPARE(scoreResultFolder(truth, out, ResultMatching::Shape).mean, 0.75);
    QCOMPARE(scoreResultFolder(truth, out, ResultMatching::Shape).meanIou, 0.75);
    QCOMPARE(scoreResultFolder(truth, out, ResultMatching::Names).mean, 0.0);
    QVERIFY_THROWS_EXCEPTION(IoError, scoreResultFolder(truth, out / "1.json", ResultMatching::Set));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, scoreResultFolder(loadShapeSet(out), out, ResultMatching::Set));
    // A third result label that matches no truth label is shown after the truth's, as unmatched.
    Labeling three = halves("A", "B", false);
    three.labelId("C");
    three.faceLabels[11] = 2;
    writeLabels(out / "4.json", cube, three);
    const ResultFolderScores s3 = scoreResultFolder(truth, out, ResultMatching::Set);
    QCOMPARE(s3.foundToTruth, (std::vector<int>{0, 1, -1}));
    QVERIFY(std::abs(s3.shapes[3].meanIou - (1.0 + 5.0 / 6) / 2) < 1e-12);  // "C" takes a face of "bottom"
    const ResultsInTruthLabels shown3 = resultsInTruthLabels(truth, s3);
    QCOMPARE(shown3.names, (std::vector<std::string>{"top", "bottom", "C (unmatched)"}));
    QCOMPARE(shown3.labels[3]->faceLabels[11], 2);
    QCOMPARE(static_cast<int>(shown3.colours.size()), 3);
    QVERIFY_THROWS_EXCEPTION(InvalidInput,
                             resultsInTruthLabels(truth, scoreResultFolder(truth, out, ResultMatching::Shape)));
  }
  void resultFolderRenamed() {
    // Cubes 1-4: results 1 and 2 with labels A/B (2 lists B first), 3 corrupt, 4 without a result.
    // Renaming A -> top and Z -> nothing: 1 and 2 are written with A renamed in their own ids, 3 is
    // skipped with its reason, 4 is not part of the result, Z is reported as unused.
    namespace fs = std::filesystem;
    QTemporaryDir tmp;
    const fs::path root(tmp.path().toStdString());
    const fs::path shapes = root / "shapes", res = root / "res", out = root / "named";
    fs::create_directories(shapes);
    fs::create_directories(res);
    const Mesh cube = test::unitCube();
    for (const char* id : {"1", "2", "3", "4"}) writeMesh(shapes / (std::string(id) + ".off"), cube);
    auto halves = [](const std::string& first, const std::string& second) {
      Labeling l = Labeling::unlabelled(12);
      l.labelId(first);
      l.labelId(second);
      for (int f = 0; f < 12; ++f) l.faceLabels[f] = f < 6 ? 0 : 1;
      return l;
    };
    writeLabels(res / "1.json", cube, halves("A", "B"));
    writeLabels(res / "2.json", cube, halves("B", "A"));
    {
      std::FILE* f = std::fopen((res / "3.json").string().c_str(), "w");
      QVERIFY(f);
      std::fputs("{not json", f);
      std::fclose(f);
    }
    const RenameResultFolderReport r = renameResultFolder(shapes, res, {{"A", "top"}, {"Z", "none"}}, out);
    QCOMPARE(static_cast<int>(r.written.size()), 2);
    QCOMPARE(r.written[0].from, res / "1.json");
    QCOMPARE(r.written[1].to, out / "2.json");
    QCOMPARE(static_cast<int>(r.skipped.size()), 1);
    QCOMPARE(r.skipped[0].first, std::string("3"));
    QVERIFY2(QString::fromStdString(r.skipped[0].second).contains("3.json"), r.skipped[0].second.c_str());
    QCOMPARE(r.unusedNames, (std::vector<std::string>{"Z"}));
    const Labeling one = readLabels(out / "1.json", cube), two = readLabels(out / "2.json", cube);
    QCOMPARE(one.names, (std::vector<std::string>{"top", "B"}));
    QCOMPARE(two.names, (std::vector<std::string>{"B", "top"}));  // its own ids kept
    QCOMPARE(two.faceLabels, halves("B", "A").faceLabels);
    QVERIFY(!fs::exists(out / "3.json") && !fs::exists(out / "4.json"));
    // Never over the results or beside the meshes; a result folder that is not one.
    QVERIFY_THROWS_EXCEPTION(InvalidInput, renameResultFolder(shapes, res, {{"A", "top"}}, res));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, renameResultFolder(shapes, res, {{"A", "top"}}, shapes));
    QVERIFY_THROWS_EXCEPTION(IoError, renameResultFolder(shapes, res / "1.json", {{"A", "top"}}, out));
    QCOMPARE(readLabels(res / "1.json", cube).names, (std::vector<std::string>{"A", "B"}));  // untouched
  }
  void comparisonBadInput() {
    const Mesh m = planeGrid(4);
    const Labeling ref = quarters({"a", "b", "c", "d"}, {0, 1, 2, 3});
    QVERIFY_THROWS_EXCEPTION(InvalidInput, compareLabelings(m, Labeling::unlabelled(31), ref));
    Labeling bad = ref;
    bad.faceLabels[5] = 4;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, compareLabelings(m, ref, bad));
    try {
      compareLabelings(m, ref, bad);
    } catch (const InvalidInput& e) {
      QVERIFY2(QString(e.what()).contains("reference"), e.what());
    }
  }
};

QTEST_APPLESS_MAIN(TestCosegEval)
#include "test_coseg_eval.moc"
