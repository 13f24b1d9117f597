#include "mesh/cut_path.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <unordered_set>
#include <utility>

#include "util/errors.h"

namespace partscope {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::uint64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

void checkVertex(int v, int n, const char* what) {
  if (v < 0 || v >= n)
    throw InvalidInput(std::string(what) + ": vertex " + std::to_string(v) + " is not in [0, " + std::to_string(n) +
                       ")");
}

}  // namespace

CutGraph::CutGraph(const Mesh& mesh, const CutPathOptions& options) {
  if (!(options.concavity >= 0.0) || !std::isfinite(options.concavity))
    throw InvalidInput("cut path: the concavity weight must be finite and >= 0");
  const auto& F = mesh.faces();
  const int nv = mesh.numVertices();
  const FaceAdjacency& adj = mesh.adjacency();  // the mesh's one definition of a crease: dihedral and concave
  // Every face edge once per face, grouped by key.
  struct Side {
    std::uint64_t key;
    int face;
  };
  std::vector<Side> sides;
  sides.reserve(static_cast<std::size_t>(F.rows()) * 3);
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (a != b) sides.push_back({edgeKey(a, b), f});
    }
  std::sort(sides.begin(), sides.end(),
            [](const Side& x, const Side& y) { return x.key != y.key ? x.key < y.key : x.face < y.face; });
  struct Edge {
    int a, b;
    double cost;
  };
  std::vector<Edge> edges;
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i + 1;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    const int a = static_cast<int>(sides[i].key >> 32), b = static_cast<int>(sides[i].key & 0xffffffffu);
    double factor = 1.0;
    if (j - i == 2) {  // a manifold interior edge: the crease between its two faces decides
      const int f = sides[i].face, g = sides[i + 1].face;
      for (int slot = adj.offsets[f]; slot < adj.offsets[f + 1]; ++slot)
        if (adj.neighbours[slot] == g) {
          if (adj.concave[slot]) factor = std::exp(-options.concavity * adj.dihedral[slot] / kPi);
          break;
        }
    }
    edges.push_back({a, b, (mesh.vertex(b) - mesh.vertex(a)).norm() * factor});
    i = j;
  }
  m_offsets.assign(static_cast<std::size_t>(nv) + 1, 0);
  for (const Edge& e : edges) {
    ++m_offsets[static_cast<std::size_t>(e.a) + 1];
    ++m_offsets[static_cast<std::size_t>(e.b) + 1];
  }
  for (std::size_t v = 0; v < static_cast<std::size_t>(nv); ++v) m_offsets[v + 1] += m_offsets[v];
  m_targets.resize(static_cast<std::size_t>(m_offsets.back()));
  m_costs.resize(m_targets.size());
  std::vector<int> fill(m_offsets.begin(), m_offsets.end() - 1);
  // Edges come sorted by (a, b) with a < b: the pass that files each edge under its larger end first, then the pass
  // under its smaller end, leaves each vertex's list sorted by neighbour (smaller neighbours, then larger ones).
  for (const Edge& e : edges) {
    const auto ib = static_cast<std::size_t>(fill[static_cast<std::size_t>(e.b)]++);
    m_targets[ib] = e.a;
    m_costs[ib] = e.cost;
  }
  for (const Edge& e : edges) {
    const auto ia = static_cast<std::size_t>(fill[static_cast<std::size_t>(e.a)]++);
    m_targets[ia] = e.b;
    m_costs[ia] = e.cost;
  }
}

double CutGraph::edgeCost(int a, int b) const {
  if (a < 0 || a >= numVertices()) return std::numeric_limits<double>::infinity();
  const auto begin = m_targets.begin() + m_offsets[static_cast<std::size_t>(a)];
  const auto end = m_targets.begin() + m_offsets[static_cast<std::size_t>(a) + 1];
  const auto it = std::lower_bound(begin, end, b);
  return it != end && *it == b ? m_costs[static_cast<std::size_t>(it - m_targets.begin())]
                               : std::numeric_limits<double>::infinity();
}

