#include "geometry/mirror.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <limits>

#include "geometry/closest_point.h"
#include "geometry/coalign.h"
#include "mesh/point_labels.h"
#include "util/errors.h"

namespace partscope {

namespace {

// Per sample, the distance from its mirror image to the surface, `reach` when nothing is that near.
std::vector<double> reflectedDistances(const Mesh::Vertices& samples, const ClosestPointFinder& finder,
                                       const MirrorPlane& plane, double reach) {
  std::vector<double> distance(static_cast<std::size_t>(samples.rows()));
  tbb::parallel_for(0, static_cast<int>(samples.rows()), [&](int i) {
    const SurfacePoint q = finder.closest(plane.reflect(samples.row(i).transpose()), reach);
    distance[static_cast<std::size_t>(i)] = q.found() ? q.distance : reach;
  });
  return distance;
}

double meanOf(const std::vector<double>& v) {
  double sum = 0.0;  // in index order: the same for any thread count
  for (double x : v) sum += x;
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

// The refinement of MirrorPlaneOptions::refine: ICP for a mirror image. The map x -> Q x + t starts as the
// reflection about the plane; each round matches every sample's image to the closest point of the surface and
// refits Q (orthogonal with determinant -1: a reflection, possibly turned) and t to the matches by orthogonal
// Procrustes. At the end the map is projected onto the nearest pure reflection: the normal is the eigenvector of
// (Q + Q^T) / 2 with the smallest eigenvalue (-1 for a reflection), the offset the mean of n . (x + Q x + t) / 2
// (the midpoint of a point and its mirror image lies on the plane). Fitting a pure reflection in every round
// instead (normal along the principal direction of the sample-to-match vectors) drifted away from the plane from
// a start 20 degrees off in the unit test; the free map follows the matches as rigid ICP does. Stops when the map
// moves less than `tolerance` (mesh units, at the diagonal's scale) or after `iterations` rounds.
MirrorPlane refinePlane(const Mesh::Vertices& samples, const ClosestPointFinder& finder, const MirrorPlane& start,
                        double reach, int iterations, double tolerance, double diagonal) {
  const int n = static_cast<int>(samples.rows());
  Eigen::Matrix3d Q = Eigen::Matrix3d::Identity() - 2.0 * start.normal * start.normal.transpose();
  Eigen::Vector3d t = 2.0 * start.offset * start.normal;
  std::vector<Eigen::Vector3d> x(static_cast<std::size_t>(n)), y(x.size());
  for (int i = 0; i < n; ++i) x[static_cast<std::size_t>(i)] = samples.row(i).transpose();
  std::vector<char> hit(x.size());
  for (int it = 0; it < iterations; ++it) {
    tbb::parallel_for(0, n, [&](int i) {
      const auto k = static_cast<std::size_t>(i);
      const SurfacePoint q = finder.closest(Q * x[k] + t, reach);
      hit[k] = q.found();
      y[k] = q.point;
    });
    const OrthogonalFit fit = fitOrthogonal(x, y, hit, -1.0);  // a reflection, possibly turned
    if (fit.used < 10) break;
    const double moved = (fit.rotation - Q).norm() * diagonal + (fit.shift - t).norm();
    Q = fit.rotation;
    t = fit.shift;
    if (moved < tolerance) break;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (Q + Q.transpose()));
  MirrorPlane plane;
  plane.normal = es.eigenvectors().col(0).normalized();
  if (plane.normal.dot(start.normal) < 0.0) plane.normal = -plane.normal;
  double d = 0.0;
  for (const Eigen::Vector3d& p : x) d += plane.normal.dot(0.5 * (p + Q * p + t));
  plane.offset = n > 0 ? d / n : start.offset;
  return plane;
}

double checkedDiagonal(const Mesh& mesh, const char* what) {
  if (mesh.numFaces() == 0) throw InvalidInput(std::string(what) + ": the mesh has no faces");
  const double diagonal = mesh.boundingDiagonal();
  if (!(diagonal > 0.0) || !std::isfinite(diagonal)) throw InvalidInput(std::string(what) + ": the mesh has no extent");
  return diagonal;
}

void checkPlane(const MirrorPlane& plane, const char* what) {
  if (!(std::abs(plane.normal.norm() - 1.0) < 1e-6) || !std::isfinite(plane.offset))
    throw InvalidInput(std::string(what) + ": the plane's normal must be a unit vector");
}

// options.samples points by area (sampleSurface). Throws InvalidInput (a count out of range, no area).
Mesh::Vertices surfaceSamples(const Mesh& mesh, const MirrorPlaneOptions& options) {
  if (options.samples < 100 || options.samples > 100000)
    throw InvalidInput("mirror plane: the sample count must be in [100, 100000], not " +
                       std::to_string(options.samples));
  return sampleSurfaceByArea(mesh, options.samples, options.seed).points;
}

// MirrorPlaneResult's scores of `plane` on the samples (reach 5% of the diagonal, matched within 1%).
MirrorPlaneResult scored(const Mesh::Vertices& samples, const ClosestPointFinder& finder, const MirrorPlane& plane,
                         double diagonal) {
  MirrorPlaneResult result;
  result.plane = plane;
  const std::vector<double> distance = reflectedDistances(samples, finder, plane, 0.05 * diagonal);
  result.meanDistance = meanOf(distance) / diagonal;
  int near = 0;
  for (double d : distance) near += d <= 0.01 * diagonal;
  result.matchedShare = static_cast<double>(near) / static_cast<double>(std::max<Eigen::Index>(1, samples.rows()));
  return result;
}

bool isLower(char c) { return std::islower(static_cast<unsigned char>(c)) != 0; }
bool isUpper(char c) { return std::isupper(static_cast<unsigned char>(c)) != 0; }
bool isLetter(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }
bool isSeparator(char c) { return c == '.' || c == '_' || c == '-' || c == ' '; }
char swapSideLetter(char c) {
  switch (c) {
    case 'l':
      return 'r';
    case 'r':
      return 'l';
    case 'L':
      return 'R';
    case 'R':
      return 'L';
    default:
      return 0;
  }
}

}  // namespace

MirrorPlaneResult findMirrorPlane(const Mesh& mesh, const MirrorPlaneOptions& options, const RunControl& control) {
  const double diagonal = checkedDiagonal(mesh, "mirror plane");
  // Not shapeNormalisation's centre, which also needs a spread: a single triangle has a plane.
  const Eigen::Vector3d centre = areaCentroid(mesh, "mirror plane");
  const Mesh::Vertices samples = surfaceSamples(mesh, options);
  const ClosestPointFinder finder(mesh);
  control.throwIfCancelled();

  // Starting normals. Automatic: the coordinate axes (modelled data is mostly symmetric about a coordinate plane,
  // though not always through the file's origin), the principal axes, and the six directions halfway between two
  // principal axes (where two variances are close, the principal axes of that pair are arbitrary).
  std::vector<MirrorPlane> starts;  // through the centroid, but for Given
  const auto add = [&](const Eigen::Vector3d& v) {
    const Eigen::Vector3d n = v.normalized();
    for (const MirrorPlane& m : starts)
      if (std::abs(n.dot(m.normal)) > std::cos(1e-3)) return;  // the same plane
    starts.push_back(MirrorPlane{n, n.dot(centre)});
  };
  switch (options.start) {
    case MirrorPlaneStart::Given:
      checkPlane(options.given, "mirror plane");
      starts.push_back(options.given);
      break;
    case MirrorPlaneStart::X:
      add(Eigen::Vector3d::UnitX());
      break;
    case MirrorPlaneStart::Y:
      add(Eigen::Vector3d::UnitY());
      break;
    case MirrorPlaneStart::Z:
      add(Eigen::Vector3d::UnitZ());
      break;
    case MirrorPlaneStart::Automatic: {
      for (int k = 0; k < 3; ++k) add(Eigen::Vector3d::Unit(k));
      const Eigen::Matrix3d E = principalAxes(samples.rowwise() - centre.transpose());
      for (int k = 0; k < 3; ++k) add(E.col(k));
      for (int a = 0; a < 3; ++a)
        for (int b = a + 1; b < 3; ++b) {
          add(E.col(a) + E.col(b));
          add(E.col(a) - E.col(b));
        }
      break;
    }
    default:
      throw InvalidInput("mirror plane: unknown start");
  }

  // Each start refined briefly on a few samples and scored; the best refined on all of them. A plane is better when
  // more of the surface mirrors onto the surface (MirrorPlaneResult::matchedShare: the area mirror painting and
  // mirrorLabels can use), and at equal shares when its mean distance is smaller. A refinement is kept only when it
  // is better than where it started: ICP minimises the squared distances of the matches within its reach, which on
  // a shape that is only partly symmetric (the example glasses 46, one temple folded) can turn the plane away from
  // the part that is symmetric (from the x plane, 60.4% mirroring, to 32.0%).
  const auto better = [](const MirrorPlaneResult& a, const MirrorPlaneResult& b) {
    return a.matchedShare > b.matchedShare || (a.matchedShare == b.matchedShare && a.meanDistance < b.meanDistance);
  };
  const Mesh::Vertices few = samples.topRows(std::min<Eigen::Index>(500, samples.rows()));
  MirrorPlaneResult best;
  best.matchedShare = -1.0;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    control.checkpoint(k, starts.size() + 1, "mirror plane");
    const MirrorPlane& start = starts[k];
    MirrorPlaneResult candidate = scored(few, finder, start, diagonal);
    if (options.refine) {
      const MirrorPlaneResult refined =
          scored(few, finder, refinePlane(few, finder, start, 0.1 * diagonal, 20, 1e-5 * diagonal, diagonal), diagonal);
      if (better(refined, candidate)) candidate = refined;
    }
    if (better(candidate, best)) best = candidate;
  }
  control.throwIfCancelled();
  best = scored(samples, finder, best.plane, diagonal);
  if (options.refine) {
    MirrorPlane plane = refinePlane(samples, finder, best.plane, 0.05 * diagonal, 30, 1e-8 * diagonal, diagonal);
    plane = refinePlane(samples, finder, plane, 0.02 * diagonal, 30, 1e-9 * diagonal, diagonal);
    const MirrorPlaneResult refined = scored(samples, finder, plane, diagonal);
    if (better(refined, best)) best = refined;
  }
  // One sign for a plane however it was found: the normal's largest component positive (the scores do not change).
  Eigen::Index largest = 0;
  best.plane.normal.cwiseAbs().maxCoeff(&largest);
  if (best.plane.normal[largest] < 0.0) best.plane.normal = -best.plane.normal, best.plane.offset = -best.plane.offset;
  control.checkpoint(1, 1, "mirror plane");
  return best;
}

MirrorPlaneResult evaluateMirrorPlane(const Mesh& mesh, const MirrorPlane& plane, const MirrorPlaneOptions& options) {
  const double diagonal = checkedDiagonal(mesh, "mirror plane");
  checkPlane(plane, "mirror plane");
  const Mesh::Vertices samples = surfaceSamples(mesh, options);
  return scored(samples, ClosestPointFinder(mesh), plane, diagonal);
}

MirrorPlane bisectingPlane(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  if (!(d.norm() > 0.0) || !d.allFinite())
    throw InvalidInput("mirror plane: the two points must differ (pick two faces, one on each side)");
  const Eigen::Vector3d n = d.normalized();
  return MirrorPlane{n, n.dot(0.5 * (a + b))};
}

std::vector<int> mirrorFaceMap(const Mesh& mesh, const MirrorPlane& plane, double maxDistance,
                               const RunControl& control) {
  const double diagonal = checkedDiagonal(mesh, "mirror faces");
  if (!(maxDistance > 0.0 && maxDistance <= 1.0))
    throw InvalidInput("mirror faces: the largest distance must be in (0, 1] of the diagonal");
  checkPlane(plane, "mirror faces");
  const ClosestPointFinder finder(mesh);
  const int n = mesh.numFaces();
  std::vector<int> out(static_cast<std::size_t>(n), -1);
  std::atomic<bool> cancelled{false};
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 1024), [&](const tbb::blocked_range<int>& range) {
    if (cancelled.load(std::memory_order_relaxed) || control.cancelled()) {
      cancelled = true;
      return;
    }
    for (int f = range.begin(); f != range.end(); ++f) {
      const SurfacePoint q =
          finder.closest(plane.reflect(mesh.faceCentroids().row(f).transpose()), maxDistance * diagonal);
      out[static_cast<std::size_t>(f)] = q.face;
    }
  });
  control.throwIfCancelled();
  return out;
}

