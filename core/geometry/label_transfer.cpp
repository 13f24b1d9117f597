#include "geometry/label_transfer.h"

#include <tbb/parallel_for.h>

#include <Eigen/LU>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <string>

#include "geometry/closest_point.h"
#include "geometry/coalign.h"
#include "mesh/mesh_io.h"
#include "mesh/point_labels.h"
#include "mesh/shape_set.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace partscope {

namespace {

// Barycentric centres of the k x k equal triangles a triangle splits into (k^2 of them: k(k+1)/2 upright, k(k-1)/2
// upside down), as weights of the corners a, b, c. Every one has the same area, so each votes with 1/k^2.
std::vector<Eigen::Vector3d> subTriangleCentres(int k) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<std::size_t>(k * k));
  const double s = 1.0 / (3.0 * k);
  for (int i = 0; i < k; ++i)
    for (int j = 0; i + j < k; ++j) {
      // Upright triangle with corners (i, j), (i+1, j), (i, j+1) in units of 1/k along b and c.
      const double u = (3 * i + 1) * s, v = (3 * j + 1) * s;
      out.emplace_back(1.0 - u - v, u, v);
      if (i + j + 1 < k) {  // the upside-down one with corners (i+1, j), (i, j+1), (i+1, j+1)
        const double uu = (3 * i + 2) * s, vv = (3 * j + 2) * s;
        out.emplace_back(1.0 - uu - vv, uu, vv);
      }
    }
  return out;
}

// The map p -> linear * p + offset that takes target points into the source's frame.
struct Placement {
  Eigen::Matrix3d linear = Eigen::Matrix3d::Identity();
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  Eigen::Vector3d operator()(const Eigen::Vector3d& p) const { return linear * p + offset; }
};

// Point-to-point ICP of `samples` (target points) against the source's surface, from `place`, for at most
// `iterations` rounds: rotation and translation, the scale kept (a copy is the same size once both RMS radii
// match, and a free scale lets ICP shrink the target onto a part). Samples farther than `reach` from the source
// are left out of a round (trimmed ICP). Returns the mean distance of the samples after the last round, a miss
// counting as `reach`.
double icp(const Mesh::Vertices& samples, const ClosestPointFinder& finder, double reach, int iterations,
           double tolerance, Placement& place) {
  const int n = static_cast<int>(samples.rows());
  std::vector<Eigen::Vector3d> x(static_cast<std::size_t>(n)), y(x.size());
  std::vector<char> hit(x.size());
  const auto match = [&] {
    tbb::parallel_for(0, n, [&](int i) {
      const auto k = static_cast<std::size_t>(i);
      x[k] = place(samples.row(i).transpose());
      const SurfacePoint q = finder.closest(x[k], reach);
      hit[k] = q.found();
      y[k] = q.found() ? q.point : x[k];
    });
    double sum = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) sum += hit[k] ? (y[k] - x[k]).norm() : reach;
    return sum / std::max(1, n);
  };
  double mean = match();
  for (int it = 0; it < iterations; ++it) {
    const OrthogonalFit fit = fitOrthogonal(x, y, hit, 1.0);  // a rotation: x -> Q x + shift
    if (fit.used < 3) break;
    place.linear = fit.rotation * place.linear;
    place.offset = fit.rotation * place.offset + fit.shift;
    const double before = mean;
    mean = match();
    if (before - mean < tolerance) break;
  }
  return mean;
}

