#include "mesh/decimation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "util/errors.h"

namespace partscope {

namespace {
struct TripleHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& t) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::int64_t v : t) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

// Cell id of every vertex for a grid of n cells along the longest side; returns the number of
// distinct cells, and fills cellOf with dense ids 0..k-1 (by first vertex).
int clusterVertices(const Mesh& mesh, int n, std::vector<int>& cellOf) {
  const auto& V = mesh.vertices();
  const Eigen::RowVector3d lo = V.colwise().minCoeff(), hi = V.colwise().maxCoeff();
  const double side = std::max((hi - lo).maxCoeff(), 1e-300);
  const double cell = side / n;
  std::unordered_map<std::int64_t, int> ids;
  ids.reserve(static_cast<std::size_t>(V.rows()) / 2 + 16);
  cellOf.resize(static_cast<std::size_t>(V.rows()));
  const std::int64_t m = static_cast<std::int64_t>(n) + 1;
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    std::int64_t key = 0;
    for (int k = 0; k < 3; ++k) {
      const auto c = std::clamp<std::int64_t>(static_cast<std::int64_t>((V(v, k) - lo[k]) / cell), 0, n);
      key = key * m + c;
    }
    const auto [it, inserted] = ids.try_emplace(key, static_cast<int>(ids.size()));
    cellOf[static_cast<std::size_t>(v)] = it->second;
  }
  return static_cast<int>(ids.size());
}

int survivingFaces(const Mesh& mesh, const std::vector<int>& cellOf, std::vector<int>* sourceFace,
                   std::vector<std::array<int, 3>>* faces) {
  const auto& F = mesh.faces();
  std::unordered_map<std::array<std::int64_t, 3>, int, TripleHash> seen;
  seen.reserve(static_cast<std::size_t>(F.rows()) / 2 + 16);
  int count = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const std::array<int, 3> c = {cellOf[F(f, 0)], cellOf[F(f, 1)], cellOf[F(f, 2)]};
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
    std::array<std::int64_t, 3> key = {c[0], c[1], c[2]};
    std::sort(key.begin(), key.end());
    if (!seen.try_emplace(key, count).second) continue;
    ++count;
    if (sourceFace) sourceFace->push_back(static_cast<int>(f));
    if (faces) faces->push_back(c);  // orientation of the first face with this triple
  }
  return count;
}
}  // namespace

ClusterDecimation decimateByVertexClustering(const Mesh& mesh, int targetFaces, const RunControl& control) {
  if (targetFaces < 4) throw InvalidInput("decimateByVertexClustering: targetFaces must be >= 4");
  ClusterDecimation out;
  const int F = mesh.numFaces();
  if (F <= targetFaces || mesh.numVertices() == 0) {
    out.mesh = mesh;
    out.sourceFace.resize(static_cast<std::size_t>(F));
    std::iota(out.sourceFace.begin(), out.sourceFace.end(), 0);
    return out;
  }
  // A surface crossed by an n^3 grid occupies ~c n^2 cells and keeps ~2 faces per cell: start from
  // the ratio of vertices and refine n by the square root of the miss.
  std::vector<int> cellOf;
  int n = std::max(2, static_cast<int>(std::sqrt(static_cast<double>(targetFaces) / 2.0)));
  int faces = 0;
  for (int pass = 0; pass < 7; ++pass) {
    control.throwIfCancelled();
    clusterVertices(mesh, n, cellOf);
    faces = survivingFaces(mesh, cellOf, nullptr, nullptr);
    const double ratio = static_cast<double>(targetFaces) / std::max(faces, 1);
    if (ratio > 1.0 / 1.5 && ratio < 1.5) break;
    if (pass == 6) break;
    n = std::max(2, static_cast<int>(std::lround(n * std::sqrt(ratio))));
  }
  const int cells = clusterVertices(mesh, n, cellOf);
  std::vector<std::array<int, 3>> tris;
  survivingFaces(mesh, cellOf, &out.sourceFace, &tris);
  Mesh::Vertices V = Mesh::Vertices::Zero(cells, 3);
  std::vector<int> count(static_cast<std::size_t>(cells), 0);
  for (int v = 0; v < mesh.numVertices(); ++v) {
    V.row(cellOf[static_cast<std::size_t>(v)]) += mesh.vertices().row(v);
    ++count[static_cast<std::size_t>(cellOf[static_cast<std::size_t>(v)])];
  }
  for (int c = 0; c < cells; ++c) V.row(c) /= std::max(1, count[static_cast<std::size_t>(c)]);
  Mesh::Faces T(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t k = 0; k < tris.size(); ++k)
    T.row(static_cast<Eigen::Index>(k)) << tris[k][0], tris[k][1], tris[k][2];
  out.mesh = Mesh(std::move(V), std::move(T), {}, mesh.name() + " (LOD)");
  out.gridResolution = n;
  return out;
}

}  // namespace partscope