std::vector<Eigen::Vector3d> planeBoxSection(const MirrorPlane& plane, const Eigen::Vector3d& lo,
                                             const Eigen::Vector3d& hi) {
  const auto corner = [&](int i) {
    return Eigen::Vector3d(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  };
  std::vector<Eigen::Vector3d> section;
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4}) {
      if (i & bit) continue;  // each edge once: from the corner without the bit to the one with it
      const Eigen::Vector3d p = corner(i), q = corner(i | bit);
      const double sp = plane.side(p), sq = plane.side(q);
      if ((sp < 0.0) == (sq < 0.0) || sp == sq) continue;
      section.push_back(p + (sp / (sp - sq)) * (q - p));
    }
  if (section.size() < 3) return {};
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : section) c += p;
  c /= static_cast<double>(section.size());
  const Eigen::Vector3d& n = plane.normal;
  const Eigen::Vector3d helper = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = n.cross(helper).normalized(), v = n.cross(u);
  std::sort(section.begin(), section.end(), [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::atan2((a - c).dot(v), (a - c).dot(u)) < std::atan2((b - c).dot(v), (b - c).dot(u));
  });
  return section;
}

std::string mirroredLabelName(const std::string& name) {
  static const std::pair<std::string, std::string> kWords[] = {{"left", "right"}, {"right", "left"}};
  const std::size_t n = name.size();
  std::string out;
  bool swapped = false;
  for (std::size_t i = 0; i < n;) {
    bool matched = false;
    for (const auto& [from, to] : kWords) {
      const std::size_t len = from.size();
      if (i + len > n) continue;
      bool same = true;
      for (std::size_t k = 0; k < len && same; ++k)
        same = std::tolower(static_cast<unsigned char>(name[i + k])) == from[k];
      if (!same) continue;
      const bool starts = i == 0 || !isLetter(name[i - 1]) || (isUpper(name[i]) && isLower(name[i - 1]));
      const bool ends = i + len == n || !isLower(name[i + len]);
      if (!starts || !ends) continue;
      bool allUpper = true;
      for (std::size_t k = 0; k < len; ++k) allUpper = allUpper && isUpper(name[i + k]);
      std::string word = to;
      if (allUpper)
        for (char& c : word) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      else if (isUpper(name[i]))
        word[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(word[0])));
      out += word;
      i += len;
      matched = swapped = true;
      break;
    }
    if (!matched) out += name[i++];
  }
  if (swapped) return out;
  // One-letter sides, set off by a separator at the start or the end.
  out = name;
  if (n >= 2 && swapSideLetter(name[0]) && isSeparator(name[1])) out[0] = swapSideLetter(name[0]);
  if (n >= 2 && swapSideLetter(name[n - 1]) && isSeparator(name[n - 2])) out[n - 1] = swapSideLetter(name[n - 1]);
  return out;
}

