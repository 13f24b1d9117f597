#pragma once
// Closest points on a triangle mesh: for a query point, the nearest point of the surface, its face and distance.
// The acceleration structure (an Embree 3 BVH queried with rtcPointQuery) is built once in the constructor and
// reused by any number of queries from any number of threads (the XSolver pattern of STYLE.md). A brute-force
// back-end with the same interface lets tests check the fast path against an obviously correct one.
#include <Eigen/Core>
#include <limits>
#include <memory>

#include "mesh/mesh.h"

namespace partscope {

enum class ClosestPointBackend {
  Embree,      // Embree 3 BVH (float bounds), distances computed in double on the mesh's own vertices (default)
  BruteForce,  // every triangle, double precision; O(faces) per query, for tests
};

struct SurfacePoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();            // the closest point of the surface
  double distance = std::numeric_limits<double>::infinity();  // to the query, mesh units; inf = none found
  int face = -1;                                              // face the point lies on; -1 = none found
  bool found() const { return face >= 0; }
};

class ClosestPointFinder {
 public:
  // Builds the acceleration structure over a copy of the geometry (Embree keeps float vertices, this class doubles), so
  // `mesh` may be destroyed afterwards. Degenerate faces (zero area) are points or segments and are found as such.
  // Throws SolverError when Embree fails. Threading: the constructor may run on any thread.
  explicit ClosestPointFinder(const Mesh& mesh, ClosestPointBackend backend = ClosestPointBackend::Embree);
  ~ClosestPointFinder();
  ClosestPointFinder(ClosestPointFinder&&) noexcept;
  ClosestPointFinder& operator=(ClosestPointFinder&&) noexcept;
  ClosestPointFinder(const ClosestPointFinder&) = delete;
  ClosestPointFinder& operator=(const ClosestPointFinder&) = delete;

  // The closest point of the surface within maxDistance of p (inclusive); not found when no face is that near,
  // the mesh has no faces, or p is not finite. Ties between faces at one distance: the lowest face id.
  // Threading: const and thread-safe.
  SurfacePoint closest(const Eigen::Vector3d& p, double maxDistance = std::numeric_limits<double>::infinity()) const;

  ClosestPointBackend backend() const;
  int numFaces() const;

  struct Impl;  // back-end interface (closest_point.cpp)

 private:
  std::unique_ptr<Impl> m_impl;
};

// The point of triangle (a, b, c) nearest p [Ericson, Real-Time Collision Detection, 5.1.5], with a degenerate
// triangle treated as the segment or point it is. Threading: pure.
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c);

}  // namespace partscope
