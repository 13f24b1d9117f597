#include "mesh/mesh.h"

#include <Eigen/Geometry>
#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>
#include <cmath>
#include <mutex>
#include <numeric>

#include "util/errors.h"
#include "util/hash.h"

namespace partscope {

struct Mesh::Lazy {
  std::once_flag adjacencyOnce;
  FaceAdjacency adjacency;
  std::once_flag componentsOnce;
  std::vector<int> components;
  int numComponents = 0;
  std::once_flag loopsOnce;
  std::vector<std::vector<int>> loops;
  std::once_flag openMeshOnce;
  TriMesh openMesh;
  std::vector<int> openMeshToOriginal;
};

Mesh::Mesh() : m_lazy(std::make_shared<Lazy>()) {}

Mesh::Mesh(Vertices vertices, Faces faces, std::vector<int> faceToPolygon, std::string name)
    : m_name(std::move(name)),
      m_vertices(std::move(vertices)),
      m_faces(std::move(faces)),
      m_faceToPolygon(std::move(faceToPolygon)),
      m_lazy(std::make_shared<Lazy>()) {
  const Eigen::Index n = m_vertices.rows();
  const Eigen::Index m = m_faces.rows();
  if (!m_vertices.allFinite()) {
    for (Eigen::Index v = 0; v < n; ++v)
      if (!m_vertices.row(v).allFinite())
        throw InvalidInput("vertex " + std::to_string(v) + " has a non-finite coordinate");
  }
  for (Eigen::Index f = 0; f < m; ++f)
    for (int k = 0; k < 3; ++k)
      if (m_faces(f, k) < 0 || m_faces(f, k) >= n)
        throw InvalidInput("face " + std::to_string(f) + " refers to vertex " + std::to_string(m_faces(f, k)) +
                           " but there are " + std::to_string(n) + " vertices");
  if (m_faceToPolygon.empty()) {
    m_faceToPolygon.resize(static_cast<std::size_t>(m));
    std::iota(m_faceToPolygon.begin(), m_faceToPolygon.end(), 0);
  } else if (static_cast<Eigen::Index>(m_faceToPolygon.size()) != m) {
    throw InvalidInput("faceToPolygon has " + std::to_string(m_faceToPolygon.size()) + " entries for " +
                       std::to_string(m) + " faces");
  }
  m_numPolygons = m_faceToPolygon.empty() ? 0 : m_faceToPolygon.back() + 1;

  m_areas.resize(m);
  m_normals.resize(m, 3);
  m_centroids.resize(m, 3);
  for (Eigen::Index f = 0; f < m; ++f) {
    const Eigen::Vector3d a = m_vertices.row(m_faces(f, 0));
    const Eigen::Vector3d b = m_vertices.row(m_faces(f, 1));
    const Eigen::Vector3d c = m_vertices.row(m_faces(f, 2));
    const Eigen::Vector3d cr = (b - a).cross(c - a);
    const double len = cr.norm();
    m_areas[f] = 0.5 * len;
    m_normals.row(f) = len > 0.0 ? Eigen::Vector3d(cr / len) : Eigen::Vector3d::Zero();
    m_centroids.row(f) = (a + b + c) / 3.0;
  }
  m_totalArea = m_areas.sum();
  if (n > 0) {
    m_min = m_vertices.colwise().minCoeff();
    m_max = m_vertices.colwise().maxCoeff();
  }
  Hasher h;
  h.value(n).value(m);
  h.bytes(m_vertices.data(), sizeof(double) * static_cast<std::size_t>(m_vertices.size()));
  h.bytes(m_faces.data(), sizeof(int) * static_cast<std::size_t>(m_faces.size()));
  m_hash = h.digest();
}

Mesh Mesh::fromPolygons(const PolygonSoup& soup, std::string name) {
  const std::size_t n = soup.numVertices();
  const std::size_t p = soup.numPolygons();
  std::size_t triangles = 0;
  for (std::size_t i = 0; i < p; ++i) {
    const std::size_t corners = soup.polygonOffsets[i + 1] - soup.polygonOffsets[i];
    if (corners < 3)
      throw InvalidInput("polygon " + std::to_string(i) + " has " + std::to_string(corners) +
                         " corners (at least 3 needed)");
    triangles += corners - 2;
  }
  Vertices V(static_cast<Eigen::Index>(n), 3);
  std::copy(soup.positions.begin(), soup.positions.end(), V.data());
  Faces F(static_cast<Eigen::Index>(triangles), 3);
  std::vector<int> toPolygon(triangles);
  std::size_t t = 0;
  for (std::size_t i = 0; i < p; ++i) {
    const std::uint32_t* idx = soup.polygonIndices.data() + soup.polygonOffsets[i];
    const std::size_t corners = soup.polygonOffsets[i + 1] - soup.polygonOffsets[i];
    for (std::size_t k = 0; k < corners; ++k)
      if (idx[k] >= n)
        throw InvalidInput("polygon " + std::to_string(i) + " refers to vertex " + std::to_string(idx[k]) +
                           " but there are " + std::to_string(n) + " vertices");
    for (std::size_t k = 1; k + 1 < corners; ++k, ++t) {
      F(static_cast<Eigen::Index>(t), 0) = static_cast<int>(idx[0]);
      F(static_cast<Eigen::Index>(t), 1) = static_cast<int>(idx[k]);
      F(static_cast<Eigen::Index>(t), 2) = static_cast<int>(idx[k + 1]);
      toPolygon[t] = static_cast<int>(i);
    }
  }
  return Mesh(std::move(V), std::move(F), std::move(toPolygon), std::move(name));
}

namespace {
struct EdgeRecord {
  std::uint64_t key;  // (min << 32) | max
  int face;
};
}  // namespace

const FaceAdjacency& Mesh::adjacency() const {
  std::call_once(m_lazy->adjacencyOnce, [this] {
    const int m = numFaces();
    std::vector<EdgeRecord> edges;
    edges.reserve(static_cast<std::size_t>(m) * 3);
    for (int f = 0; f < m; ++f)
      for (int k = 0; k < 3; ++k) {
        const auto a = static_cast<std::uint32_t>(m_faces(f, k));
        const auto b = static_cast<std::uint32_t>(m_faces(f, (k + 1) % 3));
        if (a == b) continue;  // collapsed edge of a degenerate face: shares nothing
        const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
        edges.push_back({key, f});
      }
    std::sort(edges.begin(), edges.end(), [](const EdgeRecord& x, const EdgeRecord& y) {
      return x.key < y.key || (x.key == y.key && x.face < y.face);
    });
    // Count entries per face first (CSR), then fill.
    std::vector<int> degree(static_cast<std::size_t>(m) + 1, 0);
    auto forEachPair = [&](auto&& fn) {
      for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i + 1;
        while (j < edges.size() && edges[j].key == edges[i].key) ++j;
        for (std::size_t a = i; a < j; ++a)
          for (std::size_t b = i; b < j; ++b)
            if (a != b && edges[a].face != edges[b].face) fn(edges[a].face, edges[b].face, edges[a].key);
        i = j;
      }
    };
    forEachPair([&](int f, int, std::uint64_t) { ++degree[static_cast<std::size_t>(f) + 1]; });
    FaceAdjacency& adj = m_lazy->adjacency;
    adj.offsets.assign(static_cast<std::size_t>(m) + 1, 0);
    for (int f = 0; f < m; ++f) adj.offsets[f + 1] = adj.offsets[f] + degree[f + 1];
    const auto total = static_cast<std::size_t>(adj.offsets[m]);
    adj.neighbours.resize(total);
    adj.edgeLength.resize(total);
    adj.dihedral.resize(total);
    adj.concave.resize(total);
    std::vector<int> fill(adj.offsets.begin(), adj.offsets.end() - 1);
    forEachPair([&](int f, int g, std::uint64_t key) {
      const int slot = fill[f]++;
      const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
      adj.neighbours[slot] = g;
      adj.edgeLength[slot] = (m_vertices.row(a) - m_vertices.row(b)).norm();
      const Eigen::Vector3d nf = m_normals.row(f), ng = m_normals.row(g);
      const double c = std::clamp(nf.dot(ng), -1.0, 1.0);
      adj.dihedral[slot] = (nf.squaredNorm() == 0.0 || ng.squaredNorm() == 0.0) ? 0.0 : std::acos(c);
      const Eigen::Vector3d d = m_centroids.row(g) - m_centroids.row(f);
      adj.concave[slot] = nf.dot(d) > 1e-12 * d.norm() ? 1 : 0;
    });
  });
  return m_lazy->adjacency;
}

