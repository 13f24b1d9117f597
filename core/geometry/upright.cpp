#include "geometry/upright.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "geometry/geodesics.h"
#include "util/errors.h"

namespace partscope {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Andrew's monotone chain; returns the hull counter-clockwise without repeating the first point.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  p.erase(std::unique(p.begin(), p.end(), [](const auto& a, const auto& b) { return a == b; }), p.end());
  if (p.size() < 3) return p;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

double segmentDistance(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((q - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (q - (a + t * ab)).norm();
}

// Signed distance from q to the boundary of the hull: positive inside; for a point or segment
// hull, minus the distance to it (0 when q lies on it).
double signedMargin(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& q) {
  if (hull.empty()) return -kInf;
  if (hull.size() == 1) return -(q - hull[0]).norm();
  if (hull.size() == 2) return -segmentDistance(q, hull[0], hull[1]);
  double d = kInf;
  bool inside = true;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    d = std::min(d, segmentDistance(q, a, b));
    const Eigen::Vector2d e = b - a, r = q - a;
    if (e.x() * r.y() - e.y() * r.x() < 0) inside = false;
  }
  return inside ? d : -d;
}

void checkUp(const Eigen::Vector3d& up) {
  if (!up.allFinite() || !(up.norm() > 0.0)) throw InvalidInput("upright: the up vector must be finite and non-zero");
}

}  // namespace

Eigen::Vector3d estimateUpAxis(const Mesh& mesh, const Eigen::Vector3d& prior,
                               std::vector<UpAxisCandidate>* candidatesOut) {
  checkUp(prior);
  if (!mesh.hasSurface()) throw InvalidInput("estimateUpAxis: the mesh needs faces with positive area");
  // Area-weighted surface centroid and covariance (triangle centroids as samples: enough for the
  // axes of a shape, and robust to uneven tessellation, unlike vertex PCA).
  const auto& C = mesh.faceCentroids();
  const auto& A = mesh.faceAreas();
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  for (int f = 0; f < mesh.numFaces(); ++f) com += A[f] * C.row(f).transpose();
  com /= mesh.totalArea();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const Eigen::Vector3d d = C.row(f).transpose() - com;
    cov += A[f] * d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);

  std::vector<Eigen::Vector3d> axes;
  for (int k = 0; k < 3; ++k) axes.push_back(Eigen::Vector3d::Unit(k));
  for (int k = 0; k < 3; ++k) axes.push_back(eig.eigenvectors().col(k).normalized());
  std::vector<UpAxisCandidate> cands;
  for (const auto& a : axes)
    for (double sgn : {1.0, -1.0}) cands.push_back({sgn * a, 0.0});

  // Vertices used by faces only (stray vertices do not touch the ground).
  std::vector<char> used(static_cast<std::size_t>(mesh.numVertices()), 0);
  for (int f = 0; f < mesh.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) used[mesh.faces()(f, k)] = 1;
  for (UpAxisCandidate& c : cands) {
    const Eigen::Vector3d up = c.up;
    Eigen::Vector3d u = up.unitOrthogonal(), w = up.cross(u);
    double lo = kInf, hi = -kInf;
    for (int v = 0; v < mesh.numVertices(); ++v)
      if (used[v]) {
        const double h = mesh.vertex(v).dot(up);
        lo = std::min(lo, h);
        hi = std::max(hi, h);
      }
    const double height = hi - lo;
    if (!(height > 0.0)) continue;  // flat along this axis: cannot stand on it, stability 0
    std::vector<Eigen::Vector2d> base;
    for (int v = 0; v < mesh.numVertices(); ++v)
      if (used[v] && mesh.vertex(v).dot(up) - lo <= 0.02 * height)
        base.emplace_back(mesh.vertex(v).dot(u), mesh.vertex(v).dot(w));
    const std::vector<Eigen::Vector2d> hull = convexHull(std::move(base));
    c.stability = signedMargin(hull, Eigen::Vector2d(com.dot(u), com.dot(w))) / height;
  }
  const Eigen::Vector3d p = prior.normalized();
  std::size_t best = 0, nearest = 0;
  for (std::size_t i = 1; i < cands.size(); ++i) {
    if (cands[i].stability > cands[best].stability) best = i;
    if (cands[i].up.dot(p) > cands[nearest].up.dot(p)) nearest = i;
  }
  if (candidatesOut) *candidatesOut = cands;
  const double sb = cands[best].stability, sn = cands[nearest].stability;
  if (sn >= sb - 0.1 * std::abs(sb)) return cands[nearest].up;
  return cands[best].up;
}

