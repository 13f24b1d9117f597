#pragma once
// Geodesic distances on a mesh. Policy: distances are computed on the graph of face centroids
// (dual graph, edge weight = centroid-to-shared-edge-midpoint-to-centroid length) with Dijkstra:
// robust on non-manifold, open and degenerate meshes. Faces unreachable from every source (other
// connected components) get +infinity, never 0.
//
// Accuracy: a graph distance is never shorter than the straight line between the centroids, and
// on a regular triangulation it is longer by a bounded factor (the paths zig-zag through edge
// midpoints): between 2/sqrt(3) and 4/3 on equilateral triangles (the honeycomb lattice), up to
// ~1.76 (measured) on a grid of right triangles along the direction crossing the diagonals. The
// heat method below is smoother and far less biased on good meshes; Dijkstra is the robust one.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

// Distances from a set of source faces (multi-source) to every face. Throws InvalidInput for a
// source id out of range, Cancelled. No sources: every distance is +inf.
// Threading: serial; safe to call concurrently on a const mesh.
Eigen::VectorXd faceGeodesicDistances(const Mesh& mesh, const std::vector<int>& sourceFaces,
                                      const RunControl& control = {});

// The same with a start distance per source (sourceOffsets[i] >= 0 for sourceFaces[i]): the
// distance of a face is min_i (offset_i + graph distance to source i). A separate name, because
// an overload would make the common call faceGeodesicDistances(mesh, sources, {}) ambiguous. Used to continue a field
// into components that have no source of their own (upright.h). Throws InvalidInput for a size
// mismatch, a negative or non-finite offset, a source out of range; Cancelled.
Eigen::VectorXd faceGeodesicDistancesWithOffsets(const Mesh& mesh, const std::vector<int>& sourceFaces,
                                                 const std::vector<double>& sourceOffsets,
                                                 const RunControl& control = {});

// Per-entry weights of the dual graph used above, aligned with mesh.adjacency().neighbours:
// |c_f - m| + |m - c_g| with m the midpoint of the shared edge (|c_f - c_g| if no shared edge
// can be identified). Threading: pure function of the mesh.
std::vector<double> dualGraphWeights(const Mesh& mesh);

// Distances along mesh edges (Dijkstra on the vertex graph, edge weight = length) from a set of
// source vertices to every vertex. Vertices unreachable (other components, unused vertices) get
// +inf. nearestSource, if given, receives per vertex the index (into sourceVertices) of the source
// it is nearest to, or -1 when unreachable. Throws InvalidInput for a source out of range,
// Cancelled. Threading: as above.
Eigen::VectorXd vertexGeodesicDistances(const Mesh& mesh, const std::vector<int>& sourceVertices,
                                        const RunControl& control = {}, std::vector<int>* nearestSource = nullptr);

struct HeatGeodesicOptions {
  double timeFactor = 1.0;      // t = timeFactor * h^2, h the mean edge length; > 0 (Crane: 1)
  double mollifyFactor = 1e-5;  // intrinsic mollification delta = factor * h; >= 0 (Sharp & Crane 2020)
};

// The heat method for geodesic distance [Crane, Weischedel, Wardetzky 2013] on vertices, with
// the cotan Laplacian built from intrinsically mollified edge lengths [Sharp & Crane 2020] so
// that near-degenerate and degenerate triangles cannot produce infinite or negative cotans.
// Both sparse systems ((M + tL) u = delta, L phi = div X) are factorised once (SimplicialLDLT)
// in the constructor; each query costs two back-substitutions. Boundary condition: Neumann.
// Per connected component, distances are shifted so the nearest source is at 0; components
// without a source and unused vertices get +inf.
class HeatGeodesicSolver {
 public:
  // Pre: mesh with at least one face. Throws InvalidInput (no faces, bad options), SolverError
  // (factorisation failed), Cancelled. Threading: the solver is immutable after construction;
  // distances() may be called concurrently.
  explicit HeatGeodesicSolver(const Mesh& mesh, const HeatGeodesicOptions& options = {},
                              const RunControl& control = {});
  ~HeatGeodesicSolver();
  HeatGeodesicSolver(HeatGeodesicSolver&&) noexcept;
  HeatGeodesicSolver& operator=(HeatGeodesicSolver&&) noexcept;

  // Distances from the source vertices to every vertex. Throws InvalidInput for a source out of
  // range.
  Eigen::VectorXd distances(const std::vector<int>& sourceVertices) const;

  int numVertices() const;
  double timeStep() const;  // the t used, in mesh units squared

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace partscope
