// Tests of GentleBoost (core/learning/gentle_boost.h): analytic stumps, separable and XOR data,
// class balancing, probabilities, serialisation, determinism across thread counts, bad input.
#include <tbb/task_arena.h>

#include <QtTest>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "learning/gentle_boost.h"
#include "util/errors.h"

using namespace partscope;

namespace {

double accuracy(const Eigen::VectorXd& F, const std::vector<int>& y) {
  int ok = 0;
  for (Eigen::Index i = 0; i < F.size(); ++i) ok += (F[i] > 0 ? 1 : -1) == y[i];
  return double(ok) / F.size();
}

// XOR of x0, x1 (uniform in [-1, 1]): y = sign(x0 x1). Columns 2, 3 hold the diagonals x0 + x1 and
// x0 - x1, the rest uniform noise (p >= 4). A sum of stumps is an additive model sum_j g_j(x_j),
// which cannot represent XOR in (x0, x1) (the four quadrant inequalities contradict), but
// sign(x0 x1) = sign((x0 + x1)^2 - (x0 - x1)^2) is additive in the diagonals.
void xorData(int n, int p, std::uint64_t seed, Eigen::MatrixXd& X, std::vector<int>& y) {
  Q_ASSERT(p >= 4);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  X.resize(n, p);
  y.resize(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < p; ++j) X(i, j) = u(rng);
    X(i, 2) = X(i, 0) + X(i, 1);
    X(i, 3) = X(i, 0) - X(i, 1);
    y[i] = X(i, 0) * X(i, 1) > 0 ? 1 : -1;
  }
}

// k Gaussian blobs (sigma 0.3) at distance >= 2 apart in p dimensions.
void blobData(int perClass, int k, int p, std::uint64_t seed, Eigen::MatrixXd& X, std::vector<int>& labels) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 0.3);
  X.resize(perClass * k, p);
  labels.resize(perClass * k);
  for (int c = 0; c < k; ++c)
    for (int i = 0; i < perClass; ++i) {
      const int r = c * perClass + i;
      for (int j = 0; j < p; ++j) X(r, j) = g(rng) + (j == c % p ? 2.0 * (1 + c / p) : 0.0);
      labels[r] = c;
    }
}

bool sameStumps(const GentleBoostClassifier& a, const GentleBoostClassifier& b) {
  if (a.numFeatures() != b.numFeatures() || a.stumps().size() != b.stumps().size()) return false;
  for (std::size_t m = 0; m < a.stumps().size(); ++m) {
    const auto &s = a.stumps()[m], &t = b.stumps()[m];
    if (s.feature != t.feature || s.threshold != t.threshold || s.left != t.left || s.right != t.right) return false;
  }
  return true;
}

}  // namespace

class TestGentleBoost : public QObject {
  Q_OBJECT

 private slots:
  // One round, nu = 1, balanced: the least-squares stump is exact.
  void analyticStump() {
    Eigen::MatrixXd X(6, 2);
    X.col(0) << 3, 0, 2, 1, 1, 2;  // unsorted, with ties
    X.col(1) << 5, 5, 5, 5, 5, 5;  // constant: never chosen
    const std::vector<int> y = {1, -1, 1, -1, -1, 1};
    GentleBoostOptions o;
    o.rounds = 1;
    o.shrinkage = 1.0;
    const auto model = trainGentleBoost(X, y, o);
    QCOMPARE(int(model.stumps().size()), 1);
    const RegressionStump& s = model.stumps()[0];
    QCOMPARE(s.feature, 0);
    QCOMPARE(s.threshold, 1.5);
    QCOMPARE(s.left, -1.0);
    QCOMPARE(s.right, 1.0);
    // Shrinkage scales the stump values.
    o.shrinkage = 0.5;
    const auto half = trainGentleBoost(X, y, o);
    QCOMPARE(half.stumps()[0].left, -0.5);
    QCOMPARE(half.confidence(Eigen::Vector2d(2.0, 0.0)), 0.5);
  }

