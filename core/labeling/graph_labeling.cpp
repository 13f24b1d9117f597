// Alpha-expansion and alpha-beta swap [Boykov, Veksler, Zabih 2001] on Boost.Graph's
// boykov_kolmogorov_max_flow.
//
// Performance decisions (bench/bench_labeling.cpp; man.off, 34,986 faces, 5 labels, 4 cycles):
// - CGAL's Boost back-end rebuilds an adjacency_list<listS, ...> for every expansion move. The
//   same construction rebuilt per move measured 753 ms CPU here; this file builds one
//   compressed_sparse_row_graph per call (all t-links and n-links of every node and edge) and a
//   move only rewrites the contiguous capacity array: 84 ms CPU.
// - The CSR arcs are emitted presorted by source with 32-bit ids: no permutation, no bundled ids,
//   half the memory traffic (306 ms -> 129 ms wall against the first CSR version).
// - For a metric V the expansion move is graph-representable without auxiliary nodes
//   [Kolmogorov & Zabih 2004, "What energy functions can be minimized via graph cuts?"]: every
//   pairwise term A,B,C,D is split into two unary parts plus one directed n-link B+C-A-D >= 0.
// - A swap move leaves nodes outside {alpha, beta} with zero capacities: BK never grows into them.
#include "labeling/graph_labeling.h"

#include <algorithm>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/property_map/property_map.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "util/errors.h"

namespace partscope {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// 32-bit vertex and arc ids halve the CSR's footprint (the flow loop is memory bound).
using FlowGraph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, boost::no_property,
                                                     boost::no_property, std::uint32_t, std::uint32_t>;
using Vertex = boost::graph_traits<FlowGraph>::vertex_descriptor;
using Arc = boost::graph_traits<FlowGraph>::edge_descriptor;

// The s-t network of one problem, reused by every move. Arcs are emitted already sorted by source
// (node u: u->s, u->t, then its n-links; then s->*, then t->*), so the CSR keeps our order, arc
// index = position, and no permutation or bundled id is needed.
class MoveNetwork {
 public:
  MoveNetwork(int numNodes, const std::vector<int>& edgeU, const std::vector<int>& edgeV) : m_numNodes(numNodes) {
    const std::size_t n = static_cast<std::size_t>(numNodes), m = edgeU.size();
    const std::size_t numArcs = 4 * n + 2 * m;
    if (numArcs >= std::numeric_limits<std::uint32_t>::max())
      throw InvalidInput("graph labeling: graph too large (more than 2^32 arcs)");
    std::vector<std::uint32_t> start(n + 1, 0);
    for (std::size_t k = 0; k < m; ++k) {
      ++start[edgeU[k] + 1];
      ++start[edgeV[k] + 1];
    }
    start[0] = 0;
    for (std::size_t u = 0; u < n; ++u) start[u + 1] += start[u] + 2;  // + u->s, u->t
    const std::uint32_t s = numNodes, t = numNodes + 1;
    const std::uint32_t sBase = start[n], tBase = sBase + static_cast<std::uint32_t>(n);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> arcs(numArcs);
    std::vector<std::uint32_t> partner(numArcs);
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    m_sourceArc.resize(n);
    m_sinkArc.resize(n);
    for (std::uint32_t u = 0; u < n; ++u) {
      const std::uint32_t toS = fill[u]++, toT = fill[u]++;
      arcs[toS] = {u, s};
      arcs[toT] = {u, t};
      arcs[sBase + u] = {s, u};
      arcs[tBase + u] = {t, u};
      partner[toS] = sBase + u;
      partner[sBase + u] = toS;
      partner[toT] = tBase + u;
      partner[tBase + u] = toT;
      m_sourceArc[u] = sBase + u;
      m_sinkArc[u] = toT;
    }
    m_forwardArc.resize(m);
    m_backwardArc.resize(m);
    for (std::size_t k = 0; k < m; ++k) {
      const std::uint32_t u = edgeU[k], v = edgeV[k];
      const std::uint32_t a = fill[u]++, b = fill[v]++;
      arcs[a] = {u, v};
      arcs[b] = {v, u};
      partner[a] = b;
      partner[b] = a;
      m_forwardArc[k] = a;
      m_backwardArc[k] = b;
    }
    m_graph = FlowGraph(boost::edges_are_sorted, arcs.begin(), arcs.end(), static_cast<std::uint32_t>(n + 2));
    // The arc index must be the position we chose; check once (cheap) instead of trusting it.
    std::vector<Arc> arcAt(numArcs);
    for (auto [it, end] = boost::edges(m_graph); it != end; ++it) {
      const std::uint32_t i = boost::get(boost::edge_index, m_graph, *it);
      if (boost::source(*it, m_graph) != arcs[i].first || boost::target(*it, m_graph) != arcs[i].second)
        throw SolverError("graph labeling: unexpected CSR arc order");
      arcAt[i] = *it;
    }
    m_reverse.resize(numArcs);
    for (std::size_t i = 0; i < numArcs; ++i) m_reverse[i] = arcAt[partner[i]];
    m_capacity.assign(numArcs, 0.0);
    m_residual.assign(numArcs, 0.0);
    m_pred.resize(n + 2);
    m_color.resize(n + 2);
    m_dist.resize(n + 2);
    m_cost0.assign(n, 0.0);
    m_cost1.assign(n, 0.0);
  }

