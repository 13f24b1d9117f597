#include "geometry/closest_point.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "geometry/embree_scene.h"
#include "util/errors.h"

namespace partscope {

namespace {

Eigen::Vector3d closestOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (!(len2 > 0.0)) return a;
  return a + std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) * ab;
}

}  // namespace

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a;
  // A triangle whose area is (almost) nothing has no interior to project into: the nearest of its three edges.
  // The relative threshold keeps the barycentric denominators below well away from zero.
  if (!(ab.cross(ac).squaredNorm() > 1e-24 * ab.squaredNorm() * ac.squaredNorm())) {
    Eigen::Vector3d best = closestOnSegment(p, a, b);
    for (const Eigen::Vector3d& q : {closestOnSegment(p, b, c), closestOnSegment(p, c, a)})
      if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
    return best;
  }
  // Ericson's Voronoi-region walk: vertex regions, then edge regions, then the face.
  const Eigen::Vector3d ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

struct ClosestPointFinder::Impl {
  explicit Impl(const Mesh& mesh) : vertices(mesh.vertices()), faces(mesh.faces()) {}
  virtual ~Impl() = default;
  virtual SurfacePoint closest(const Eigen::Vector3d& p, double maxDistance) const = 0;
  virtual ClosestPointBackend backend() const = 0;

  // Offers face f as the answer: kept when nearer than the best so far (ties: the lower face id).
  bool offer(const Eigen::Vector3d& p, int f, SurfacePoint& best) const {
    const Eigen::Vector3d q =
        closestPointOnTriangle(p, vertices.row(faces(f, 0)).transpose(), vertices.row(faces(f, 1)).transpose(),
                               vertices.row(faces(f, 2)).transpose());
    const double d = (q - p).norm();
    if (d < best.distance || (d == best.distance && (best.face < 0 || f < best.face))) {
      best = {q, d, f};
      return true;
    }
    return false;
  }

  Mesh::Vertices vertices;
  Mesh::Faces faces;
};

namespace {

struct BruteForceImpl final : ClosestPointFinder::Impl {
  using Impl::Impl;
  SurfacePoint closest(const Eigen::Vector3d& p, double maxDistance) const override {
    SurfacePoint best;
    best.distance = maxDistance;
    for (int f = 0; f < static_cast<int>(faces.rows()); ++f) offer(p, f, best);
    if (!best.found()) return {};
    return best;
  }
  ClosestPointBackend backend() const override { return ClosestPointBackend::BruteForce; }
};

struct EmbreeImpl final : ClosestPointFinder::Impl {
  explicit EmbreeImpl(const Mesh& mesh) : Impl(mesh), scene(mesh, RTC_SCENE_FLAG_NONE) {
    // Embree's BVH bounds are floats rounded from our doubles; the query radius is widened by this much so a face
    // whose float box sits a rounding error beyond the current best is still visited.
    const double extent = std::max(mesh.boundsMax().cwiseAbs().maxCoeff(), mesh.boundsMin().cwiseAbs().maxCoeff());
    slack = 1e-6 * (extent + mesh.boundingDiagonal());
  }

  struct Query {
    const EmbreeImpl* self;
    Eigen::Vector3d p;
    SurfacePoint best;
  };

  // Called by rtcPointQuery for each face whose bounds meet the query sphere: shrinks the sphere to the best
  // distance so far (returning true tells Embree it shrank).
  static bool visit(RTCPointQueryFunctionArguments* args) {
    auto* q = static_cast<Query*>(args->userPtr);
    if (!q->self->offer(q->p, static_cast<int>(args->primID), q->best)) return false;
    args->query->radius = static_cast<float>(q->best.distance + q->self->slack);
    return true;
  }

  SurfacePoint closest(const Eigen::Vector3d& p, double maxDistance) const override {
    if (faces.rows() == 0) return {};
    Query q{this, p, {}};
    q.best.distance = maxDistance;
    RTCPointQuery query;
    query.x = static_cast<float>(p.x());
    query.y = static_cast<float>(p.y());
    query.z = static_cast<float>(p.z());
    query.time = 0.0f;
    query.radius =
        std::isfinite(maxDistance) ? static_cast<float>(maxDistance + slack) : std::numeric_limits<float>::infinity();
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    rtcPointQuery(scene.get(), &query, &context, &EmbreeImpl::visit, &q);
    if (!q.best.found()) return {};
    return q.best;
  }
  ClosestPointBackend backend() const override { return ClosestPointBackend::Embree; }

  embree::TriangleScene scene;
  double slack = 0.0;
};

}  // namespace

ClosestPointFinder::ClosestPointFinder(const Mesh& mesh, ClosestPointBackend backend) {
  switch (backend) {
    case ClosestPointBackend::Embree:
      m_impl = std::make_unique<EmbreeImpl>(mesh);
      break;
    case ClosestPointBackend::BruteForce:
      m_impl = std::make_unique<BruteForceImpl>(mesh);
      break;
    default:
      throw InvalidInput("ClosestPointFinder: unknown back-end");
  }
}

ClosestPointFinder::~ClosestPointFinder() = default;
ClosestPointFinder::ClosestPointFinder(ClosestPointFinder&&) noexcept = default;
ClosestPointFinder& ClosestPointFinder::operator=(ClosestPointFinder&&) noexcept = default;

SurfacePoint ClosestPointFinder::closest(const Eigen::Vector3d& p, double maxDistance) const {
  if (!p.allFinite() || std::isnan(maxDistance) || maxDistance < 0.0) return {};
  const embree::DenormalsOff guard;
  return m_impl->closest(p, maxDistance);
}

ClosestPointBackend ClosestPointFinder::backend() const { return m_impl->backend(); }
int ClosestPointFinder::numFaces() const { return static_cast<int>(m_impl->faces.rows()); }

}  // namespace partscope