  void separable() {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int n = 400, p = 6;
    Eigen::MatrixXd X(n, p);
    std::vector<int> y(n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < p; ++j) X(i, j) = u(rng);
      y[i] = X(i, 3) > 0.6 ? 1 : -1;  // one informative feature, 5 noise features
    }
    GentleBoostOptions o;
    o.rounds = 20;
    const auto model = trainGentleBoost(X, y, o);
    QCOMPARE(accuracy(model.confidences(X), y), 1.0);
    QCOMPARE(model.stumps()[0].feature, 3);
    // Blobs in 5-D: separable, ~100%.
    Eigen::MatrixXd B;
    std::vector<int> c;
    blobData(200, 2, 5, 3, B, c);
    std::vector<int> yb(c.size());
    for (std::size_t i = 0; i < c.size(); ++i) yb[i] = c[i] == 1 ? 1 : -1;
    QVERIFY(accuracy(trainGentleBoost(B, yb, o).confidences(B), yb) >= 0.995);
  }

  void xorNeedsRounds() {
    Eigen::MatrixXd X;
    std::vector<int> y;
    xorData(600, 4, 5, X, y);
    GentleBoostOptions few;
    few.rounds = 1;
    const double oneStump = accuracy(trainGentleBoost(X, y, few).confidences(X), y);
    QVERIFY2(oneStump < 0.75, qPrintable(QString::number(oneStump)));  // a stump cannot do XOR
    GentleBoostOptions many;
    many.rounds = 300;
    const auto model = trainGentleBoost(X, y, many);
    const double train = accuracy(model.confidences(X), y);
    QVERIFY2(train >= 0.97, qPrintable(QString::number(train)));
    // And it generalises to fresh XOR samples.
    Eigen::MatrixXd T;
    std::vector<int> t;
    xorData(2000, 4, 99, T, t);
    const double test = accuracy(model.confidences(T), t);
    QVERIFY2(test >= 0.9, qPrintable(QString::number(test)));
    // Without the diagonals the additive model stays far from XOR however many rounds it gets.
    const Eigen::MatrixXd raw = X.leftCols(2);
    const double rawAccuracy = accuracy(trainGentleBoost(raw, y, many).confidences(raw), y);
    qInfo("XOR on (x0, x1) only after 300 rounds: %.3f", rawAccuracy);
    QVERIFY2(rawAccuracy < 0.9, qPrintable(QString::number(rawAccuracy)));
  }

  // With a constant feature no split exists: the stump is the weighted mean of y, 0 when the two
  // classes are balanced, (n+ - n-) / n otherwise.
  void classBalancing() {
    Eigen::MatrixXd X = Eigen::MatrixXd::Constant(10, 1, 2.0);
    std::vector<int> y(10, -1);
    y[0] = y[1] = 1;
    GentleBoostOptions o;
    o.rounds = 1;
    o.shrinkage = 1.0;
    QVERIFY(std::abs(trainGentleBoost(X, y, o).stumps()[0].left) < 1e-15);
    o.balanceClasses = false;
    QVERIFY(std::abs(trainGentleBoost(X, y, o).stumps()[0].left - (-0.6)) < 1e-12);
    // Sample weights multiply in: positives weighted 4x make the unbalanced mean 0.
    std::vector<double> sw(10, 1.0);
    sw[0] = sw[1] = 4.0;
    QVERIFY(std::abs(trainGentleBoost(X, y, o, sw).stumps()[0].left) < 1e-12);

    // Overlapping, 9:1 imbalanced data: balancing raises the minority recall.
    std::mt19937_64 rng(2);
    std::normal_distribution<double> g(0.0, 1.0);
    const int n = 1000;
    Eigen::MatrixXd Z(n, 2);
    std::vector<int> yz(n);
    for (int i = 0; i < n; ++i) {
      yz[i] = i % 10 == 0 ? 1 : -1;
      Z(i, 0) = g(rng) + (yz[i] > 0 ? 1.0 : 0.0);
      Z(i, 1) = g(rng);
    }
    auto recall = [&](bool balance) {
      GentleBoostOptions b;
      b.rounds = 10;
      b.balanceClasses = balance;
      const Eigen::VectorXd F = trainGentleBoost(Z, yz, b).confidences(Z);
      int tp = 0, pos = 0;
      for (int i = 0; i < n; ++i)
        if (yz[i] > 0) {
          ++pos;
          tp += F[i] > 0;
        }
      return double(tp) / pos;
    };
    const double balanced = recall(true), plain = recall(false);
    QVERIFY2(balanced > plain + 0.2, qPrintable(QString("%1 vs %2").arg(balanced).arg(plain)));
  }

  void multiClassProbabilities() {
    Eigen::MatrixXd X;
    std::vector<int> labels;
    blobData(120, 4, 3, 8, X, labels);
    GentleBoostOptions o;
    o.rounds = 40;
    const auto model = trainMultiClassGentleBoost(X, labels, 0, o);
    QCOMPARE(model.numClasses(), 4);
    const Eigen::MatrixXd P = model.probabilities(X);
    QCOMPARE(P.rows(), X.rows());
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      QVERIFY(std::abs(P.row(i).sum() - 1.0) < 1e-12);
      QVERIFY(P.row(i).minCoeff() >= 0.0);
    }
    const std::vector<int> predicted = model.predict(X);
    int ok = 0;
    for (std::size_t i = 0; i < labels.size(); ++i) {
      ok += predicted[i] == labels[i];
      Eigen::Index argmax;
      P.row(i).maxCoeff(&argmax);
      QCOMPARE(int(argmax), predicted[i]);
    }
    QVERIFY(double(ok) / labels.size() >= 0.99);
    // An empty class (id 4 of 5) is never predicted and has the lowest probability.
    const auto five = trainMultiClassGentleBoost(X, labels, 5, o);
    const Eigen::MatrixXd P5 = five.probabilities(X);
    for (Eigen::Index i = 0; i < P5.rows(); ++i) {
      QVERIFY(std::abs(P5.row(i).sum() - 1.0) < 1e-12);
      QVERIFY(P5(i, 4) <= P5.row(i).minCoeff() + 1e-15);
    }
    // Huge confidences do not overflow the softmax.
    GentleBoostClassifier big(1, {{0, 0.0, 400.0, -400.0}}), small(1, {{0, 0.0, -400.0, 400.0}});
    const MultiClassGentleBoost pair({big, small});
    const Eigen::MatrixXd Q = pair.probabilities(Eigen::MatrixXd::Constant(1, 1, -1.0));
    QVERIFY(Q.allFinite());
    QCOMPARE(Q(0, 0), 1.0);
  }

  void serialisationRoundTrip() {
    Eigen::MatrixXd X;
    std::vector<int> y;
    xorData(300, 5, 21, X, y);
    GentleBoostOptions o;
    o.rounds = 50;
    o.shrinkage = 0.3;
    const auto model = trainGentleBoost(X, y, o);
    std::stringstream s;
    model.save(s);
    const auto loaded = GentleBoostClassifier::load(s);
    QVERIFY(sameStumps(model, loaded));
    Eigen::MatrixXd T;
    std::vector<int> t;
    xorData(500, 5, 22, T, t);
    const Eigen::VectorXd a = model.confidences(T), b = loaded.confidences(T);
    for (Eigen::Index i = 0; i < a.size(); ++i) QVERIFY(a[i] == b[i]);  // bit-exact

    Eigen::MatrixXd B;
    std::vector<int> labels;
    blobData(50, 3, 4, 4, B, labels);
    const auto multi = trainMultiClassGentleBoost(B, labels, 0, o);
    std::stringstream ms;
    multi.save(ms);
    const auto multiLoaded = MultiClassGentleBoost::load(ms);
    QCOMPARE(multiLoaded.numClasses(), 3);
    const Eigen::MatrixXd p = multi.probabilities(B), q = multiLoaded.probabilities(B);
    QVERIFY((p.array() == q.array()).all());

    // Malformed streams.
    auto bad = [](const std::string& text) {
      std::istringstream in(text);
      QVERIFY_THROWS_EXCEPTION(IoError, GentleBoostClassifier::load(in));
    };
    std::string good = s.str();
    bad("");
    bad("not-a-model 1");
    bad("partscope-gentleboost 2\nfeatures 5\nstumps 0\nend\n");              // unknown version
    bad("partscope-gentleboost 1\nfeatures 5\nstumps 1\n7 0.5 1 -1\nend\n");  // feature out of range
    bad("partscope-gentleboost 1\nfeatures 5\nstumps 1\n1 0.5 nan -1\nend\n");
    bad("partscope-gentleboost 1\nfeatures 5\nstumps 2\n1 0.5 1 -1\nend\n");  // truncated
    bad(good.substr(0, good.size() / 2));
    std::istringstream wrongKind(ms.str());
    QVERIFY_THROWS_EXCEPTION(IoError, GentleBoostClassifier::load(wrongKind));
  }

  void deterministicAcrossThreads() {
    Eigen::MatrixXd X;
    std::vector<int> y;
    xorData(800, 12, 31, X, y);
    GentleBoostOptions o;
    o.rounds = 60;
    o.maxFeaturesSampled = 5;
    o.seed = 9;
    const auto parallel = trainGentleBoost(X, y, o);
    GentleBoostClassifier serial;
    tbb::task_arena one(1);
    one.execute([&] { serial = trainGentleBoost(X, y, o); });
    QVERIFY(sameStumps(parallel, serial));
    QVERIFY(sameStumps(parallel, trainGentleBoost(X, y, o)));
    // The seed matters when features are subsampled.
    o.seed = 10;
    QVERIFY(!sameStumps(parallel, trainGentleBoost(X, y, o)));
  }

  void cancellation() {
    Eigen::MatrixXd X;
    std::vector<int> y;
    xorData(50, 4, 1, X, y);
    auto token = std::make_shared<CancelToken>();
    token->cancel();
    RunControl control([](double, std::string_view) {}, token);
    QVERIFY_THROWS_EXCEPTION(Cancelled, trainGentleBoost(X, y, {}, {}, control));
  }

  void badInput() {
    Eigen::MatrixXd X;
    std::vector<int> y;
    xorData(20, 4, 1, X, y);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainGentleBoost(X, std::vector<int>(19, 1)));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainGentleBoost(X, std::vector<int>(20, 1)));  // one class
    std::vector<int> zero = y;
    zero[0] = 0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainGentleBoost(X, zero));
    Eigen::MatrixXd nanX = X;
    nanX(3, 1) = std::numeric_limits<double>::quiet_NaN();
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainGentleBoost(nanX, y));
    nanX(3, 1) = std::numeric_limits<double>::infinity();
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainGentleBoost(nanX, y));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainGentleBoost(Eigen::MatrixXd(0, 3), {}));
    GentleBoostOptions o;
    o.rounds = 0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainGentleBoost(X, y, o));
    o = {};
    o.shrinkage = 0.0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainGentleBoost(X, y, o));
    o.shrinkage = 1.5;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainGentleBoost(X, y, o));
    o = {};
    o.maxFeaturesSampled = -1;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainGentleBoost(X, y, o));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainGentleBoost(X, y, {}, std::vector<double>(20, -1.0)));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainGentleBoost(X, y, {}, std::vector<double>(3, 1.0)));
    std::vector<double> noPositive(20, 1.0);
    for (int i = 0; i < 20; ++i)
      if (y[i] > 0) noPositive[i] = 0.0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainGentleBoost(X, y, {}, noPositive));
    const auto model = trainGentleBoost(X, y);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, model.confidences(Eigen::MatrixXd(4, 2)));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, model.confidence(Eigen::VectorXd(3)));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, GentleBoostClassifier(2, {{2, 0.0, 1.0, 1.0}}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainMultiClassGentleBoost(X, std::vector<int>(20, -1)));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainMultiClassGentleBoost(X, std::vector<int>(20, 0)));  // 1 class
    QVERIFY_THROWS_EXCEPTION(InvalidInput, trainMultiClassGentleBoost(X, std::vector<int>(20, 3), 2));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, MultiClassGentleBoost(std::vector<GentleBoostClassifier>{}));
  }
};

QTEST_APPLESS_MAIN(TestGentleBoost)
#include "test_gentle_boost.moc"