  // A move starts with every capacity zero and accumulates unary (cost of x=0 / x=1) and
  // pairwise arcs; solve() then decides x per node.
  void reset() {
    std::fill(m_capacity.begin(), m_capacity.end(), 0.0);
    std::fill(m_cost0.begin(), m_cost0.end(), 0.0);
    std::fill(m_cost1.begin(), m_cost1.end(), 0.0);
  }
  void addUnary(int u, double cost0, double cost1) {
    m_cost0[u] += cost0;
    m_cost1[u] += cost1;
  }
  // Cut of arc u->v (problem edge k, forward = as stored) is paid when x_u = 0 and x_v = 1.
  void setPairArcs(int k, double forward, double backward) {
    m_capacity[m_forwardArc[k]] = std::max(0.0, forward);
    m_capacity[m_backwardArc[k]] = std::max(0.0, backward);
  }

  // Source side = x 0, sink side = x 1. s->u is cut when x_u = 1, so it carries cost1; u->t
  // carries cost0. Subtracting the smaller of the two (the per-node shift) makes both >= 0 and
  // lets BK's direct-path pass settle most nodes before the tree search.
  void solve(std::vector<std::uint8_t>& x) {
    for (int u = 0; u < m_numNodes; ++u) {
      const double base = std::min(m_cost0[u], m_cost1[u]);
      m_capacity[m_sourceArc[u]] = m_cost1[u] - base;
      m_capacity[m_sinkArc[u]] = m_cost0[u] - base;
    }
    const auto arcIndex = boost::get(boost::edge_index, m_graph);
    const auto vertexIndex = boost::get(boost::vertex_index, m_graph);
    boost::boykov_kolmogorov_max_flow(m_graph, boost::make_iterator_property_map(m_capacity.begin(), arcIndex),
                                      boost::make_iterator_property_map(m_residual.begin(), arcIndex),
                                      boost::make_iterator_property_map(m_reverse.begin(), arcIndex),
                                      boost::make_iterator_property_map(m_pred.begin(), vertexIndex),
                                      boost::make_iterator_property_map(m_color.begin(), vertexIndex),
                                      boost::make_iterator_property_map(m_dist.begin(), vertexIndex), vertexIndex,
                                      static_cast<Vertex>(m_numNodes), static_cast<Vertex>(m_numNodes + 1));
    // At termination the source tree (black) is exactly the set reachable from s in the residual
    // network, i.e. the source side of a minimum cut; free (gray) nodes go to the sink side.
    x.resize(m_numNodes);
    for (int u = 0; u < m_numNodes; ++u) x[u] = m_color[u] == boost::black_color ? 0 : 1;
  }

