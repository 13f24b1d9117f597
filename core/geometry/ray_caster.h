#pragma once
// Closest-hit ray queries against one triangle mesh. The acceleration structure (an Embree 3 BVH)
// is built once per mesh in the constructor and reused for any number of queries, from any number
// of threads (the XSolver pattern of STYLE.md). A brute-force back-end with the same interface
// exists so tests can check the fast path against an obviously correct one.
#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <memory>
#include <span>

#include "mesh/mesh.h"

namespace partscope {

enum class RayCasterBackend {
  Embree,      // Embree 3 BVH, single-precision traversal, ~O(log faces) per ray (the default)
  BruteForce,  // every ray against every triangle in double precision; O(rays x faces), for tests
};

struct RayCasterOptions {
  RayCasterBackend backend = RayCasterBackend::Embree;  // see RayCasterBackend
};

// One query. Hits are accepted for t in [tMin, tMax] along origin + t * direction.
struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();       // mesh units
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();   // unit length (distances are then lengths)
  double tMin = 0.0;                                      // >= 0: skips hits closer than this
  double tMax = std::numeric_limits<double>::infinity();  // > tMin
  int ignoreFace = -1;  // hits on this face are skipped (the face a ray starts on); -1 = none. Embree:
                        // also skips hits closer than 1e-6 x the scene's size (the step past it)
};

struct RayHit {
  double distance = std::numeric_limits<double>::infinity();  // t of the closest hit; inf = miss
  int face = -1;                                              // face id of the hit; -1 = miss
  bool hit() const { return face >= 0; }
};

class RayCaster {
 public:
  // Builds the acceleration structure for `mesh` (Embree: 0.08 s for armadillo, 52K faces). It keeps
  // its own copy of the geometry, so `mesh` may be destroyed afterwards. Degenerate triangles are
  // kept (they are never hit). Throws SolverError when Embree fails (device or build error).
  // Threading: the constructor may run on any thread.
  explicit RayCaster(const Mesh& mesh, const RayCasterOptions& options = {});
  ~RayCaster();
  RayCaster(RayCaster&&) noexcept;
  RayCaster& operator=(RayCaster&&) noexcept;
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // Closest hit of each ray: hits[i] answers rays[i]. Runs on the calling thread (callers
  // parallelise over their own work items, e.g. faces). A ray with a zero or non-finite direction
  // or origin reports a miss.
  // Pre: hits.size() == rays.size(). Throws InvalidInput otherwise.
  // Threading: const and thread-safe; any number of threads may query one caster concurrently.
  void closestHits(std::span<const Ray> rays, std::span<RayHit> hits) const;
  RayHit closestHit(const Ray& ray) const;

  RayCasterBackend backend() const;
  int numFaces() const;

  struct Impl;  // back-end interface (ray_caster.cpp)

 private:
  std::unique_ptr<Impl> m_impl;
};

}  // namespace partscope