const std::vector<int>& Mesh::faceComponents() const {
  std::call_once(m_lazy->componentsOnce, [this] {
    const FaceAdjacency& adj = adjacency();
    const int m = numFaces();
    std::vector<int>& comp = m_lazy->components;
    comp.assign(static_cast<std::size_t>(m), -1);
    std::vector<int> stack;
    int next = 0;
    for (int s = 0; s < m; ++s) {
      if (comp[s] >= 0) continue;
      comp[s] = next;
      stack.push_back(s);
      while (!stack.empty()) {  // iterative: no recursion depth limit on big meshes
        const int f = stack.back();
        stack.pop_back();
        for (int e = adj.offsets[f]; e < adj.offsets[f + 1]; ++e) {
          const int g = adj.neighbours[e];
          if (comp[g] < 0) {
            comp[g] = next;
            stack.push_back(g);
          }
        }
      }
      ++next;
    }
    m_lazy->numComponents = next;
  });
  return m_lazy->components;
}

int Mesh::numComponents() const {
  faceComponents();
  return m_lazy->numComponents;
}

const std::vector<std::vector<int>>& Mesh::boundaryLoops() const {
  std::call_once(m_lazy->loopsOnce, [this] {
    // Boundary edges: used by exactly one face (undirected). Keep their face orientation a->b.
    const int m = numFaces();
    std::vector<std::pair<std::uint64_t, std::pair<int, int>>> edges;
    edges.reserve(static_cast<std::size_t>(m) * 3);
    for (int f = 0; f < m; ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = m_faces(f, k), b = m_faces(f, (k + 1) % 3);
        if (a == b) continue;
        const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
        edges.push_back({(lo << 32) | hi, {a, b}});
      }
    std::sort(edges.begin(), edges.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<std::pair<int, int>> boundary;
    for (std::size_t i = 0; i < edges.size();) {
      std::size_t j = i + 1;
      while (j < edges.size() && edges[j].first == edges[i].first) ++j;
      if (j - i == 1) boundary.push_back(edges[i].second);
      i = j;
    }
    std::sort(boundary.begin(), boundary.end());
    std::vector<char> used(boundary.size(), 0);
    auto findFrom = [&](int v) -> std::ptrdiff_t {
      auto it = std::lower_bound(boundary.begin(), boundary.end(), std::make_pair(v, -1));
      for (; it != boundary.end() && it->first == v; ++it)
        if (!used[static_cast<std::size_t>(it - boundary.begin())]) return it - boundary.begin();
      return -1;
    };
    for (std::size_t s = 0; s < boundary.size(); ++s) {
      if (used[s]) continue;
      std::vector<int> loop;
      std::ptrdiff_t e = static_cast<std::ptrdiff_t>(s);
      const int start = boundary[s].first;
      while (e >= 0) {
        used[static_cast<std::size_t>(e)] = 1;
        loop.push_back(boundary[static_cast<std::size_t>(e)].first);
        const int to = boundary[static_cast<std::size_t>(e)].second;
        if (to == start) break;
        e = findFrom(to);
      }
      m_lazy->loops.push_back(std::move(loop));
    }
  });
  return m_lazy->loops;
}

const TriMesh& Mesh::openMesh() const {
  std::call_once(m_lazy->openMeshOnce, [this] {
    TriMesh& om = m_lazy->openMesh;
    std::vector<int>& toOriginal = m_lazy->openMeshToOriginal;
    om.reserve(static_cast<std::size_t>(numVertices()), static_cast<std::size_t>(numFaces()) * 3,
               static_cast<std::size_t>(numFaces()));
    std::vector<TriMesh::VertexHandle> handles(static_cast<std::size_t>(numVertices()));
    for (int v = 0; v < numVertices(); ++v) {
      handles[v] = om.add_vertex(TriMesh::Point(m_vertices(v, 0), m_vertices(v, 1), m_vertices(v, 2)));
      toOriginal.push_back(v);
    }
    // OpenMesh refuses faces that would make a complex edge/vertex or repeat a vertex; such a face
    // gets its own copies of its corners so that face handle i stays face i.
    omerr().disable();
    for (int f = 0; f < numFaces(); ++f) {
      TriMesh::VertexHandle c[3] = {handles[m_faces(f, 0)], handles[m_faces(f, 1)], handles[m_faces(f, 2)]};
      TriMesh::FaceHandle fh;
      if (c[0] != c[1] && c[1] != c[2] && c[0] != c[2]) fh = om.add_face(c[0], c[1], c[2]);
      if (!fh.is_valid()) {
        for (int k = 0; k < 3; ++k) {
          const int v = m_faces(f, k);
          c[k] = om.add_vertex(TriMesh::Point(m_vertices(v, 0), m_vertices(v, 1), m_vertices(v, 2)));
          toOriginal.push_back(v);
        }
        fh = om.add_face(c[0], c[1], c[2]);
      }
      if (fh.idx() != f) throw SolverError("internal: OpenMesh face order diverged at face " + std::to_string(f));
    }
    omerr().enable();
  });
  return m_lazy->openMesh;
}

const std::vector<int>& Mesh::openMeshVertexToOriginal() const {
  openMesh();
  return m_lazy->openMeshToOriginal;
}

NormalizeResult normalizeMesh(const Mesh& mesh, const NormalizeOptions& options) {
  if (options.upAxis < 0 || options.upAxis > 2) throw InvalidInput("upAxis must be 0, 1 or 2");
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  // Rotation taking the chosen up axis to +y (a proper rotation: cyclic permutation of axes).
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (options.upAxis == 0)
    R << 0, 0, 1, 1, 0, 0, 0, 1, 0;  // x->y, y->z, z->x
  else if (options.upAxis == 2)
    R << 0, 1, 0, 0, 0, 1, 1, 0, 0;                                     // z->y, x->z, y->x
  if (options.flipUp) R = Eigen::Vector3d(1, -1, -1).asDiagonal() * R;  // rotate 180 degrees about x
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  if (options.center && mesh.totalArea() > 0.0)
    centre = (mesh.faceCentroids().transpose() * mesh.faceAreas()) / mesh.totalArea();
  else if (options.center)
    centre = 0.5 * (mesh.boundsMin() + mesh.boundsMax());
  double s = 1.0;
  if (options.scale == ScaleMode::UnitArea) {
    if (!(mesh.totalArea() > 0.0)) throw InvalidInput("cannot scale to unit area: the mesh has zero area");
    s = 1.0 / std::sqrt(mesh.totalArea());
  } else if (options.scale == ScaleMode::UnitDiagonal) {
    if (!(mesh.boundingDiagonal() > 0.0)) throw InvalidInput("cannot scale to unit diagonal: the mesh is a point");
    s = 1.0 / mesh.boundingDiagonal();
  }
  T.topLeftCorner<3, 3>() = s * R;
  T.topRightCorner<3, 1>() = -s * R * centre;
  Mesh::Vertices V = ((mesh.vertices().rowwise() - centre.transpose()) * (s * R).transpose());
  NormalizeResult r{Mesh(std::move(V), mesh.faces(), mesh.faceToPolygon(), mesh.name()), T};
  return r;
}

std::vector<double> faceMaxDihedralDegrees(const Mesh& mesh) {
  const FaceAdjacency& adj = mesh.adjacency();
  std::vector<double> out(static_cast<std::size_t>(mesh.numFaces()), 0.0);
  for (int f = 0; f < mesh.numFaces(); ++f)
    for (int k = adj.offsets[f]; k < adj.offsets[f + 1]; ++k)
      out[static_cast<std::size_t>(f)] = std::max(out[static_cast<std::size_t>(f)], adj.dihedral[k] * 180.0 / M_PI);
  return out;
}

}  // namespace partscope
