#include "mesh/validation.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <sstream>

namespace partscope {

namespace {
struct Dsu {
  std::vector<int> parent;
  explicit Dsu(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};
}  // namespace

MeshReport computeMeshReport(const Mesh& mesh) {
  MeshReport r;
  const int n = mesh.numVertices(), m = mesh.numFaces();
  const auto& F = mesh.faces();
  r.vertices = n;
  r.faces = m;
  r.polygons = mesh.numPolygons();
  r.components = mesh.numComponents();
  r.boundaryLoops = static_cast<int>(mesh.boundaryLoops().size());
  r.totalArea = mesh.totalArea();
  r.boundingDiagonal = mesh.boundingDiagonal();

  std::vector<char> referenced(static_cast<std::size_t>(n), 0);
  for (int f = 0; f < m; ++f) {
    for (int k = 0; k < 3; ++k) referenced[F(f, k)] = 1;
    if (mesh.faceAreas()[f] <= 0.0) ++r.degenerateFaces;
  }
  r.unreferencedVertices = static_cast<int>(std::count(referenced.begin(), referenced.end(), 0));

  std::vector<std::array<int, 3>> sorted(static_cast<std::size_t>(m));
  for (int f = 0; f < m; ++f) {
    sorted[f] = {F(f, 0), F(f, 1), F(f, 2)};
    std::sort(sorted[f].begin(), sorted[f].end());
  }
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i] == sorted[i - 1]) ++r.duplicateFaces;

  // Edges: (min, max, face, corner of the edge start). Count uses per undirected edge.
  struct E {
    std::uint64_t key;
    int face, k;
  };
  std::vector<E> edges;
  edges.reserve(static_cast<std::size_t>(m) * 3);
  for (int f = 0; f < m; ++f)
    for (int k = 0; k < 3; ++k) {
      const auto a = static_cast<std::uint32_t>(F(f, k)), b = static_cast<std::uint32_t>(F(f, (k + 1) % 3));
      if (a == b) continue;
      edges.push_back({(static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b), f, k});
    }
  std::sort(edges.begin(), edges.end(), [](const E& x, const E& y) { return x.key < y.key; });
  // Corner DSU: corners (f, k) around the same vertex joined when their faces share an edge
  // through that vertex; a vertex whose corners form more than one group is non-manifold.
  Dsu dsu(static_cast<std::size_t>(m) * 3);
  auto cornerOf = [&](int f, int v) {
    for (int k = 0; k < 3; ++k)
      if (F(f, k) == v) return f * 3 + k;
    return -1;
  };
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    const std::size_t count = j - i;
    if (count == 1) ++r.boundaryEdges;
    if (count > 2) ++r.nonManifoldEdges;
    const int a = static_cast<int>(edges[i].key >> 32), b = static_cast<int>(edges[i].key & 0xffffffffu);
    if (count == 2) {  // only manifold edges join fans; a non-manifold edge already counts
      const int f = edges[i].face, g = edges[i + 1].face;
      for (int v : {a, b}) {
        const int cf = cornerOf(f, v), cg = cornerOf(g, v);
        if (cf >= 0 && cg >= 0) dsu.unite(cf, cg);
      }
    }
    i = j;
  }
  std::vector<int> firstRoot(static_cast<std::size_t>(n), -1);
  std::vector<char> nonManifold(static_cast<std::size_t>(n), 0);
  for (int f = 0; f < m; ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = F(f, k);
      if (k > 0 && (F(f, 0) == v || (k == 2 && F(f, 1) == v))) continue;  // repeated corner
      const int root = dsu.find(f * 3 + k);
      if (firstRoot[v] < 0)
        firstRoot[v] = root;
      else if (firstRoot[v] != root)
        nonManifold[v] = 1;
    }
  r.nonManifoldVertices = static_cast<int>(std::count(nonManifold.begin(), nonManifold.end(), 1));
  return r;
}

std::string formatMeshReport(const MeshReport& r) {
  std::ostringstream o;
  o << "vertices:              " << r.vertices << '\n'
    << "faces (triangles):     " << r.faces << '\n'
    << "polygons in file:      " << r.polygons << '\n'
    << "connected components:  " << r.components << '\n'
    << "boundary loops:        " << r.boundaryLoops << " (" << r.boundaryEdges << " boundary edges)\n"
    << "non-manifold edges:    " << r.nonManifoldEdges << '\n'
    << "non-manifold vertices: " << r.nonManifoldVertices << '\n'
    << "degenerate faces:      " << r.degenerateFaces << '\n'
    << "duplicate faces:       " << r.duplicateFaces << '\n'
    << "unreferenced vertices: " << r.unreferencedVertices << '\n'
    << "total area:            " << r.totalArea << '\n'
    << "bounding diagonal:     " << r.boundingDiagonal << '\n';
  return o.str();
}

}  // namespace partscope
