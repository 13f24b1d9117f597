#include "geometry/ray_caster.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "geometry/embree_scene.h"
#include "util/errors.h"

namespace partscope {

struct RayCaster::Impl {
  virtual ~Impl() = default;
  virtual RayHit cast(const Ray& ray) const = 0;
  // Pre: every ray usable(). Default: one ray at a time.
  virtual void castBatch(std::span<const Ray> rays, std::span<RayHit> hits) const {
    for (std::size_t i = 0; i < rays.size(); ++i) hits[i] = cast(rays[i]);
  }
  virtual RayCasterBackend backend() const = 0;
  int faces = 0;
};

namespace {

bool usable(const Ray& ray) {
  return ray.origin.allFinite() && ray.direction.allFinite() && ray.direction.squaredNorm() > 0.0 &&
         std::isfinite(ray.tMin) && !(ray.tMax < ray.tMin);
}

// ---------------------------------------------------------------------------------------------
// Embree back-end.

struct EmbreeImpl final : RayCaster::Impl {
  float skip = 0.0f;  // how far past the ignored face a re-cast starts (see cast())
  // ROBUST: watertight traversal, so a ray through a shared edge or vertex hits one of the faces instead of
  // slipping between them (which would turn an SDF ray into a bogus long one). Costs ~10% against
  // RTC_SCENE_FLAG_NONE on the SDF benchmark (within run-to-run noise).
  embree::TriangleScene scene;

  // A few float ulps of the largest coordinate: enough to step past the ignored face's plane wherever it is in
  // the scene, far below any feature size the SDF resolves.
  explicit EmbreeImpl(const Mesh& mesh) : scene(mesh, RTC_SCENE_FLAG_ROBUST) {
    faces = mesh.numFaces();
    const double extent = std::max(mesh.boundsMax().cwiseAbs().maxCoeff(), mesh.boundsMin().cwiseAbs().maxCoeff());
    skip = static_cast<float>(1e-6 * (extent + mesh.boundingDiagonal()));
  }

  RayHit castOnce(const Ray& ray, float tnear) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh;
    rh.ray.org_x = static_cast<float>(ray.origin.x());
    rh.ray.org_y = static_cast<float>(ray.origin.y());
    rh.ray.org_z = static_cast<float>(ray.origin.z());
    rh.ray.dir_x = static_cast<float>(ray.direction.x());
    rh.ray.dir_y = static_cast<float>(ray.direction.y());
    rh.ray.dir_z = static_cast<float>(ray.direction.z());
    rh.ray.tnear = tnear;
    rh.ray.tfar = std::isfinite(ray.tMax) ? static_cast<float>(ray.tMax) : std::numeric_limits<float>::infinity();
    rh.ray.time = 0.0f;
    rh.ray.mask = 0xffffffffu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene.get(), &context, &rh);
    RayHit out;
    if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
      out.face = static_cast<int>(rh.hit.primID);
      out.distance = static_cast<double>(rh.ray.tfar);
    }
    return out;
  }

  RayHit cast(const Ray& ray) const override {
    if (faces == 0) return {};
    // The origin face is skipped by starting just past it and re-casting past it if it is still
    // hit, rather than with an Embree filter callback: filters need
    // RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION, which slows every traversal. A plane meets a ray at
    // most once, so two casts suffice. The step is `skip`, not one ulp: a ray starting on its
    // face meets it at t ~ 0, and one ulp of 0 is a denormal that Embree flushes to zero.
    // Starting at `skip` saves the first cast that would only find the origin face (~2x on SDF).
    const float t0 = static_cast<float>(std::max(0.0, ray.tMin));
    RayHit hit = castOnce(ray, ray.ignoreFace >= 0 ? std::max(t0, skip) : t0);
    if (hit.face >= 0 && hit.face == ray.ignoreFace) hit = castOnce(ray, static_cast<float>(hit.distance) + skip);
    if (hit.face >= 0 && hit.face == ray.ignoreFace) return {};
    return hit;
  }
  // Batches use rtcIntersect1 per ray (the default castBatch). Measured on armadillo (52K faces,
  // 30 SDF rays per face, 2 threads): packets of 16 (rtcIntersect16, coherent context, the rays of
  // a packet sharing an origin) took 1.23 CPU-s against 0.93 CPU-s for single rays, so packets
  // are not used (8-wide rtcIntersect8: 1.3 CPU-s, also slower): the 120-degree cone spreads its
  // rays too much for packet traversal to share work.
  RayCasterBackend backend() const override { return RayCasterBackend::Embree; }
};

