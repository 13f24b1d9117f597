// Tests of alpha-expansion and alpha-beta swap (core/labeling/graph_labeling.h) against brute force
// on small random graphs, a denoising case with a known answer, and bad input.
#include <QtTest>
#include <cmath>
#include <limits>
#include <random>

#include "labeling/graph_labeling.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;

namespace {

enum class CostKind { Potts, Metric, SemiMetric };

// Random problem with <= 8 nodes. Unary in [-1, 3] (negative values exercise the per-node shift).
LabelingProblem randomProblem(std::mt19937_64& rng, int numLabels, CostKind kind) {
  std::uniform_int_distribution<int> nodeCount(2, 8);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  LabelingProblem p;
  p.numNodes = nodeCount(rng);
  p.numLabels = numLabels;
  p.unary.resize(p.numNodes, numLabels);
  for (int u = 0; u < p.numNodes; ++u)
    for (int l = 0; l < numLabels; ++l) p.unary(u, l) = -1.0 + 4.0 * unit(rng);
  for (int u = 0; u < p.numNodes; ++u)
    for (int v = u + 1; v < p.numNodes; ++v)
      if (unit(rng) < 0.45) {
        // Random orientation so both arc directions of the construction are exercised.
        if (unit(rng) < 0.5) {
          p.edgeU.push_back(u);
          p.edgeV.push_back(v);
        } else {
          p.edgeU.push_back(v);
          p.edgeV.push_back(u);
        }
        p.edgeWeight.push_back(unit(rng) < 0.1 ? 0.0 : 2.5 * unit(rng));
      }
  if (kind == CostKind::Potts) return p;
  // Labels as random points on a line: |x_a - x_b| is a metric, (x_a - x_b)^2 only a semi-metric.
  std::vector<double> pos(numLabels);
  for (double& x : pos) x = 0.2 + 2.0 * unit(rng);
  std::sort(pos.begin(), pos.end());
  for (int l = 1; l < numLabels; ++l) pos[l] = pos[l - 1] + 0.3 + unit(rng);
  p.labelCost.resize(numLabels, numLabels);
  for (int a = 0; a < numLabels; ++a)
    for (int b = 0; b < numLabels; ++b) {
      const double d = std::abs(pos[a] - pos[b]);
      p.labelCost(a, b) = kind == CostKind::Metric ? d : d * d;
    }
  return p;
}

double V(const LabelingProblem& p, int a, int b) {
  if (p.labelCost.size() == 0) return a == b ? 0.0 : 1.0;
  return p.labelCost(a, b);
}

double smoothEnergy(const LabelingProblem& p, const std::vector<int>& l) {
  double e = 0.0;
  for (std::size_t k = 0; k < p.edgeU.size(); ++k) e += p.edgeWeight[k] * V(p, l[p.edgeU[k]], l[p.edgeV[k]]);
  return e;
}

// Independent energy (not the library's labelingEnergy).
double energy(const LabelingProblem& p, const std::vector<int>& l) {
  double e = smoothEnergy(p, l);
  for (int u = 0; u < p.numNodes; ++u) e += p.unary(u, l[u]);
  return e;
}

struct BruteForce {
  double energy = std::numeric_limits<double>::infinity();
  std::vector<int> labels;
};

BruteForce bruteForceMinimum(const LabelingProblem& p) {
  BruteForce best;
  std::vector<int> l(p.numNodes, 0);
  while (true) {
    const double e = energy(p, l);
    if (e < best.energy) {
      best.energy = e;
      best.labels = l;
    }
    int i = 0;
    while (i < p.numNodes && ++l[i] == p.numLabels) l[i++] = 0;
    if (i == p.numNodes) break;
  }
  return best;
}

// Lowest energy reachable by one expansion move (over all alpha), by enumeration.
double bestExpansionMove(const LabelingProblem& p, const std::vector<int>& labels) {
  double best = std::numeric_limits<double>::infinity();
  for (int alpha = 0; alpha < p.numLabels; ++alpha)
    for (int mask = 0; mask < (1 << p.numNodes); ++mask) {
      std::vector<int> l = labels;
      for (int u = 0; u < p.numNodes; ++u)
        if (mask & (1 << u)) l[u] = alpha;
      best = std::min(best, energy(p, l));
    }
  return best;
}

// Lowest energy reachable by one swap move (over all pairs), by enumeration.
double bestSwapMove(const LabelingProblem& p, const std::vector<int>& labels) {
  double best = std::numeric_limits<double>::infinity();
  for (int a = 0; a < p.numLabels; ++a)
    for (int b = a + 1; b < p.numLabels; ++b) {
      std::vector<int> active;
      for (int u = 0; u < p.numNodes; ++u)
        if (labels[u] == a || labels[u] == b) active.push_back(u);
      for (int mask = 0; mask < (1 << active.size()); ++mask) {
        std::vector<int> l = labels;
        for (std::size_t i = 0; i < active.size(); ++i) l[active[i]] = (mask & (1 << i)) ? b : a;
        best = std::min(best, energy(p, l));
      }
    }
  return best;
}

double tolerance(double e) { return 1e-9 * (1.0 + std::abs(e)); }

GraphLabelingOptions untilConverged() {
  GraphLabelingOptions o;
  o.maxCycles = 100;
  o.relativeTolerance = 0.0;
  return o;
}

void checkMonotone(const GraphLabelingResult& r) {
  QVERIFY(r.energy <= r.initialEnergy);
  double previous = r.initialEnergy;
  for (double e : r.energyPerCycle) {
    QVERIFY(e <= previous);
    previous = e;
  }
  QVERIFY(!r.energyPerCycle.empty());
  QCOMPARE(r.energyPerCycle.back(), r.energy);
  QCOMPARE(r.cycles, static_cast<int>(r.energyPerCycle.size()));
}

// numNodes x numLabels grid problem: unary 0 for the observed label, 1 otherwise; Potts weight w.
LabelingProblem gridProblem(const std::vector<int>& observed, int width, int height, int numLabels, double w) {
  LabelingProblem p;
  p.numNodes = width * height;
  p.numLabels = numLabels;
  p.unary.setOnes(p.numNodes, numLabels);
  for (int u = 0; u < p.numNodes; ++u) p.unary(u, observed[u]) = 0.0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int u = y * width + x;
      if (x + 1 < width) {
        p.edgeU.push_back(u);
        p.edgeV.push_back(u + 1);
        p.edgeWeight.push_back(w);
      }
      if (y + 1 < height) {
        p.edgeU.push_back(u);
        p.edgeV.push_back(u + width);
        p.edgeWeight.push_back(w);
      }
    }
  return p;
}

