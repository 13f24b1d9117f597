// partscope-bench-mirror: half a shape's labels from the other half (findMirrorPlane, mirrorLabels:
// `partscope-cli mirror-labels`, the app's mirror painting), on the 240 labelled meshes of ../shared/data/labeledDb.
//
// Usage: partscope-bench-mirror [--data DIR] [--big MESH]
//   For each mesh and each side of a plane, the ground truth of the other side is erased and mirrored back from
//   this side; "restored" is the share of the erased labelled area that gets its own label again (a face whose
//   mirror image is not near the surface stays unlabelled and counts as wrong). The two sides are averaged.
//   Three planes: the best of the file's coordinate planes through its origin (a fixed X-mirror, as painting tools
//   mirror about the object's origin), the best coordinate or principal plane through the area centroid without
//   refinement, and findMirrorPlane's default (those starts refined). "Best" is findMirrorPlane's own score (the
//   mean distance of reflected samples to the surface), never the truth. Also the plane's symmetry score, and the
//   time of the plane and of the face map on MESH subdivided twice (default bunny00.off of the CGAL demo data).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "bench_support.h"
#include "geometry/mirror.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/shape_set.h"
#include "util/errors.h"

using namespace partscope;
namespace fs = std::filesystem;

namespace {

// The mean over both sides of the share of one side's labelled area restored from the other.
double restored(const Mesh& m, const Labeling& truth, const MirrorPlane& plane) {
  double sum = 0.0;
  int sides = 0;
  for (int from : {1, -1}) {
    Labeling erased = truth;
    double total = 0.0;
    for (int f = 0; f < m.numFaces(); ++f)
      if (from * plane.side(m.faceCentroids().row(f).transpose()) < 0.0) {
        if (truth.faceLabels[static_cast<std::size_t>(f)] != kUnlabelled) total += m.faceAreas()[f];
        erased.faceLabels[static_cast<std::size_t>(f)] = kUnlabelled;
      }
    if (!(total > 0.0)) continue;  // nothing labelled on that side (a plane off the shape)
    MirrorLabelOptions o;
    o.plane = plane;
    o.from = from > 0 ? MirrorSource::Positive : MirrorSource::Negative;
    o.swapSideNames = false;  // the PSB names have no side
    const Labeling back = mirrorLabels(m, erased, o);
    double same = 0.0;
    for (int f = 0; f < m.numFaces(); ++f)
      if (from * plane.side(m.faceCentroids().row(f).transpose()) < 0.0 &&
          truth.faceLabels[static_cast<std::size_t>(f)] != kUnlabelled &&
          back.faceLabels[static_cast<std::size_t>(f)] == truth.faceLabels[static_cast<std::size_t>(f)])
        same += m.faceAreas()[f];
    sum += same / total;
    ++sides;
  }
  return sides > 0 ? sum / sides : 0.0;
}

// The best (by evaluateMirrorPlane's score) of the three coordinate planes through the origin.
MirrorPlane bestOriginPlane(const Mesh& m) {
  MirrorPlane best;
  double bestScore = 1e300;
  for (int k = 0; k < 3; ++k) {
    const MirrorPlane p{Eigen::Vector3d::Unit(k), 0.0};
    const double score = evaluateMirrorPlane(m, p).meanDistance;
    if (score < bestScore) bestScore = score, best = p;
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  bench::DatasetBenchArgs args;
  if (!bench::parseDatasetBenchArgs(argc, argv, args)) return 1;
  const fs::path& big = args.big;

  bench::Tally origin, centroid, refined, matched;
  double planeSeconds = 0.0, mirrorSeconds = 0.0;
  int shapes = 0;
  std::printf("%-10s %6s %12s %12s %12s %9s %9s\n", "class", "shapes", "origin %", "centroid %", "refined %", "matched",
              ">=95%");
  for (const fs::path& dir : args.classes) {
    const ShapeSet set = bench::loadLabelledClass(dir);
    bench::Tally cOrigin, cCentroid, cRefined, cMatched;
    for (const ShapeEntry& e : set.shapes) {
      if (!e.loaded || !e.labels) continue;
      ++shapes;
      const Mesh& m = e.mesh;
      cOrigin.add(restored(m, *e.labels, bestOriginPlane(m)));
      MirrorPlaneOptions unrefined;
      unrefined.refine = false;
      cCentroid.add(restored(m, *e.labels, findMirrorPlane(m, unrefined).plane));
      const auto t0 = std::chrono::steady_clock::now();
      const MirrorPlaneResult r = findMirrorPlane(m);
      planeSeconds += bench::secondsSince(t0);
      const auto t1 = std::chrono::steady_clock::now();
      const double v = restored(m, *e.labels, r.plane);
      mirrorSeconds += bench::secondsSince(t1) / 2.0;  // two mirrorLabels calls (and the scoring)
      cRefined.add(v);
      cMatched.add(r.matchedShare);
    }
    std::printf("%-10s %6d %12.2f %12.2f %12.2f %9.3f %6d/%-2d\n", dir.filename().string().c_str(), cRefined.n,
                100.0 * cOrigin.mean(), 100.0 * cCentroid.mean(), 100.0 * cRefined.mean(), cMatched.mean(),
                cRefined.atLeast95, cRefined.n);
    origin.add(cOrigin);
    centroid.add(cCentroid);
    refined.add(cRefined);
    matched.add(cMatched);
  }
  std::printf("%-10s %6d %12.2f %12.2f %12.2f %9.3f %6d/%-2d\n", "all", shapes, 100.0 * origin.mean(),
              100.0 * centroid.mean(), 100.0 * refined.mean(), matched.mean(), refined.atLeast95, refined.n);
  std::printf("worst shape: origin %.2f%%, centroid %.2f%%, refined %.2f%%\n", 100.0 * origin.worst,
              100.0 * centroid.worst, 100.0 * refined.worst);
  std::printf("time per shape: plane %.3f s, mirrorLabels %.3f s (mean over %d shapes)\n", planeSeconds / shapes,
              mirrorSeconds / shapes, shapes);

  if (fs::exists(big)) {
    const Mesh fine = bench::subdivideMidpoints(bench::subdivideMidpoints(readMesh(big)));
    const auto t0 = std::chrono::steady_clock::now();
    const MirrorPlaneResult r = findMirrorPlane(fine);
    const double tPlane = bench::secondsSince(t0);
    const auto t1 = std::chrono::steady_clock::now();
    const std::vector<int> map = mirrorFaceMap(fine, r.plane);
    const double tMap = bench::secondsSince(t1);
    int found = 0;
    for (int g : map) found += g >= 0;
    std::printf(
        "%s subdivided twice (%d faces): plane %.2f s (matched %.3f), face map %.2f s (%d faces with a "
        "mirror face)\n",
        big.filename().string().c_str(), fine.numFaces(), tPlane, r.matchedShare, tMap, found);
  }
  return 0;
}