// Rigid alignment (TransferAlignment::Rigid). Both meshes are centred on their area-weighted centroids and scaled
// to the same RMS radius (shapeNormalisation); their principal axes are matched up to the 24 rotations of the cube
// (the axes' order and signs are not fixed by the shapes), and each of those 24 starts is refined by a short ICP
// on few samples. The start that ends nearest the source is refined by a longer ICP on more samples. Principal
// axes alone are not enough: for two tessellations of one shape, the axes of two similar variances can differ by
// tens of degrees, which no cube rotation reaches and a single ICP from the nearest one need not recover.
Placement rigidPlacement(const Mesh& source, const Mesh& target, const ClosestPointFinder& finder,
                         const RunControl& control) {
  const ShapeNormalisation ns = shapeNormalisation(source), nt = shapeNormalisation(target);
  const Mesh::Vertices samples = sampleSurfaceByArea(target, 2000, 1).points,
                       sourceSamples = sampleSurfaceByArea(source, 2000, 2).points;
  const Eigen::Matrix3d Et = principalAxes(samples.rowwise() - nt.centre.transpose()),
                        Es = principalAxes(sourceSamples.rowwise() - ns.centre.transpose());
  const double scale = ns.radius / nt.radius;
  const double diagonal = source.boundingDiagonal();
  // A start is judged both ways (a symmetric Chamfer distance): target points to the source's surface and source
  // points to the target's. One way alone lets a coarse copy whose thin parts collapsed sit inside the source in
  // the wrong orientation.
  const ClosestPointFinder targetFinder(target);
  const Mesh::Vertices few = samples.topRows(500), fewSource = sourceSamples.topRows(500);
  const auto backward = [&](const Placement& place) {
    const Eigen::Matrix3d inverse = place.linear.inverse();
    std::vector<double> d(static_cast<std::size_t>(fewSource.rows()));
    tbb::parallel_for(0, static_cast<int>(fewSource.rows()), [&](int i) {
      const Eigen::Vector3d p = inverse * (fewSource.row(i).transpose() - place.offset);
      const SurfacePoint q = targetFinder.closest(p, 0.25 * diagonal / scale);
      d[static_cast<std::size_t>(i)] = q.found() ? scale * q.distance : 0.25 * diagonal;
    });
    double sum = 0.0;
    for (double v : d) sum += v;
    return sum / static_cast<double>(d.size());
  };
  Placement best;
  double bestScore = std::numeric_limits<double>::infinity();
  for (const Eigen::Matrix3d& G : cubeSymmetries(false)) {
    control.throwIfCancelled();
    // Target principal frame -> G -> source principal frame.
    Placement start;
    start.linear = scale * Es * G * Et.transpose();
    start.offset = ns.centre - start.linear * nt.centre;
    const double forward = icp(few, finder, 0.25 * diagonal, 25, 1e-6 * diagonal, start);
    const double score = forward + backward(start);
    if (score < bestScore) bestScore = score, best = start;
  }
  icp(samples, finder, 0.05 * diagonal, 50, 1e-9 * diagonal, best);
  return best;
}

void checkOptions(const LabelTransferOptions& o) {
  if (o.samplesPerSide < 1 || o.samplesPerSide > 16)
    throw InvalidInput("label transfer: samples per side must be in [1, 16], not " + std::to_string(o.samplesPerSide));
  if (!(o.maxDistance > 0.0 && o.maxDistance <= 1.0))
    throw InvalidInput("label transfer: the largest distance must be in (0, 1] of the diagonal");
  if (o.alignment != TransferAlignment::None && o.alignment != TransferAlignment::BoundingBox &&
      o.alignment != TransferAlignment::Rigid && o.alignment != TransferAlignment::Automatic)
    throw InvalidInput("label transfer: unknown alignment");
}

// Where target points go in the source's frame for one alignment (not Automatic).
Placement placementFor(TransferAlignment alignment, const Mesh& source, const Mesh& target,
                       const ClosestPointFinder& finder, const RunControl& control) {
  Placement place;
  if (alignment == TransferAlignment::BoundingBox) {
    if (!(target.boundingDiagonal() > 0.0)) throw InvalidInput("label transfer: the target mesh has no extent");
    const double scale = source.boundingDiagonal() / target.boundingDiagonal();
    place.linear = scale * Eigen::Matrix3d::Identity();
    place.offset =
        0.5 * (source.boundsMin() + source.boundsMax()) - scale * 0.5 * (target.boundsMin() + target.boundsMax());
  } else if (alignment == TransferAlignment::Rigid) {
    place = rigidPlacement(source, target, finder, control);
  }
  return place;
}