LabelingProblem tinyProblem() {
  LabelingProblem p;
  p.numNodes = 3;
  p.numLabels = 3;
  p.unary.setZero(3, 3);
  p.unary(0, 1) = 1.0;
  p.edgeU = {0, 1};
  p.edgeV = {1, 2};
  p.edgeWeight = {1.0, 1.0};
  return p;
}

}  // namespace

class TestLabeling : public QObject {
  Q_OBJECT

 private slots:
  void randomAgainstBruteForce_data() {
    QTest::addColumn<int>("kind");
    QTest::addColumn<int>("numLabels");
    for (int k = 2; k <= 4; ++k) {
      QTest::addRow("potts-%d", k) << int(CostKind::Potts) << k;
      QTest::addRow("metric-%d", k) << int(CostKind::Metric) << k;
      QTest::addRow("semimetric-%d", k) << int(CostKind::SemiMetric) << k;
    }
  }

  void randomAgainstBruteForce() {
    QFETCH(int, kind);
    QFETCH(int, numLabels);
    const auto costKind = static_cast<CostKind>(kind);
    std::mt19937_64 rng(1000 + 17 * kind + numLabels);
    // For 2 labels every semi-metric is a metric, so expansion applies too.
    const bool metric = costKind != CostKind::SemiMetric || numLabels == 2;
    for (int trial = 0; trial < 60; ++trial) {
      const LabelingProblem p = randomProblem(rng, numLabels, costKind);
      const BruteForce best = bruteForceMinimum(p);
      // Start from the unary argmin and from a random labeling.
      std::vector<int> randomStart(p.numNodes);
      for (int& l : randomStart) l = static_cast<int>(rng() % numLabels);
      for (int start = 0; start < 2; ++start) {
        GraphLabelingOptions o = untilConverged();
        if (start == 1) o.initialLabels = randomStart;

        const GraphLabelingResult swap = alphaBetaSwap(p, o);
        checkMonotone(swap);
        QVERIFY(std::abs(swap.energy - energy(p, swap.labels)) <= tolerance(swap.energy));
        QVERIFY(swap.energy >= best.energy - tolerance(best.energy));
        // Local minimum: no single swap move improves (this also certifies each max-flow cut).
        QVERIFY2(bestSwapMove(p, swap.labels) >= swap.energy - tolerance(swap.energy),
                 qPrintable(QString("trial %1: a swap move improves the result").arg(trial)));
        if (numLabels == 2)  // one swap move spans every labeling: exact
          QVERIFY2(std::abs(swap.energy - best.energy) <= tolerance(best.energy),
                   qPrintable(QString("trial %1: swap %2 vs optimum %3").arg(trial).arg(swap.energy).arg(best.energy)));

        if (!metric) {
          QVERIFY_THROWS_EXCEPTION(InvalidInput, alphaExpansion(p, o));
          continue;
        }
        const GraphLabelingResult exp = alphaExpansion(p, o);
        checkMonotone(exp);
        QVERIFY(std::abs(exp.energy - energy(p, exp.labels)) <= tolerance(exp.energy));
        QVERIFY(exp.energy >= best.energy - tolerance(best.energy));
        QVERIFY2(bestExpansionMove(p, exp.labels) >= exp.energy - tolerance(exp.energy),
                 qPrintable(QString("trial %1: an expansion move improves the result").arg(trial)));
        if (numLabels == 2)  // submodular binary energy: a local minimum of both expansions is global
          QVERIFY2(
              std::abs(exp.energy - best.energy) <= tolerance(best.energy),
              qPrintable(QString("trial %1: expansion %2 vs optimum %3").arg(trial).arg(exp.energy).arg(best.energy)));
        // Boykov-Veksler-Zabih bound: E(l^) <= E_data(l*) + 2c E_smooth(l*), c = max V / min V off the
        // diagonal (c = 1 for Potts). Written this way it is invariant to the unary shift.
        double vmin = std::numeric_limits<double>::infinity(), vmax = 0.0;
        for (int a = 0; a < numLabels; ++a)
          for (int b = 0; b < numLabels; ++b)
            if (a != b) {
              vmin = std::min(vmin, V(p, a, b));
              vmax = std::max(vmax, V(p, a, b));
            }
        const double c = vmax / vmin;
        const double smooth = smoothEnergy(p, best.labels);
        const double data = best.energy - smooth;
        QVERIFY2(exp.energy <= data + 2.0 * c * smooth + tolerance(best.energy),
                 qPrintable(QString("trial %1: bound violated").arg(trial)));
        if (costKind == CostKind::Potts && data >= 0.0) QVERIFY(exp.energy <= 2.0 * best.energy + 1e-9);
      }
    }
  }