 private:
  int m_numNodes;
  FlowGraph m_graph;
  std::vector<std::uint32_t> m_sourceArc, m_sinkArc;       // s->u, u->t per node
  std::vector<std::uint32_t> m_forwardArc, m_backwardArc;  // u->v, v->u per problem edge
  std::vector<Arc> m_reverse;
  std::vector<double> m_capacity, m_residual;
  std::vector<Arc> m_pred;
  std::vector<boost::default_color_type> m_color;
  std::vector<long> m_dist;
  std::vector<double> m_cost0, m_cost1;
};

// V(a, b) with Potts when labelCost is empty.
struct LabelCost {
  const Eigen::MatrixXd* matrix = nullptr;
  double operator()(int a, int b) const {
    if (matrix == nullptr) return a == b ? 0.0 : 1.0;
    return (*matrix)(a, b);
  }
};

LabelCost labelCostOf(const LabelingProblem& problem) {
  return LabelCost{problem.labelCost.size() == 0 ? nullptr : &problem.labelCost};
}

void validateProblem(const LabelingProblem& p) {
  if (p.numNodes < 0) throw InvalidInput("graph labeling: numNodes must be >= 0");
  if (p.numLabels < 1) throw InvalidInput("graph labeling: numLabels must be >= 1");
  if (p.unary.rows() != p.numNodes || p.unary.cols() != p.numLabels)
    throw InvalidInput("graph labeling: unary must be numNodes x numLabels (" + std::to_string(p.numNodes) + " x " +
                       std::to_string(p.numLabels) + "), got " + std::to_string(p.unary.rows()) + " x " +
                       std::to_string(p.unary.cols()));
  if (!p.unary.allFinite()) throw InvalidInput("graph labeling: unary costs must be finite (Inf/NaN found)");
  if (p.edgeU.size() != p.edgeV.size() || p.edgeU.size() != p.edgeWeight.size())
    throw InvalidInput("graph labeling: edgeU, edgeV and edgeWeight must have the same size");
  if (p.edgeU.size() > static_cast<std::size_t>(std::numeric_limits<int>::max() / 4))
    throw InvalidInput("graph labeling: too many edges");
  for (std::size_t k = 0; k < p.edgeU.size(); ++k) {
    const int u = p.edgeU[k], v = p.edgeV[k];
    if (u < 0 || u >= p.numNodes || v < 0 || v >= p.numNodes)
      throw InvalidInput("graph labeling: edge " + std::to_string(k) + " has a node id out of range");
    if (u == v) throw InvalidInput("graph labeling: edge " + std::to_string(k) + " is a self-loop");
    const double w = p.edgeWeight[k];
    if (!std::isfinite(w) || w < 0.0)
      throw InvalidInput("graph labeling: edge weight " + std::to_string(k) + " must be finite and >= 0");
  }
  const Eigen::MatrixXd& V = p.labelCost;
  if (V.size() != 0) {
    if (V.rows() != p.numLabels || V.cols() != p.numLabels)
      throw InvalidInput("graph labeling: labelCost must be empty (Potts) or numLabels x numLabels");
    if (!V.allFinite()) throw InvalidInput("graph labeling: labelCost must be finite");
    const double scale = std::max(1.0, V.cwiseAbs().maxCoeff());
    const double tol = 1e-12 * scale;
    for (int a = 0; a < p.numLabels; ++a) {
      if (V(a, a) != 0.0) throw InvalidInput("graph labeling: labelCost(l, l) must be 0");
      for (int b = 0; b < p.numLabels; ++b) {
        if (V(a, b) < 0.0) throw InvalidInput("graph labeling: labelCost must be >= 0");
        if (std::abs(V(a, b) - V(b, a)) > tol) throw InvalidInput("graph labeling: labelCost must be symmetric");
      }
    }
  }
}

// Expansion moves are graph-representable iff V(b, c) <= V(b, a) + V(a, c) for every a, b, c
// (with V(a, a) = 0 this is the regularity E00 + E11 <= E01 + E10 of Kolmogorov & Zabih).
void requireMetric(const LabelingProblem& p) {
  const Eigen::MatrixXd& V = p.labelCost;
  if (V.size() == 0) return;  // Potts is a metric
  const double tol = 1e-9 * std::max(1.0, V.maxCoeff());
  for (int a = 0; a < p.numLabels; ++a)
    for (int b = 0; b < p.numLabels; ++b)
      for (int c = 0; c < p.numLabels; ++c)
        if (V(b, c) > V(b, a) + V(a, c) + tol)
          throw InvalidInput("alpha-expansion: labelCost violates the triangle inequality (V(" + std::to_string(b) +
                             "," + std::to_string(c) + ") > V(" + std::to_string(b) + "," + std::to_string(a) +
                             ") + V(" + std::to_string(a) + "," + std::to_string(c) +
                             ")); use alphaBetaSwap for a semi-metric");
}

std::vector<int> validateOptions(const LabelingProblem& p, const GraphLabelingOptions& o) {
  if (o.maxCycles < 1) throw InvalidInput("graph labeling: maxCycles must be >= 1");
  if (!std::isfinite(o.relativeTolerance) || o.relativeTolerance < 0.0)
    throw InvalidInput("graph labeling: relativeTolerance must be finite and >= 0");
  if (!o.initialLabels.empty()) {
    if (o.initialLabels.size() != static_cast<std::size_t>(p.numNodes))
      throw InvalidInput("graph labeling: initialLabels must have numNodes entries");
    for (int l : o.initialLabels)
      if (l < 0 || l >= p.numLabels) throw InvalidInput("graph labeling: initial label out of range");
  }
  std::vector<int> allowed = o.allowedLabels;
  for (int l : allowed)
    if (l < 0 || l >= p.numLabels) throw InvalidInput("graph labeling: allowed label out of range");
  if (allowed.empty())
    for (int l = 0; l < p.numLabels; ++l) allowed.push_back(l);
  std::sort(allowed.begin(), allowed.end());
  allowed.erase(std::unique(allowed.begin(), allowed.end()), allowed.end());
  return allowed;
}

std::vector<int> initialLabeling(const LabelingProblem& p, const GraphLabelingOptions& o,
                                 const std::vector<int>& allowed) {
  if (!o.initialLabels.empty()) return o.initialLabels;
  std::vector<int> labels(p.numNodes, allowed.front());
  for (int u = 0; u < p.numNodes; ++u)
    for (int l : allowed)
      if (p.unary(u, l) < p.unary(u, labels[u])) labels[u] = l;  // first minimum wins: deterministic
  return labels;
}

double energyUnchecked(const LabelingProblem& p, const LabelCost& V, const std::vector<int>& labels) {
  double e = 0.0;
  for (int u = 0; u < p.numNodes; ++u) e += p.unary(u, labels[u]);
  for (std::size_t k = 0; k < p.edgeU.size(); ++k) {
    const int a = labels[p.edgeU[k]], b = labels[p.edgeV[k]];
    if (a != b) e += p.edgeWeight[k] * V(a, b);
  }
  return e;
}

double checkedEnergy(const LabelingProblem& p, const LabelCost& V, const std::vector<int>& labels) {
  const double e = energyUnchecked(p, V, labels);
  if (!std::isfinite(e)) throw InvalidInput("graph labeling: the energy overflows (costs too large)");
  return e;
}

// One expansion move: x = 0 keeps l_u, x = 1 takes alpha. Nodes already labelled alpha are fixed
// (zero capacities, never change).
bool buildExpansion(const LabelingProblem& p, const LabelCost& V, const std::vector<int>& labels, int alpha,
                    MoveNetwork& net) {
  if (std::find_if(labels.begin(), labels.end(), [alpha](int l) { return l != alpha; }) == labels.end()) return false;
  net.reset();
  for (int u = 0; u < p.numNodes; ++u)
    if (labels[u] != alpha) net.addUnary(u, p.unary(u, labels[u]), p.unary(u, alpha));
  for (int k = 0; k < static_cast<int>(p.edgeU.size()); ++k) {
    const int u = p.edgeU[k], v = p.edgeV[k];
    const double w = p.edgeWeight[k];
    const int lu = labels[u], lv = labels[v];
    if (w == 0.0 || (lu == alpha && lv == alpha)) continue;
    if (lu == alpha) {  // u fixed at alpha: the term only depends on x_v
      net.addUnary(v, w * V(alpha, lv), 0.0);
    } else if (lv == alpha) {
      net.addUnary(u, w * V(lu, alpha), 0.0);
    } else {
      // E(x_u, x_v) with A = E00, B = E01, C = E10, D = E11 = 0 (both alpha):
      //   A + (C - A) x_u + (D - C) x_v + (B + C - A - D)(1 - x_u) x_v.
      const double A = w * V(lu, lv), B = w * V(lu, alpha), C = w * V(alpha, lv), D = 0.0;
      net.addUnary(u, A, C);
      net.addUnary(v, 0.0, D - C);
      // B + C - A - D >= 0 by the triangle inequality; rounding can make it -1e-17, clamped to
      // 0 in setPairArcs (the move's true energy is re-evaluated before it is accepted).
      net.setPairArcs(k, B + C - A - D, 0.0);
    }
  }
  return true;
}

// One swap move on the nodes labelled alpha or beta: x = 0 -> alpha, x = 1 -> beta.
bool buildSwap(const LabelingProblem& p, const LabelCost& V, const std::vector<int>& labels, int alpha, int beta,
               MoveNetwork& net) {
  auto active = [&](int l) { return l == alpha || l == beta; };
  if (std::find_if(labels.begin(), labels.end(), active) == labels.end()) return false;
  net.reset();
  for (int u = 0; u < p.numNodes; ++u)
    if (active(labels[u])) net.addUnary(u, p.unary(u, alpha), p.unary(u, beta));
  const double vab = V(alpha, beta), vba = V(beta, alpha);
  for (int k = 0; k < static_cast<int>(p.edgeU.size()); ++k) {
    const int u = p.edgeU[k], v = p.edgeV[k];
    const double w = p.edgeWeight[k];
    if (w == 0.0) continue;
    const bool au = active(labels[u]), av = active(labels[v]);
    if (au && av) {
      // w V [x_u != x_v]: u->v is cut for (alpha, beta), v->u for (beta, alpha).
      net.setPairArcs(k, w * vab, w * vba);
    } else if (au) {
      const int lv = labels[v];
      net.addUnary(u, w * V(alpha, lv), w * V(beta, lv));
    } else if (av) {
      const int lu = labels[u];
      net.addUnary(v, w * V(lu, alpha), w * V(lu, beta));
    }
  }
  return true;
}

template <typename Moves, typename Build, typename Apply>
GraphLabelingResult runMoves(const LabelingProblem& p, const GraphLabelingOptions& o, const RunControl& control,
                             const std::vector<int>& allowed, const Moves& moves, const Build& build,
                             const Apply& apply, const char* stage) {
  const LabelCost V = labelCostOf(p);
  GraphLabelingResult result;
  result.labels = initialLabeling(p, o, allowed);
  result.initialEnergy = checkedEnergy(p, V, result.labels);
  result.energy = result.initialEnergy;
  if (p.numNodes == 0 || moves.empty()) return result;

  MoveNetwork net(p.numNodes, p.edgeU, p.edgeV);
  std::vector<std::uint8_t> x;
  std::vector<int> candidate;
  const std::size_t totalMoves = static_cast<std::size_t>(o.maxCycles) * moves.size();
  std::size_t done = 0;
  // A move that failed on the current labeling fails again until another move changes it: once
  // moves.size() consecutive moves failed, the labeling is a local minimum for every move.
  std::size_t movesSinceChange = 0;
  for (int cycle = 0; cycle < o.maxCycles; ++cycle) {
    const double cycleStart = result.energy;
    for (const auto& move : moves) {
      control.checkpoint(done++, totalMoves, stage);
      // build() returns false when the move has no node it could change (e.g. a swap pair with no
      // node labelled alpha or beta): no flow problem to solve.
      double e = std::numeric_limits<double>::infinity();
      if (build(result.labels, move, net)) {
        net.solve(x);
        candidate = result.labels;
        apply(candidate, x, move);
        e = energyUnchecked(p, V, candidate);
      }
      // Strictly lower only: with float costs a "free" move can evaluate a hair higher, and
      // accepting it could cycle; this keeps the energy monotone.
      if (std::isfinite(e) && e < result.energy) {
        result.labels.swap(candidate);
        result.energy = e;
        movesSinceChange = 0;
      } else if (++movesSinceChange >= moves.size()) {
        break;
      }
    }
    ++result.cycles;
    result.energyPerCycle.push_back(result.energy);
    if (movesSinceChange >= moves.size()) break;  // local minimum w.r.t. every move
    if (cycleStart - result.energy <= o.relativeTolerance * std::abs(cycleStart)) break;
  }
  control.checkpoint(totalMoves, totalMoves, stage);
  return result;
}

}  // namespace