// ---------------------------------------------------------------------------------------------
// Brute-force back-end: Moeller-Trumbore in double precision against every triangle.

struct BruteForceImpl final : RayCaster::Impl {
  std::vector<Eigen::Vector3d> a, e1, e2;

  explicit BruteForceImpl(const Mesh& mesh) {
    faces = mesh.numFaces();
    a.resize(static_cast<std::size_t>(faces));
    e1.resize(a.size());
    e2.resize(a.size());
    for (int f = 0; f < faces; ++f) {
      const Eigen::Vector3d p0 = mesh.vertex(mesh.faces()(f, 0)), p1 = mesh.vertex(mesh.faces()(f, 1)),
                            p2 = mesh.vertex(mesh.faces()(f, 2));
      a[f] = p0;
      e1[f] = p1 - p0;
      e2[f] = p2 - p0;
    }
  }

  RayHit cast(const Ray& ray) const override {
    RayHit best;
    double bestT = ray.tMax;
    const Eigen::Vector3d& d = ray.direction;
    for (int f = 0; f < faces; ++f) {
      if (f == ray.ignoreFace) continue;
      const Eigen::Vector3d p = d.cross(e2[f]);
      const double det = e1[f].dot(p);
      // Relative test: a triangle seen exactly edge-on (or degenerate) is never hit, as in Embree.
      const double scale = e1[f].norm() * e2[f].norm() * d.norm();
      if (!(std::abs(det) > 1e-14 * scale)) continue;
      const double inv = 1.0 / det;
      const Eigen::Vector3d s = ray.origin - a[f];
      const double u = s.dot(p) * inv;
      if (u < 0.0 || u > 1.0) continue;
      const Eigen::Vector3d q = s.cross(e1[f]);
      const double v = d.dot(q) * inv;
      if (v < 0.0 || u + v > 1.0) continue;
      const double t = e2[f].dot(q) * inv;
      if (t < ray.tMin || t > bestT) continue;
      if (t == bestT && best.face >= 0 && f > best.face) continue;  // ties: lowest face id
      bestT = t;
      best.face = f;
      best.distance = t;
    }
    return best;
  }
  RayCasterBackend backend() const override { return RayCasterBackend::BruteForce; }
};

}  // namespace

RayCaster::RayCaster(const Mesh& mesh, const RayCasterOptions& options) {
  switch (options.backend) {
    case RayCasterBackend::Embree:
      m_impl = std::make_unique<EmbreeImpl>(mesh);
      break;
    case RayCasterBackend::BruteForce:
      m_impl = std::make_unique<BruteForceImpl>(mesh);
      break;
    default:
      throw InvalidInput("RayCaster: unknown back-end");
  }
}

RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

void RayCaster::closestHits(std::span<const Ray> rays, std::span<RayHit> hits) const {
  if (rays.size() != hits.size())
    throw InvalidInput("RayCaster::closestHits: " + std::to_string(rays.size()) + " rays but " +
                       std::to_string(hits.size()) + " hit slots");
  const embree::DenormalsOff guard;
  // Unusable rays are answered as misses here so back-ends never see them.
  if (std::all_of(rays.begin(), rays.end(), usable)) {
    m_impl->castBatch(rays, hits);
    return;
  }
  for (std::size_t i = 0; i < rays.size(); ++i) hits[i] = usable(rays[i]) ? m_impl->cast(rays[i]) : RayHit{};
}

RayHit RayCaster::closestHit(const Ray& ray) const {
  const embree::DenormalsOff guard;
  return usable(ray) ? m_impl->cast(ray) : RayHit{};
}

RayCasterBackend RayCaster::backend() const { return m_impl->backend(); }
int RayCaster::numFaces() const { return m_impl->faces; }

}  // namespace partscope