  // Contraction over groups of nodes: the energy of every group labeling is the energy of its
  // expansion, and expansion on the contracted problem reaches the brute-force minimum over the
  // group-constant labelings for two labels (where expansion is exact).
  void contractionKeepsTheEnergy() {
    std::mt19937_64 rng(4242);
    for (int trial = 0; trial < 40; ++trial) {
      const int numLabels = 2 + trial % 3;
      const LabelingProblem p = randomProblem(rng, numLabels, trial % 2 ? CostKind::Metric : CostKind::Potts);
      const int G = 1 + static_cast<int>(rng() % static_cast<unsigned>(p.numNodes));
      std::vector<int> group(p.numNodes);
      for (int u = 0; u < p.numNodes; ++u) group[u] = u < G ? u : static_cast<int>(rng() % G);  // every group used
      const LabelingProblem q = contractLabelingProblem(p, group, G);
      QCOMPARE(q.numNodes, G);
      QCOMPARE(q.numLabels, numLabels);
      for (std::size_t k = 0; k < q.edgeU.size(); ++k) {
        QVERIFY(q.edgeU[k] < q.edgeV[k]);
        if (k > 0) QVERIFY(std::make_pair(q.edgeU[k - 1], q.edgeV[k - 1]) < std::make_pair(q.edgeU[k], q.edgeV[k]));
      }
      // Every labeling of the groups (at most 4^8).
      std::vector<int> l(G, 0);
      double bestContracted = std::numeric_limits<double>::infinity();
      while (true) {
        std::vector<int> expanded(p.numNodes);
        for (int u = 0; u < p.numNodes; ++u) expanded[u] = l[group[u]];
        const double e = labelingEnergy(p, expanded), ec = labelingEnergy(q, l);
        QVERIFY2(std::abs(e - ec) <= tolerance(e), qPrintable(QString("trial %1: %2 vs %3").arg(trial).arg(e).arg(ec)));
        bestContracted = std::min(bestContracted, ec);
        int k = 0;
        while (k < G && ++l[k] == numLabels) l[k++] = 0;
        if (k == G) break;
      }
      if (numLabels == 2) {
        const GraphLabelingResult r = alphaExpansion(q, untilConverged());
        QVERIFY2(std::abs(r.energy - bestContracted) <= tolerance(bestContracted),
                 qPrintable(QString("trial %1: %2 vs optimum %3").arg(trial).arg(r.energy).arg(bestContracted)));
      }
    }
    // One group per node is the problem itself (edges reordered); one group for all is the unary sum.
    const LabelingProblem p = tinyProblem();
    std::vector<int> identity(p.numNodes);
    for (int u = 0; u < p.numNodes; ++u) identity[u] = u;
    const LabelingProblem same = contractLabelingProblem(p, identity, p.numNodes);
    QCOMPARE(same.unary, p.unary);
    QCOMPARE(same.edgeU.size(), p.edgeU.size());
    const LabelingProblem one = contractLabelingProblem(p, std::vector<int>(p.numNodes, 0), 1);
    QCOMPARE(one.unary.rows(), 1);
    QVERIFY(one.edgeU.empty());
    for (int c = 0; c < p.numLabels; ++c) QCOMPARE(one.unary(0, c), p.unary.col(c).sum());
    // Bad input.
    QVERIFY_THROWS_EXCEPTION(InvalidInput, contractLabelingProblem(p, std::vector<int>(p.numNodes + 1, 0), 1));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, contractLabelingProblem(p, std::vector<int>(p.numNodes, 1), 1));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, contractLabelingProblem(p, std::vector<int>(p.numNodes, -1), 2));
    LabelingProblem bad = p;
    bad.edgeWeight[0] = -1.0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, contractLabelingProblem(bad, identity, p.numNodes));
  }

  void deterministic() {
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 20; ++trial) {
      const LabelingProblem p = randomProblem(rng, 4, CostKind::Metric);
      const auto a = alphaExpansion(p), b = alphaExpansion(p);
      QCOMPARE(a.labels, b.labels);
      QCOMPARE(a.energy, b.energy);
      const auto c = alphaBetaSwap(p), d = alphaBetaSwap(p);
      QCOMPARE(c.labels, d.labels);
      QCOMPARE(c.energyPerCycle, d.energyPerCycle);
    }
  }

  // Salt noise on a 3-stripe image: isolated wrong pixels (4 neighbours of the true label, unary
  // 1 vs. 2 w of smoothness saved) are removed, straight stripe boundaries stay. The clean image
  // is the known answer.
  void gridDenoising_data() {
    QTest::addColumn<int>("numLabels");
    QTest::addRow("two labels") << 2;
    QTest::addRow("three labels") << 3;
  }
  void gridDenoising() {
    QFETCH(int, numLabels);
    const int width = 30, height = 24;
    std::vector<int> truth(width * height), observed;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) truth[y * width + x] = std::min(numLabels - 1, x * numLabels / width);
    observed = truth;
    int flipped = 0;
    // Noise pixels at least 2 apart and not next to a stripe boundary or the image border.
    for (int y = 2; y < height - 2; y += 3)
      for (int x = 2 + (y % 2); x < width - 2; x += 3) {
        const int u = y * width + x;
        if (truth[u - 1] != truth[u] || truth[u + 1] != truth[u] || truth[u - 2] != truth[u] ||
            truth[u + 2] != truth[u])
          continue;
        observed[u] = (truth[u] + 1) % numLabels;
        ++flipped;
      }
    QVERIFY(flipped > 20);
    const LabelingProblem p = gridProblem(observed, width, height, numLabels, 0.6);
    const auto exp = alphaExpansion(p, untilConverged());
    const auto swap = alphaBetaSwap(p, untilConverged());
    QCOMPARE(exp.labels, truth);
    QCOMPARE(swap.labels, truth);
    const double expected = flipped * 1.0 + 0.6 * (numLabels - 1) * height;
    QVERIFY(std::abs(exp.energy - expected) < 1e-9);
    QVERIFY(std::abs(labelingEnergy(p, truth) - expected) < 1e-9);
    QVERIFY(exp.initialEnergy > exp.energy);
  }

  // A real labelled mesh (dual graph, eq. 4.11 smoothness): a noisy classifier's unary is
  // denoised by both moves. Invariants: monotone, finite, E(expansion) <= 2 E(ground truth)
  // (Boykov bound, unary >= 0, E(opt) <= E(truth)), and more faces agree with the ground truth
  // than the unary argmin does.
  void realMeshDenoising() {
    PARTSCOPE_REQUIRE_SHARED_DATA();
    const auto dir = test::sharedData() / "labeledDb" / "Hand";
    const Mesh mesh = readMesh(dir / "200.off");
    const Labeling truth = readLabels(dir / "200_labels.txt", mesh);
    const int k = truth.numLabels();
    QVERIFY(k >= 2);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    LabelingProblem p;
    p.numNodes = mesh.numFaces();
    p.numLabels = k;
    p.unary.resize(p.numNodes, k);
    std::vector<int> gt(p.numNodes);
    for (int f = 0; f < p.numNodes; ++f) {
      gt[f] = std::max(0, truth.faceLabels[f]);
      Eigen::VectorXd prob(k);
      for (int l = 0; l < k; ++l) prob[l] = unit(rng) + (l == gt[f] ? 0.45 : 0.0);
      prob /= prob.sum();
      for (int l = 0; l < k; ++l) p.unary(f, l) = -std::log(prob[l]);
    }
    const FaceAdjacency& adj = mesh.adjacency();
    for (int f = 0; f < p.numNodes; ++f)
      for (int i = adj.offsets[f]; i < adj.offsets[f + 1]; ++i)
        if (adj.neighbours[i] > f) {
          p.edgeU.push_back(f);
          p.edgeV.push_back(adj.neighbours[i]);
          const double theta = std::clamp(adj.dihedral[i], 1e-3, M_PI);
          p.edgeWeight.push_back(-std::log(theta / M_PI) * adj.edgeLength[i] / mesh.boundingDiagonal() * 100.0);
        }
    auto agree = [&](const std::vector<int>& l) {
      int n = 0;
      for (int f = 0; f < p.numNodes; ++f) n += l[f] == gt[f];
      return n;
    };
    const auto exp = alphaExpansion(p);
    const auto swap = alphaBetaSwap(p);
    std::vector<int> argmin(p.numNodes);
    for (int f = 0; f < p.numNodes; ++f) p.unary.row(f).minCoeff(&argmin[f]);
    const double truthEnergy = labelingEnergy(p, gt);
    for (const auto* r : {&exp, &swap}) {
      checkMonotone(*r);
      QVERIFY(std::isfinite(r->energy));
      QCOMPARE(int(r->labels.size()), p.numNodes);
      QVERIFY(r->energy <= 2.0 * truthEnergy);
      QVERIFY2(agree(r->labels) > agree(argmin) + p.numNodes / 20,
               qPrintable(QString("%1 vs argmin %2 of %3").arg(agree(r->labels)).arg(agree(argmin)).arg(p.numNodes)));
    }
    qInfo("faces %d, labels %d: agreement argmin %d, expansion %d, swap %d; E truth %.1f expansion %.1f swap %.1f",
          p.numNodes, k, agree(argmin), agree(exp.labels), agree(swap.labels), truthEnergy, exp.energy, swap.energy);
  }

  void allowedLabelsRestrictMoves() {
    std::mt19937_64 rng(3);
    for (int trial = 0; trial < 20; ++trial) {
      LabelingProblem p = randomProblem(rng, 4, CostKind::Potts);
      GraphLabelingOptions o;
      o.allowedLabels = {1, 3};
      for (const auto& r : {alphaExpansion(p, o), alphaBetaSwap(p, o)})
        for (int l : r.labels) QVERIFY(l == 1 || l == 3);
    }
  }

  void trivialProblems() {
    LabelingProblem empty;
    empty.numLabels = 2;
    empty.unary.resize(0, 2);
    QVERIFY(alphaExpansion(empty).labels.empty());
    QCOMPARE(alphaBetaSwap(empty).energy, 0.0);
    LabelingProblem one = tinyProblem();
    one.numLabels = 1;
    one.unary = one.unary.leftCols(1).eval();
    const auto r = alphaExpansion(one);
    QCOMPARE(r.labels, std::vector<int>(3, 0));
  }

  void cancellation() {
    auto token = std::make_shared<CancelToken>();
    token->cancel();
    RunControl control([](double, std::string_view) {}, token);
    QVERIFY_THROWS_EXCEPTION(Cancelled, alphaExpansion(tinyProblem(), {}, control));
    QVERIFY_THROWS_EXCEPTION(Cancelled, alphaBetaSwap(tinyProblem(), {}, control));
  }

  void badInput() {
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    auto expectBoth = [](const LabelingProblem& p, const GraphLabelingOptions& o = {}) {
      QVERIFY_THROWS_EXCEPTION(InvalidInput, alphaExpansion(p, o));
      QVERIFY_THROWS_EXCEPTION(InvalidInput, alphaBetaSwap(p, o));
    };
    LabelingProblem p = tinyProblem();
    p.unary(1, 2) = inf;
    expectBoth(p);
    p.unary(1, 2) = nan;
    expectBoth(p);
    p = tinyProblem();
    p.unary.resize(2, 3);
    expectBoth(p);
    p = tinyProblem();
    p.edgeWeight[0] = -1.0;
    expectBoth(p);
    p.edgeWeight[0] = nan;
    expectBoth(p);
    p = tinyProblem();
    p.edgeV[1] = 1;  // self-loop
    expectBoth(p);
    p = tinyProblem();
    p.edgeV[1] = 3;
    expectBoth(p);
    p = tinyProblem();
    p.edgeWeight.pop_back();
    expectBoth(p);
    p = tinyProblem();
    p.labelCost = Eigen::MatrixXd::Ones(3, 3) - Eigen::MatrixXd::Identity(3, 3);
    p.labelCost(0, 1) = 2.0;  // asymmetric
    expectBoth(p);
    p.labelCost(0, 1) = -1.0;
    p.labelCost(1, 0) = -1.0;
    expectBoth(p);
    p.labelCost = Eigen::MatrixXd::Ones(3, 3);  // non-zero diagonal
    expectBoth(p);
    p.labelCost = Eigen::MatrixXd::Ones(2, 2) - Eigen::MatrixXd::Identity(2, 2);  // wrong size
    expectBoth(p);
    p.labelCost = Eigen::MatrixXd::Zero(3, 3);
    p.labelCost(0, 1) = p.labelCost(1, 0) = inf;
    expectBoth(p);
    // Semi-metric that violates the triangle inequality: expansion refuses, swap runs.
    p.labelCost << 0, 1, 4, 1, 0, 1, 4, 1, 0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, alphaExpansion(p));
    QCOMPARE(alphaBetaSwap(p).labels.size(), std::size_t(3));
    p = tinyProblem();
    p.numLabels = 0;
    p.unary.resize(3, 0);
    expectBoth(p);
    // Costs whose energy overflows double.
    p = tinyProblem();
    p.unary.setConstant(1e308);
    expectBoth(p);

    GraphLabelingOptions o;
    o.maxCycles = 0;
    expectBoth(tinyProblem(), o);
    o = {};
    o.relativeTolerance = nan;
    expectBoth(tinyProblem(), o);
    o = {};
    o.initialLabels = {0, 1};
    expectBoth(tinyProblem(), o);
    o.initialLabels = {0, 1, 3};
    expectBoth(tinyProblem(), o);
    o = {};
    o.allowedLabels = {0, 5};
    expectBoth(tinyProblem(), o);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, labelingEnergy(tinyProblem(), {0, 1}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, labelingEnergy(tinyProblem(), {0, 1, -1}));
  }
};

QTEST_APPLESS_MAIN(TestLabeling)
#include "test_labeling.moc"
