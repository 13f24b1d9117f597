// partscope-bench-segmetrics: the segmentation benchmark's measures (compareSegmentations: Chen et al. 2009's cut
// discrepancy, Hamming distance, Rand index error and consistency errors; `partscope-cli compare`, `eval labels`)
// for reference segmentations of the 240 labelled meshes of ../shared/data/labeledDb against their ground truth, to
// read a method's figures against; and their time on a large mesh.
//
// Usage: partscope-bench-segmetrics [--data DIR] [--big MESH] [--seed N]
//   Per class, against each shape's own truth (segments = labels):
//   - "one"    every face one segment (no cut: the cut discrepancy is undefined);
//   - "faces"  every face a segment of its own;
//   - "random" as many parts as the truth has labels, each face taking the nearest of that many face centroids
//              drawn at random (seed N, default 7): a segmentation with the right number of parts and no relation
//              to the shape's parts;
//   - "pieces" the truth itself cut into its connected pieces (four legs labelled "leg" become four segments):
//              what choosing one unit of segments or the other costs on the same labels.
//   Also compareSegmentations on MESH subdivided twice (default bunny00.off of the CGAL demo data; two segmentations
//   into 5 and 6 parts by nearest seeded centroid), median of 3 runs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "bench_support.h"
#include "eval/segmentation_metrics.h"
#include "mesh/export.h"
#include "mesh/mesh_io.h"

using namespace partscope;
namespace fs = std::filesystem;

namespace {

// Means of the measures over shapes; the cut discrepancy over the shapes where it is defined.
struct Means {
  double cd = 0, hd = 0, ri = 0, gce = 0, lce = 0, seconds = 0;
  int n = 0, withCut = 0;
  void add(const SegmentationMetrics& m, double s) {
    hd += m.hammingDistance;
    ri += m.randIndexError;
    gce += m.globalConsistencyError;
    lce += m.localConsistencyError;
    seconds += s;
    ++n;
    if (!std::isnan(m.cutDiscrepancy)) cd += m.cutDiscrepancy, ++withCut;
  }
  void add(const Means& o) {
    cd += o.cd, hd += o.hd, ri += o.ri, gce += o.gce, lce += o.lce, seconds += o.seconds;
    n += o.n, withCut += o.withCut;
  }
  void print(const char* what) const {
    const double k = std::max(n, 1);
    char cdText[32] = "-";  // with the number of shapes it is defined on when that is not all
    if (withCut > 0 && withCut == n)
      std::snprintf(cdText, sizeof cdText, "%.3f", cd / withCut);
    else if (withCut > 0)
      std::snprintf(cdText, sizeof cdText, "%.3f(%d)", cd / withCut, withCut);
    std::printf(" | %s %s %.3f %.3f %.3f %.3f", what, cdText, hd / k, ri / k, gce / k, lce / k);
  }
};

double medianMs(const std::function<void()>& run) {
  std::vector<double> ms;
  for (int r = 0; r < 3; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    run();
    ms.push_back(1000.0 * bench::secondsSince(t0));
  }
  std::sort(ms.begin(), ms.end());
  return ms[1];
}

}  // namespace

int main(int argc, char** argv) {
  bench::DatasetBenchArgs args{
      fs::path(PARTSCOPE_SHARED_DATA) / "labeledDb", fs::path(PARTSCOPE_CGAL_DATA) / "bunny00.off", {}};
  unsigned seed = 7;
  const bool ok = bench::parseDatasetBenchArgs(argc, argv, args, [&](const std::string& name, const char* value) {
    if (name != "--seed") return false;
    seed = static_cast<unsigned>(std::atoi(value));
    return true;
  });
  if (!ok) return 1;
  std::printf(
      "means per class against each shape's own truth (segments = labels): CD HD RI GCE LCE; CD over the "
      "shapes where it is defined\n");
  std::printf("%-10s %6s | one (CD HD RI GCE LCE) | faces | random | pieces | ms per shape\n", "class", "shapes");
  Means all[4];
  std::mt19937_64 rng(seed);
  for (const fs::path& dir : args.classes) {
    const ShapeSet set = bench::loadLabelledClass(dir);
    Means c[4];
    for (const ShapeEntry& e : set.shapes) {
      if (!e.loaded || !e.labels) continue;
      const Mesh& m = e.mesh;
      const std::vector<int>& truth = e.labels->faceLabels;
      int parts = 0;
      for (int l : truth) parts = std::max(parts, l + 1);
      std::vector<int> every(truth.size());
      for (std::size_t f = 0; f < every.size(); ++f) every[f] = static_cast<int>(f);
      const std::vector<int> candidates[4] = {std::vector<int>(truth.size(), 0), every,
                                              bench::nearestCentroidParts(m, std::max(parts, 1), rng),
                                              labelSegments(m, truth)};
      for (int k = 0; k < 4; ++k) {
        const auto t0 = std::chrono::steady_clock::now();
        const SegmentationMetrics r = compareSegmentations(m, candidates[k], truth);
        c[k].add(r, bench::secondsSince(t0));
      }
    }
    std::printf("%-10s %6d", dir.filename().string().c_str(), c[0].n);
    const char* names[4] = {"one", "faces", "random", "pieces"};
    for (int k = 0; k < 4; ++k) {
      c[k].print(names[k]);
      all[k].add(c[k]);
    }
    std::printf(" | %.1f\n", 1000.0 * c[2].seconds / std::max(1, c[2].n));
  }
  std::printf("%-10s %6d", "all", all[0].n);
  const char* names[4] = {"one", "faces", "random", "pieces"};
  for (int k = 0; k < 4; ++k) all[k].print(names[k]);
  std::printf(" | %.1f\n", 1000.0 * all[2].seconds / std::max(1, all[2].n));

  if (fs::exists(args.big)) {
    const Mesh fine = bench::subdivideMidpoints(bench::subdivideMidpoints(readMesh(args.big)));
    std::mt19937_64 r(7);
    const std::vector<int> a = bench::nearestCentroidParts(fine, 5, r), b = bench::nearestCentroidParts(fine, 6, r);
    fine.adjacency();  // built once, as the app has it when the mesh is open
    SegmentationMetrics m;
    const double ms = medianMs([&] { m = compareSegmentations(fine, a, b); });
    SegmentationMetricsOptions regionsOnly;
    regionsOnly.cutDiscrepancy = false;
    const double msRegions = medianMs([&] { m = compareSegmentations(fine, a, b, regionsOnly); });
    std::printf(
        "%s subdivided twice (%d faces, 5 parts against 6), median of 3: every measure %.1f ms, without the "
        "cut discrepancy %.1f ms\n",
        args.big.filename().string().c_str(), fine.numFaces(), ms, msRegions);
  }
  return 0;
}