UprightResult computeUpright(const Mesh& mesh, const UprightOptions& options, const RunControl& control) {
  checkUp(options.up);
  if (!(options.baseFraction >= 0.0) || !(options.baseFraction < 1.0))
    throw InvalidInput("upright: baseFraction must be in [0, 1), got " + std::to_string(options.baseFraction));
  const int m = mesh.numFaces();
  if (m < 1) throw InvalidInput("upright: the mesh has no faces");
  control.throwIfCancelled();

  UprightResult r;
  r.up = options.estimateUp ? estimateUpAxis(mesh, options.up) : options.up.normalized();
  const auto& C = mesh.faceCentroids();
  const auto& N = mesh.faceNormals();
  const auto& F = mesh.faces();

  // Heights from the lowest vertex used by a face.
  double lo = kInf, hi = -kInf;
  for (int f = 0; f < m; ++f)
    for (int k = 0; k < 3; ++k) {
      const double h = mesh.vertex(F(f, k)).dot(r.up);
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
  const double range = hi - lo;
  Eigen::VectorXd ch(m);
  for (int f = 0; f < m; ++f) ch[f] = C.row(f).dot(r.up) - lo;
  r.height = range > 0.0 ? Eigen::VectorXd(ch / range) : Eigen::VectorXd::Zero(m);

  r.normalAngle.resize(m);
  for (int f = 0; f < m; ++f) {
    const Eigen::Vector3d n = N.row(f).transpose();
    r.normalAngle[f] = n.squaredNorm() > 0.5 ? std::acos(std::clamp(n.dot(r.up), -1.0, 1.0))
                                             : std::numeric_limits<double>::quiet_NaN();
  }

  // Base faces; when the fraction admits none (baseFraction 0), the lowest centroids.
  auto baseOf = [&](const std::vector<int>& faces, double minHeight) {
    std::vector<int> out;
    double lowest = kInf;
    for (int f : faces) lowest = std::min(lowest, ch[f]);
    for (int f : faces)
      if (ch[f] - minHeight <= options.baseFraction * range || ch[f] <= lowest + 1e-12 * (range + 1.0))
        out.push_back(f);
    return out;
  };
  std::vector<int> all(static_cast<std::size_t>(m));
  std::iota(all.begin(), all.end(), 0);
  r.baseFaces = baseOf(all, 0.0);

  // Geodesic distance from the base, continued into components without a base face.
  const std::vector<int>& comp = mesh.faceComponents();
  const int nc = mesh.numComponents();
  std::vector<std::vector<int>> members(static_cast<std::size_t>(nc));
  for (int f = 0; f < m; ++f) members[comp[f]].push_back(f);
  std::vector<char> hasBase(static_cast<std::size_t>(nc), 0);
  for (int f : r.baseFaces) hasBase[comp[f]] = 1;
  Eigen::VectorXd dist = faceGeodesicDistances(mesh, r.baseFaces, control);
  // Components without a base, from the lowest up: the (at most kEntry) lowest faces of the
  // component start at min over reached faces g of dist(g) + |c_f - c_g|. A component only
  // reaches its own faces, so one Dijkstra per component suffices. Cost O(kEntry x reached) per
  // component: bounded by the cap even for meshes made of thousands of small parts.
  constexpr std::size_t kEntry = 16;
  std::vector<int> order;
  for (int c = 0; c < nc; ++c)
    if (!hasBase[c]) order.push_back(c);
  std::vector<double> compLow(static_cast<std::size_t>(nc), kInf);
  for (int f = 0; f < m; ++f) compLow[comp[f]] = std::min(compLow[comp[f]], ch[f]);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return compLow[a] < compLow[b]; });
  std::vector<int> reached;
  for (int f = 0; f < m; ++f)
    if (std::isfinite(dist[f])) reached.push_back(f);
  for (int c : order) {
    control.throwIfCancelled();
    std::vector<int> low = baseOf(members[c], compLow[c]);
    std::stable_sort(low.begin(), low.end(), [&](int a, int b) { return ch[a] < ch[b]; });
    if (low.size() > kEntry) low.resize(kEntry);
    std::vector<double> off;
    for (int f : low) {
      double best = kInf;
      for (int g : reached) best = std::min(best, dist[g] + (C.row(f) - C.row(g)).norm());
      off.push_back(std::isfinite(best) ? best : 0.0);  // reached is never empty: the base exists
    }
    const Eigen::VectorXd dc = faceGeodesicDistancesWithOffsets(mesh, low, off, control);
    for (int f : members[c]) {
      dist[f] = dc[f];
      reached.push_back(f);
    }
  }
  double maxd = 0.0;
  for (int f = 0; f < m; ++f)
    if (std::isfinite(dist[f])) maxd = std::max(maxd, dist[f]);
  r.rawMaxBaseDistance = maxd;
  r.baseDistance = maxd > 0.0 ? Eigen::VectorXd(dist / maxd) : Eigen::VectorXd::Zero(m);
  return r;
}

}  // namespace partscope
