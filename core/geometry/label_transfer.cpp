#include "geometry/label_transfer.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

#include "geometry/closest_point.h"
#include "mesh/mesh_io.h"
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

void checkOptions(const LabelTransferOptions& o) {
  if (o.samplesPerSide < 1 || o.samplesPerSide > 16)
    throw InvalidInput("label transfer: samples per side must be in [1, 16], not " + std::to_string(o.samplesPerSide));
  if (!(o.maxDistance > 0.0 && o.maxDistance <= 1.0))
    throw InvalidInput("label transfer: the largest distance must be in (0, 1] of the diagonal");
  if (o.alignment != TransferAlignment::None && o.alignment != TransferAlignment::BoundingBox)
    throw InvalidInput("label transfer: unknown alignment");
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

  const double diagonal = source.boundingDiagonal();
  const double maxDistance = options.maxDistance * diagonal;
  // Target points are mapped into the source's frame: p -> centre_s + scale * (p - centre_t).
  Eigen::Vector3d centreT = Eigen::Vector3d::Zero(), centreS = Eigen::Vector3d::Zero();
  double scale = 1.0;
  if (options.alignment == TransferAlignment::BoundingBox) {
    centreT = 0.5 * (target.boundsMin() + target.boundsMax());
    centreS = 0.5 * (source.boundsMin() + source.boundsMax());
    if (!(target.boundingDiagonal() > 0.0)) throw InvalidInput("label transfer: the target mesh has no extent");
    scale = diagonal / target.boundingDiagonal();
  }

  control.checkpoint(0, 1, "closest points");
  const ClosestPointFinder finder(source);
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
        const Eigen::Vector3d p = centreS + scale * (w[0] * a + w[1] * b + w[2] * c - centreT);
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

  LabelTransferReport r;
  double farArea = 0.0;
  for (int f = 0; f < n; ++f) {
    if (far[static_cast<std::size_t>(f)]) {
      ++r.farFaces;
      farArea += target.faceAreas()[f];
    }
    r.mixedFaces += mixed[static_cast<std::size_t>(f)];
  }
  r.farAreaShare = farArea / target.totalArea();
  if (r.farAreaShare > 0.5)
    throw InvalidInput(
        "the meshes do not overlap: " + std::to_string(static_cast<int>(std::lround(100.0 * r.farAreaShare))) +
        "% of the target's area is farther than " + std::to_string(options.maxDistance * 100.0).substr(0, 4) +
        "% of the source's diagonal from the source (another frame or scale? align the bounding boxes)");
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
  if (report) *report = r;
  return out;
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
    for (std::size_t t = 0; t < targets.size(); ++t) {
      if (targets[t].stem().string() != e.name) continue;
      problem = sameStemProblem(targets, t);
      targetPath = targets[t];
      break;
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