int mirroredLabel(Labeling& labels, int label) {
  if (label < 0 || label >= labels.numLabels()) return label;
  const std::string name = labels.names[static_cast<std::size_t>(label)];
  const std::string other = mirroredLabelName(name);
  return other == name ? label : labels.labelId(other);
}

Labeling mirrorLabels(const Mesh& mesh, const Labeling& labels, const MirrorLabelOptions& options,
                      MirrorLabelReport* report, const RunControl& control) {
  checkedDiagonal(mesh, "mirror labels");
  validateLabeling(labels, mesh);
  if (options.from != MirrorSource::Automatic && options.from != MirrorSource::Positive &&
      options.from != MirrorSource::Negative)
    throw InvalidInput("mirror labels: unknown side");
  const std::vector<int> mirror = mirrorFaceMap(mesh, options.plane, options.maxDistance, control);
  const int n = mesh.numFaces();
  const Eigen::VectorXd& area = mesh.faceAreas();
  std::vector<double> side(static_cast<std::size_t>(n));
  double positive = 0.0, negative = 0.0;  // labelled area on each side
  for (int f = 0; f < n; ++f) {
    const double s = options.plane.side(mesh.faceCentroids().row(f).transpose());
    side[static_cast<std::size_t>(f)] = s;
    if (labels.faceLabels[static_cast<std::size_t>(f)] == kUnlabelled) continue;
    (s > 0.0 ? positive : s < 0.0 ? negative : positive) += std::max(0.0, area[f]);
  }
  const int from = options.from == MirrorSource::Positive   ? 1
                   : options.from == MirrorSource::Negative ? -1
                   : negative > positive                    ? -1
                                                            : 1;
  Labeling out = labels;
  std::vector<int> partner(static_cast<std::size_t>(labels.numLabels()), -2);  // -2: not asked yet
  MirrorLabelReport r;
  r.fromSide = from;
  double otherArea = 0.0, unmatchedArea = 0.0;
  for (int f = 0; f < n; ++f) {
    if (from * side[static_cast<std::size_t>(f)] >= 0.0) continue;  // the copied side, or on the plane
    otherArea += std::max(0.0, area[f]);
    const int m = mirror[static_cast<std::size_t>(f)];
    if (m < 0) {
      ++r.unmatchedFaces;
      unmatchedArea += std::max(0.0, area[f]);
      continue;
    }
    if (from * side[static_cast<std::size_t>(m)] < 0.0) continue;  // its mirror image is on this side too
    const int source = labels.faceLabels[static_cast<std::size_t>(m)];
    if (source == kUnlabelled) continue;
    int& p = partner[static_cast<std::size_t>(source)];
    if (p == -2) {
      p = options.swapSideNames ? mirroredLabel(out, source) : source;
      if (p != source)
        r.swaps.emplace_back(labels.names[static_cast<std::size_t>(source)], out.names[static_cast<std::size_t>(p)]);
    }
    int& label = out.faceLabels[static_cast<std::size_t>(f)];
    if (label != p) label = p, ++r.changedFaces;
  }
  r.unmatchedAreaShare = otherArea > 0.0 ? unmatchedArea / otherArea : 0.0;
  std::sort(r.swaps.begin(), r.swaps.end());
  if (report) *report = r;
  return out;
}

}  // namespace partscope
