#include "methods/partial/partial_eval.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "geometry/geodesics.h"
#include "mesh/export.h"
#include "util/errors.h"

namespace partscope {

PartialCut cutGeodesicBall(const Mesh& mesh, double fraction, std::uint64_t seed) {
  if (!mesh.hasSurface()) throw InvalidInput("partial cut: mesh '" + mesh.name() + "' has no faces or zero area");
  if (!(fraction >= 0.0 && fraction < 1.0)) throw InvalidInput("partial cut: fraction must be in [0, 1)");
  const int F = mesh.numFaces(), V = mesh.numVertices();
  const int start = areaWeightedFace(mesh, seed * 0x9E3779B97F4A7C15ull + 0xC077);
  const Eigen::VectorXd d0 = faceGeodesicDistances(mesh, {start});
  int centre = start;
  for (int f = 0; f < F; ++f)
    if (std::isfinite(d0[f]) && d0[f] > d0[centre]) centre = f;
  const Eigen::VectorXd dc = faceGeodesicDistances(mesh, {centre});
  std::vector<int> order(static_cast<std::size_t>(F));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return dc[x] < dc[y]; });
  std::vector<char> removed(static_cast<std::size_t>(F), 0);
  double gone = 0.0;
  for (int f : order) {
    if (gone >= fraction * mesh.totalArea()) break;
    removed[static_cast<std::size_t>(f)] = 1;
    gone += mesh.faceAreas()[f];
  }
  PartialCut cut;
  cut.removedAreaFraction = gone / mesh.totalArea();
  for (int f = 0; f < F; ++f)
    if (!removed[static_cast<std::size_t>(f)]) cut.keptFaces.push_back(f);
  if (cut.keptFaces.empty()) throw InvalidInput("partial cut: nothing left of mesh '" + mesh.name() + "'");
  std::vector<int> remap;  // original vertex -> cut vertex, -1 for removed ones
  cut.mesh = extractFaces(mesh, cut.keptFaces, mesh.name() + " (partial)", &remap);
  // Removed vertices: the nearest kept vertex along mesh edges.
  std::vector<int> kept, nearest;
  for (int v = 0; v < V; ++v)
    if (remap[static_cast<std::size_t>(v)] >= 0) kept.push_back(v);
  vertexGeodesicDistances(mesh, kept, {}, &nearest);
  cut.vertexMap.assign(static_cast<std::size_t>(V), -1);
  for (int v = 0; v < V; ++v) {
    const int k = nearest[static_cast<std::size_t>(v)];
    if (k >= 0)
      cut.vertexMap[static_cast<std::size_t>(v)] = remap[static_cast<std::size_t>(kept[static_cast<std::size_t>(k)])];
  }
  return cut;
}

std::vector<int> composeVertexMaps(const std::vector<int>& first, const std::vector<int>& second) {
  std::vector<int> out(first.size(), -1);
  for (std::size_t v = 0; v < first.size(); ++v) {
    const int m = first[v];
    if (m >= 0) {
      if (static_cast<std::size_t>(m) >= second.size()) throw InvalidInput("vertex maps: index out of range");
      out[v] = second[static_cast<std::size_t>(m)];
    }
  }
  return out;
}

std::vector<double> matchErrors(const Mesh& a, const Mesh& b, const PartialMatchResult& r,
                                const std::vector<int>& vertexMapAtoB) {
  if (vertexMapAtoB.size() != static_cast<std::size_t>(a.numVertices()))
    throw InvalidInput("match errors: the vertex map has " + std::to_string(vertexMapAtoB.size()) + " entries for " +
                       std::to_string(a.numVertices()) + " vertices");
  if (r.featuresB.distances.cols() != b.numFaces()) throw InvalidInput("match errors: result of another mesh");
  // Faces around each vertex of B (CSR); the error is to the nearest of them.
  std::vector<int> offset(static_cast<std::size_t>(b.numVertices()) + 1, 0), around;
  for (int f = 0; f < b.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) ++offset[static_cast<std::size_t>(b.faces()(f, k)) + 1];
  for (std::size_t v = 0; v + 1 < offset.size(); ++v) offset[v + 1] += offset[v];
  around.resize(static_cast<std::size_t>(offset.back()));
  std::vector<int> fill(offset.begin(), offset.end() - 1);
  for (int f = 0; f < b.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) around[static_cast<std::size_t>(fill[static_cast<std::size_t>(b.faces()(f, k))]++)] = f;
  std::vector<double> err;
  for (const PointMatch& m : r.matches) {
    const int v = a.faces()(m.faceA, 0);
    const int g = vertexMapAtoB[static_cast<std::size_t>(v)];
    if (g < -1 || g >= b.numVertices()) throw InvalidInput("match errors: vertex map entry out of range");
    double e = std::numeric_limits<double>::quiet_NaN();
    if (g >= 0)
      for (int k = offset[static_cast<std::size_t>(g)]; k < offset[static_cast<std::size_t>(g) + 1]; ++k) {
        const double d = r.featuresB.distances(m.featureB, around[static_cast<std::size_t>(k)]);
        if (!(e <= d)) e = d;  // also replaces the initial NaN
      }
    err.push_back(e);
  }
  return err;
}

}  // namespace partscope
