#pragma once
// Mesh: PartScope's immutable triangle mesh. Face i is always the i-th triangle of the file's
// fan-triangulated polygons (faceToPolygon() maps back); nothing is reordered or dropped.
// Per-face quantities every pipeline needs are cached; the OpenMesh half-edge view is built on
// first use, duplicating vertices where a non-manifold configuration needs it, so that OpenMesh
// face handle i is face i.
#include <Eigen/Core>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mesh/polygon_soup.h"

namespace partscope {

struct OpenMeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<OpenMeshTraits>;

// The dual graph in CSR form: neighbours of face f are neighbours[offsets[f] .. offsets[f+1]).
// Two faces are neighbours when they share an edge (same two vertex ids); at a non-manifold edge
// every pair of its faces is connected.
struct FaceAdjacency {
  std::vector<int> offsets;           // size numFaces + 1
  std::vector<int> neighbours;        // face ids
  std::vector<double> edgeLength;     // length of the shared edge, per entry
  std::vector<double> dihedral;       // angle between the two face normals, radians in [0, pi]; 0 = flat
  std::vector<std::uint8_t> concave;  // 1 when the neighbour folds towards the normal side
  int degree(int f) const { return offsets[f + 1] - offsets[f]; }
};

class Mesh {
 public:
  using Vertices = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
  using Faces = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

  Mesh();
  // Pre: every index in [0, V.rows()); faceToPolygon empty or of size F.rows().
  // Throws InvalidInput (out-of-range index, non-finite coordinate).
  Mesh(Vertices vertices, Faces faces, std::vector<int> faceToPolygon = {}, std::string name = {});

  // Fan-triangulates each polygon (v0 v1 v2, v0 v2 v3, ...). Throws InvalidInput for a polygon
  // with fewer than 3 corners or an index out of range.
  static Mesh fromPolygons(const PolygonSoup& soup, std::string name = {});

  const std::string& name() const { return m_name; }
  int numVertices() const { return static_cast<int>(m_vertices.rows()); }
  int numFaces() const { return static_cast<int>(m_faces.rows()); }
  int numPolygons() const { return m_numPolygons; }
  const Vertices& vertices() const { return m_vertices; }
  const Faces& faces() const { return m_faces; }
  Eigen::Vector3d vertex(int v) const { return m_vertices.row(v).transpose(); }
  // Source polygon of each triangle (identity for triangle files).
  const std::vector<int>& faceToPolygon() const { return m_faceToPolygon; }

  const Eigen::VectorXd& faceAreas() const { return m_areas; }
  const Vertices& faceNormals() const { return m_normals; }  // unit; zero for degenerate faces
  const Vertices& faceCentroids() const { return m_centroids; }
  double totalArea() const { return m_totalArea; }
  // At least one face and a positive total area: what every pipeline needs to work on.
  bool hasSurface() const { return numFaces() > 0 && m_totalArea > 0.0; }
  Eigen::Vector3d boundsMin() const { return m_min; }
  Eigen::Vector3d boundsMax() const { return m_max; }
  double boundingDiagonal() const { return (m_max - m_min).norm(); }

  // Cached on first use; thread-safe.
  const FaceAdjacency& adjacency() const;
  const std::vector<int>& faceComponents() const;  // component id per face (edge-connected)
  int numComponents() const;
  // Boundary loops as vertex-id cycles (edges used by exactly one face).
  const std::vector<std::vector<int>>& boundaryLoops() const;
  // OpenMesh half-edge view; face handle i == face i. Vertices may be duplicated where needed.
  const TriMesh& openMesh() const;
  // For each OpenMesh vertex, the original vertex id.
  const std::vector<int>& openMeshVertexToOriginal() const;

  // Hash of positions and faces (for descriptor caches).
  std::uint64_t contentHash() const { return m_hash; }

 private:
  struct Lazy;
  std::string m_name;
  Vertices m_vertices;
  Faces m_faces;
  std::vector<int> m_faceToPolygon;
  int m_numPolygons = 0;
  Eigen::VectorXd m_areas;
  Vertices m_normals;
  Vertices m_centroids;
  double m_totalArea = 0.0;
  Eigen::Vector3d m_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d m_max = Eigen::Vector3d::Zero();
  std::uint64_t m_hash = 0;
  std::shared_ptr<Lazy> m_lazy;
};

// Normalisation used by the methods: centre, scale and up axis.
enum class ScaleMode { None, UnitArea, UnitDiagonal };
struct NormalizeOptions {
  bool center = true;                     // move the area-weighted centroid to the origin
  ScaleMode scale = ScaleMode::UnitArea;  // unit total surface area or unit bbox diagonal
  int upAxis = 1;                         // 0 = x, 1 = y, 2 = z: this axis of the input becomes +y
  bool flipUp = false;                    // the up axis points along its negative direction
};
struct NormalizeResult {
  Mesh mesh;
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();  // maps input points to output
};
// Pre: mesh with positive total area (UnitArea) or positive diagonal (UnitDiagonal).
// Throws InvalidInput otherwise.
NormalizeResult normalizeMesh(const Mesh& mesh, const NormalizeOptions& options = {});

// Per face, the largest dihedral angle (between the normals, degrees in [0, 180]) over the edges it
// shares with other faces; 0 for a face without neighbours. A per-face view of the sharp edges
// the angle-bounded fill stops at. Threading: builds the cached adjacency on first use.
std::vector<double> faceMaxDihedralDegrees(const Mesh& mesh);

}  // namespace partscope