// The vote of transferLabels for target points placed by `place`, with its report (alignment not set).
Labeling vote(const Mesh& source, const Labeling& sourceLabels, const Mesh& target, const ClosestPointFinder& finder,
              const Placement& place, const LabelTransferOptions& options, LabelTransferReport& r,
              const RunControl& control) {
  const double diagonal = source.boundingDiagonal();
  const double maxDistance = options.maxDistance * diagonal;
  const std::vector<Eigen::Vector3d> centres = subTriangleCentres(options.samplesPerSide);
  const int n = target.numFaces();
  const int numLabels = sourceLabels.numLabels();
  const int samples = static_cast<int>(centres.size());

  Labeling out;
  out.names = sourceLabels.names;
  out.colours = sourceLabels.colours;
  out.faceLabels.assign(static_cast<std::size_t>(n), kUnlabelled);
  std::vector<char> far(static_cast<std::size_t>(n), 0), mixed(static_cast<std::size_t>(n), 0);
  // Per face and point: the distance (in diagonals), NaN when the point did not vote; for the median.
  std::vector<float> distances(static_cast<std::size_t>(n) * static_cast<std::size_t>(samples));
  std::atomic<bool> cancelled{false};
  std::atomic<int> done{0};
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 256), [&](const tbb::blocked_range<int>& range) {
    // votes[l + 1]: area share for label l (index 0 = unlabelled); nearest[l + 1]: its nearest point's distance.
    std::vector<double> votes(static_cast<std::size_t>(numLabels) + 1), nearest(votes.size());
    for (int f = range.begin(); f != range.end(); ++f) {
      if (cancelled.load(std::memory_order_relaxed)) return;
      std::fill(votes.begin(), votes.end(), 0.0);
      std::fill(nearest.begin(), nearest.end(), std::numeric_limits<double>::infinity());
      const Eigen::Vector3d a = target.vertex(target.faces()(f, 0)), b = target.vertex(target.faces()(f, 1)),
                            c = target.vertex(target.faces()(f, 2));
      int voters = 0, labelsSeen = 0;
      for (int s = 0; s < samples; ++s) {
        const Eigen::Vector3d& w = centres[static_cast<std::size_t>(s)];
        const Eigen::Vector3d p = place(w[0] * a + w[1] * b + w[2] * c);
        const SurfacePoint q = finder.closest(p, maxDistance);
        float& d =
            distances[static_cast<std::size_t>(f) * static_cast<std::size_t>(samples) + static_cast<std::size_t>(s)];
        if (!q.found()) {
          d = std::numeric_limits<float>::quiet_NaN();
          continue;
        }
        d = static_cast<float>(q.distance / diagonal);
        const auto slot = static_cast<std::size_t>(sourceLabels.faceLabels[static_cast<std::size_t>(q.face)] + 1);
        if (votes[slot] == 0.0) ++labelsSeen;
        votes[slot] += 1.0;
        nearest[slot] = std::min(nearest[slot], q.distance);
        ++voters;
      }
      if (voters == 0) {
        far[static_cast<std::size_t>(f)] = 1;
        continue;
      }
      mixed[static_cast<std::size_t>(f)] = labelsSeen > 1;
      // Equal sub-triangle areas: the label with the most votes has the most area; ties go to the nearer point,
      // then to the lower slot (unlabelled, then label ids in order), so the answer never depends on scheduling.
      std::size_t best = 0;
      for (std::size_t l = 1; l < votes.size(); ++l)
        if (votes[l] > votes[best] || (votes[l] == votes[best] && nearest[l] < nearest[best])) best = l;
      out.faceLabels[static_cast<std::size_t>(f)] = static_cast<int>(best) - 1;
    }
    const int now = done.fetch_add(range.size()) + static_cast<int>(range.size());
    try {
      control.checkpoint(static_cast<std::size_t>(now), static_cast<std::size_t>(n), "closest points");
    } catch (const Cancelled&) {
      cancelled = true;
    }
  });
  if (cancelled) throw Cancelled();

  r = {};
  double farArea = 0.0;
  for (int f = 0; f < n; ++f) {
    if (far[static_cast<std::size_t>(f)]) {
      ++r.farFaces;
      farArea += target.faceAreas()[f];
    }
    r.mixedFaces += mixed[static_cast<std::size_t>(f)];
  }
  r.farAreaShare = farArea / target.totalArea();
  std::vector<float> voting;
  voting.reserve(distances.size());
  for (float d : distances)
    if (!std::isnan(d)) voting.push_back(d);
  if (!voting.empty()) {
    const auto mid = voting.begin() + static_cast<std::ptrdiff_t>(voting.size() / 2);
    std::nth_element(voting.begin(), mid, voting.end());
    r.medianDistance = *mid;
    r.largestDistance = *std::max_element(voting.begin(), voting.end());
  }
  return out;
}

}  // namespace