std::vector<int> CutGraph::path(int from, int to, const RunControl& control) const {
  const int n = numVertices();
  checkVertex(from, n, "cut path");
  checkVertex(to, n, "cut path");
  if (from == to) return {from};
  std::vector<double> dist(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  std::vector<int> pred(static_cast<std::size_t>(n), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  dist[static_cast<std::size_t>(from)] = 0.0;
  heap.emplace(0.0, from);
  std::size_t popped = 0;
  bool reached = false;
  while (!heap.empty()) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (d > dist[static_cast<std::size_t>(v)]) continue;
    if (v == to) {
      reached = true;
      break;
    }
    if ((++popped & 0xffff) == 0) control.throwIfCancelled();
    for (int k = m_offsets[static_cast<std::size_t>(v)]; k < m_offsets[static_cast<std::size_t>(v) + 1]; ++k) {
      const int u = m_targets[static_cast<std::size_t>(k)];
      const double nd = d + m_costs[static_cast<std::size_t>(k)];
      double& du = dist[static_cast<std::size_t>(u)];
      int& pu = pred[static_cast<std::size_t>(u)];
      if (nd < du || (nd == du && v < pu)) {  // ties: the smaller predecessor
        const bool better = nd < du;
        du = nd;
        pu = v;
        if (better) heap.emplace(nd, u);
      }
    }
  }
  if (!reached) return {};
  std::vector<int> out;
  for (int v = to; v != -1; v = pred[static_cast<std::size_t>(v)]) out.push_back(v);
  std::reverse(out.begin(), out.end());
  return out;
}

std::vector<int> cutPathThrough(const CutGraph& graph, std::span<const int> waypoints, bool closed,
                                const RunControl& control) {
  std::vector<int> points;
  for (int w : waypoints) {
    checkVertex(w, graph.numVertices(), "cut path");
    if (points.empty() || points.back() != w) points.push_back(w);
  }
  if (closed && points.size() > 1 && points.back() == points.front()) points.pop_back();
  const std::size_t needed = closed ? 3 : 2;
  if (points.size() < needed)
    throw InvalidInput(std::string("cut path: ") + (closed ? "a closed path needs 3" : "a path needs 2") +
                       " different points, got " + std::to_string(points.size()));
  if (closed) points.push_back(points.front());
  std::vector<int> out = {points.front()};
  for (std::size_t i = 1; i < points.size(); ++i) {
    const std::vector<int> leg = graph.path(points[i - 1], points[i], control);
    if (leg.empty())
      throw InvalidInput("cut path: vertices " + std::to_string(points[i - 1]) + " and " + std::to_string(points[i]) +
                         " are on different pieces of the mesh");
    out.insert(out.end(), leg.begin() + 1, leg.end());
  }
  return out;
}

std::vector<int> facesInsideCut(const Mesh& mesh, std::span<const int> pathVertices, int seedFace,
                                std::span<const int> faceLabels) {
  const int nf = mesh.numFaces();
  if (seedFace < 0 || seedFace >= nf)
    throw InvalidInput("cut: face " + std::to_string(seedFace) + " is not in [0, " + std::to_string(nf) + ")");
  if (!faceLabels.empty() && faceLabels.size() != static_cast<std::size_t>(nf))
    throw InvalidInput("cut: " + std::to_string(faceLabels.size()) + " labels for " + std::to_string(nf) + " faces");
  std::unordered_set<std::uint64_t> cut;
  for (std::size_t i = 0; i < pathVertices.size(); ++i) {
    checkVertex(pathVertices[i], mesh.numVertices(), "cut");
    if (i > 0 && pathVertices[i] != pathVertices[i - 1]) cut.insert(edgeKey(pathVertices[i - 1], pathVertices[i]));
  }
  const auto& F = mesh.faces();
  const FaceAdjacency& adj = mesh.adjacency();
  const int label = faceLabels.empty() ? 0 : faceLabels[static_cast<std::size_t>(seedFace)];
  std::vector<char> seen(static_cast<std::size_t>(nf), 0);
  std::vector<int> queue = {seedFace}, out;
  seen[static_cast<std::size_t>(seedFace)] = 1;
  while (!queue.empty()) {
    const int f = queue.back();
    queue.pop_back();
    out.push_back(f);
    for (int k = adj.offsets[static_cast<std::size_t>(f)]; k < adj.offsets[static_cast<std::size_t>(f) + 1]; ++k) {
      const int g = adj.neighbours[static_cast<std::size_t>(k)];
      if (seen[static_cast<std::size_t>(g)]) continue;
      if (!faceLabels.empty() && faceLabels[static_cast<std::size_t>(g)] != label) continue;
      // The shared edge: the two corners the faces have in common.
      std::array<int, 2> shared{-1, -1};
      int found = 0;
      for (int i = 0; i < 3 && found < 2; ++i)
        for (int j = 0; j < 3; ++j)
          if (F(f, i) == F(g, j)) {
            shared[static_cast<std::size_t>(found++)] = F(f, i);
            break;
          }
      if (found == 2 && cut.count(edgeKey(shared[0], shared[1]))) continue;
      seen[static_cast<std::size_t>(g)] = 1;
      queue.push_back(g);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace partscope
