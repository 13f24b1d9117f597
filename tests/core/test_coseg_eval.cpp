// Hungarian assignment (vs brute force) and the set labeling accuracy of thesis eq. 4.12.
#include <QtTest>
#include <algorithm>
#include <numeric>
#include <random>

#include "eval/labeling_accuracy.h"
#include "util/errors.h"

using namespace partscope;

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
  void badInput() {
    Eigen::VectorXd areas = Eigen::VectorXd::Ones(2);
    std::vector<int> t{0, 1}, f{0, 5};
    std::vector<LabeledShapeView> v{{&areas, &f, &t}};
    QVERIFY_THROWS_EXCEPTION(InvalidInput, setLabelingAccuracy(v, 2, 2));
    std::vector<int> shortF{0};
    v[0].found = &shortF;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, setLabelingAccuracy(v, 2, 2));
  }
};

QTEST_APPLESS_MAIN(TestCosegEval)
#include "test_coseg_eval.moc"
