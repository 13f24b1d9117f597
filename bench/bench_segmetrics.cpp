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

// " | what CD HD RI GCE LCE", the means of a class's or the whole set's comparisons; CD over the shapes where it is
// defined, with their number when that is not all.
void printMeans(const char* what, const std::vector<SegmentationMetrics>& all) {
  int withCut = 0;
  const SegmentationMetrics m = meanSegmentationMetrics(all, &withCut);
  char cd[32] = "-";
  if (withCut > 0 && withCut == static_cast<int>(all.size()))
    std::snprintf(cd, sizeof cd, "%.3f", m.cutDiscrepancy);
  else if (withCut > 0)
    std::snprintf(cd, sizeof cd, "%.3f(%d)", m.cutDiscrepancy, withCut);
  std::printf(" | %s %s %.3f %.3f %.3f %.3f", what, cd, m.hammingDistance, m.randIndexError, m.globalConsistencyError,
              m.localConsistencyError);
}

}  // namespace

int main(int argc, char** argv) {
  bench::DatasetBenchArgs args;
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
  const char* names[4] = {"one", "faces", "random", "pieces"};
  std::vector<SegmentationMetrics> all[4];
  double randomSeconds = 0.0;  // the time of the "random" comparisons
  std::mt19937_64 rng(seed);
  for (const fs::path& dir : args.classes) {
    const ShapeSet set = bench::loadLabelledClass(dir);
    std::vector<SegmentationMetrics> c[4];
    double classSeconds = 0.0;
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
        c[k].push_back(compareSegmentations(m, candidates[k], truth));
        if (k == 2) classSeconds += bench::secondsSince(t0);
      }
    }
    std::printf("%-10s %6zu", dir.filename().string().c_str(), c[0].size());
    for (int k = 0; k < 4; ++k) {
      printMeans(names[k], c[k]);
      all[k].insert(all[k].end(), c[k].begin(), c[k].end());
    }
    std::printf(" | %.1f\n", 1000.0 * classSeconds / static_cast<double>(std::max<std::size_t>(c[2].size(), 1)));
    randomSeconds += classSeconds;
  }
  std::printf("%-10s %6zu", "all", all[0].size());
  for (int k = 0; k < 4; ++k) printMeans(names[k], all[k]);
  std::printf(" | %.1f\n", 1000.0 * randomSeconds / static_cast<double>(std::max<std::size_t>(all[2].size(), 1)));

  if (fs::exists(args.big)) {
    const Mesh fine = bench::subdivideMidpoints(bench::subdivideMidpoints(readMesh(args.big)));
    std::mt19937_64 r(7);
    const std::vector<int> a = bench::nearestCentroidParts(fine, 5, r), b = bench::nearestCentroidParts(fine, 6, r);
    fine.adjacency();  // built once, as the app has it when the mesh is open
    SegmentationMetrics m;
    const double ms = bench::medianMs([&] { m = compareSegmentations(fine, a, b); });
    SegmentationMetricsOptions regionsOnly;
    regionsOnly.cutDiscrepancy = false;
    const double msRegions = bench::medianMs([&] { m = compareSegmentations(fine, a, b, regionsOnly); });
    std::printf(
        "%s subdivided twice (%d faces, 5 parts against 6), median of 3: every measure %.1f ms, without the "
        "cut discrepancy %.1f ms\n",
        args.big.filename().string().c_str(), fine.numFaces(), ms, msRegions);
  }
  return 0;
}