double labelingEnergy(const LabelingProblem& problem, const std::vector<int>& labels) {
  validateProblem(problem);
  if (labels.size() != static_cast<std::size_t>(problem.numNodes))
    throw InvalidInput("labelingEnergy: labels must have numNodes entries");
  for (int l : labels)
    if (l < 0 || l >= problem.numLabels) throw InvalidInput("labelingEnergy: label out of range");
  return energyUnchecked(problem, labelCostOf(problem), labels);
}

GraphLabelingResult alphaExpansion(const LabelingProblem& problem, const GraphLabelingOptions& options,
                                   const RunControl& control) {
  validateProblem(problem);
  requireMetric(problem);
  const std::vector<int> allowed = validateOptions(problem, options);
  const LabelCost V = labelCostOf(problem);
  auto build = [&](const std::vector<int>& labels, int alpha, MoveNetwork& net) {
    return buildExpansion(problem, V, labels, alpha, net);
  };
  auto apply = [](std::vector<int>& labels, const std::vector<std::uint8_t>& x, int alpha) {
    for (std::size_t u = 0; u < labels.size(); ++u)
      if (x[u]) labels[u] = alpha;  // fixed alpha nodes have zero t-links and land here too: harmless
  };
  return runMoves(problem, options, control, allowed, allowed, build, apply, "alpha-expansion");
}