Labeling transferLabels(const Mesh& source, const Labeling& sourceLabels, const Mesh& target,
                        const LabelTransferOptions& options, LabelTransferReport* report, const RunControl& control) {
  checkOptions(options);
  if (!source.hasSurface()) throw InvalidInput("label transfer: the source mesh has no surface");
  if (!target.hasSurface()) throw InvalidInput("label transfer: the target mesh has no surface");
  if (sourceLabels.faceLabels.size() != static_cast<std::size_t>(source.numFaces()))
    throw InvalidInput("label transfer: " + std::to_string(sourceLabels.faceLabels.size()) +
                       " labels for a source of " + std::to_string(source.numFaces()) + " faces");
  for (int l : sourceLabels.faceLabels)
    if (l != kUnlabelled && (l < 0 || l >= sourceLabels.numLabels()))
      throw InvalidInput("label transfer: label id " + std::to_string(l) + " out of range");

  control.checkpoint(0, 1, "closest points");
  const ClosestPointFinder finder(source);  // one for every alignment tried
  const std::vector<TransferAlignment> tries =
      options.alignment == TransferAlignment::Automatic
          ? std::vector<TransferAlignment>{TransferAlignment::None, TransferAlignment::BoundingBox,
                                           TransferAlignment::Rigid}
          : std::vector<TransferAlignment>{options.alignment};
  Labeling best;
  LabelTransferReport bestReport;
  for (const TransferAlignment alignment : tries) {
    LabelTransferReport r;
    Labeling labels = vote(source, sourceLabels, target, finder,
                           placementFor(alignment, source, target, finder, control), options, r, control);
    r.alignment = alignment;
    if (alignment == tries.front() || r.farAreaShare < bestReport.farAreaShare) {
      best = std::move(labels);
      bestReport = r;
    }
    if (bestReport.farFaces == 0) break;
  }
  if (bestReport.farAreaShare > 0.5)
    throw InvalidInput(
        "the meshes do not overlap: " + std::to_string(static_cast<int>(std::lround(100.0 * bestReport.farAreaShare))) +
        "% of the target's area is farther than " + std::to_string(options.maxDistance * 100.0).substr(0, 4) +
        "% of the source's diagonal from the source (are they in another frame, scale or orientation?)");
  if (report) *report = bestReport;
  return best;
}

LabelTransferFolderReport transferLabelsInFolder(const std::filesystem::path& sourceFolder,
                                                 const std::filesystem::path& targetFolder,
                                                 const std::filesystem::path& out, const LabelTransferOptions& options,
                                                 const RunControl& control) {
  checkOptions(options);
  std::error_code ec;
  if (!std::filesystem::is_directory(targetFolder, ec))
    throw InvalidInput(targetFolder.string() + " is not a folder (the target meshes)");
  requireOutputOutsideFolder(sourceFolder, out, "the transferred labels");
  requireOutputOutsideFolder(targetFolder, out, "the transferred labels");
  const std::vector<std::filesystem::path> targets = listMeshFiles(targetFolder);
  const std::vector<std::string> targetClashes = sameStemProblems(targets);
  std::map<std::string, std::size_t> targetByName;  // the first target of each name (all of a clash say so)
  for (std::size_t t = 0; t < targets.size(); ++t) targetByName.emplace(targets[t].stem().string(), t);
  LabelledShapes sources = loadLabelledShapes(sourceFolder, {}, control.sub(0.0, 0.3));
  LabelTransferFolderReport report;
  report.skipped = std::move(sources.unusable);
  const RunControl carrying = control.sub(0.3, 1.0);
  bool created = false;
  const auto& shapes = sources.set.shapes;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const ShapeEntry& e = shapes[i];
    carrying.checkpoint(i, shapes.size(), "labels to the other meshes");
    std::filesystem::path targetPath;
    std::string problem;
    if (const auto t = targetByName.find(e.name); t != targetByName.end()) {
      problem = targetClashes[t->second];
      targetPath = targets[t->second];
    }
    if (targetPath.empty()) problem = "no mesh named " + e.name + " in " + targetFolder.string();
    if (!problem.empty()) {
      report.skipped.emplace_back(e.name, problem);
      continue;
    }
    LabelTransferFolderReport::Shape shape{e.name, out / (e.name + ".json"), {}};
    Mesh target;
    Labeling labels;
    try {  // a problem of this shape skips it; one of the output (below) ends the run
      target = readMesh(targetPath);
      labels = transferLabels(e.mesh, *e.labels, target, options, &shape.transfer);
    } catch (const Error& err) {  // not Cancelled, which is no Error and ends the run
      report.skipped.emplace_back(e.name, targetPath.string() + ": " + err.what());
      continue;
    }
    if (!created) {
      createOutputFolder(out);
      created = true;
    }
    writeLabels(shape.out, target, labels);
    report.written.push_back(std::move(shape));
  }
  return report;
}

}  // namespace partscope