LabelingProblem contractLabelingProblem(const LabelingProblem& problem, const std::vector<int>& group, int numGroups) {
  validateProblem(problem);
  if (numGroups < 0) throw InvalidInput("contractLabelingProblem: numGroups must be >= 0");
  if (group.size() != static_cast<std::size_t>(problem.numNodes))
    throw InvalidInput("contractLabelingProblem: group must have numNodes entries");
  for (int g : group)
    if (g < 0 || g >= numGroups) throw InvalidInput("contractLabelingProblem: group id out of range");
  LabelingProblem out;
  out.numNodes = numGroups;
  out.numLabels = problem.numLabels;
  out.labelCost = problem.labelCost;
  out.unary = RowMatrix::Zero(numGroups, problem.numLabels);
  for (int u = 0; u < problem.numNodes; ++u) out.unary.row(group[u]) += problem.unary.row(u);
  // (smaller group, larger group) -> summed weight, summed in input order (stable sort).
  std::vector<std::pair<std::uint64_t, double>> between;
  for (std::size_t k = 0; k < problem.edgeU.size(); ++k) {
    int a = group[problem.edgeU[k]], b = group[problem.edgeV[k]];
    if (a == b) continue;
    if (a > b) std::swap(a, b);
    between.emplace_back((static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b), problem.edgeWeight[k]);
  }
  std::stable_sort(between.begin(), between.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  for (std::size_t k = 0; k < between.size();) {
    double w = 0.0;
    std::size_t e = k;
    for (; e < between.size() && between[e].first == between[k].first; ++e) w += between[e].second;
    out.edgeU.push_back(static_cast<int>(between[k].first >> 32));
    out.edgeV.push_back(static_cast<int>(between[k].first & 0xffffffffu));
    out.edgeWeight.push_back(w);
    k = e;
  }
  return out;
}

GraphLabelingResult alphaBetaSwap(const LabelingProblem& problem, const GraphLabelingOptions& options,
                                  const RunControl& control) {
  validateProblem(problem);
  const std::vector<int> allowed = validateOptions(problem, options);
  const LabelCost V = labelCostOf(problem);
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < allowed.size(); ++i)
    for (std::size_t j = i + 1; j < allowed.size(); ++j) pairs.emplace_back(allowed[i], allowed[j]);
  auto build = [&](const std::vector<int>& labels, const std::pair<int, int>& ab, MoveNetwork& net) {
    return buildSwap(problem, V, labels, ab.first, ab.second, net);
  };
  auto apply = [](std::vector<int>& labels, const std::vector<std::uint8_t>& x, const std::pair<int, int>& ab) {
    for (std::size_t u = 0; u < labels.size(); ++u)
      if (labels[u] == ab.first || labels[u] == ab.second) labels[u] = x[u] ? ab.second : ab.first;
  };
  return runMoves(problem, options, control, allowed, pairs, build, apply, "alpha-beta swap");
}

}  // namespace partscope
