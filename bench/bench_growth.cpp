// partscope-bench-growth: filling unlabelled faces from their nearest labels (fillUnlabelled: the app's Label the
// unlabelled faces, `partscope-cli grow-label --fill-unlabelled`) on the 240 labelled meshes of
// ../shared/data/labeledDb, against the nearest labelled face in space and against Remove small pieces; and the
// time of growLabel, shrinkLabel and fillUnlabelled on a 1.2M-face mesh.
//
// Usage: partscope-bench-growth [--data DIR] [--big MESH] [--rings R ...]
//   For each mesh, the ground truth is erased in a band of R rings of faces around every boundary between two
//   parts (default R = 3 and 8: a brush that stopped a few faces short of each boundary, or a rough painting that
//   left wide gaps), then filled back three ways: fillUnlabelled (nearest label along the surface, the dual graph
//   of label_growth.h); the label of the labelled face whose centroid is nearest in space (a k-d tree, what a
//   script with a nearest-neighbour query does); removeSmallPieces with its default share (0.1% of the area, holes
//   filled: the tool that existed). "restored" is the share of the erased area that gets its own label back.
//   Also the time of the three edits on MESH subdivided twice (default bunny00.off of the CGAL demo data), five
//   parts by nearest seeded centroid as in partscope-bench-cleanup.
#include <nanoflann.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "bench_support.h"
#include "mesh/label_cleanup.h"
#include "mesh/label_growth.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/shape_set.h"

using namespace partscope;
namespace fs = std::filesystem;

namespace {

// The faces within `rings` edge steps (through labelled faces) of a face whose neighbour has another (non-empty)
// label: the band erased.
std::vector<char> boundaryBand(const Mesh& m, const std::vector<int>& labels, int rings) {
  const std::vector<int> ring =
      bench::ringsFromLabelBoundaries(m, labels, rings, [](int l) { return l != kUnlabelled; });
  std::vector<char> band(ring.size());
  for (std::size_t f = 0; f < ring.size(); ++f) band[f] = ring[f] >= 1;
  return band;
}

// Each unlabelled face the label of the labelled face with the nearest centroid, in space.
std::vector<int> nearestInSpace(const Mesh& m, const std::vector<int>& labels) {
  std::vector<int> ids;
  for (int f = 0; f < m.numFaces(); ++f)
    if (labels[f] != kUnlabelled) ids.push_back(f);
  std::vector<int> out = labels;
  if (ids.empty()) return out;
  Mesh::Vertices P(static_cast<Eigen::Index>(ids.size()), 3);
  for (std::size_t i = 0; i < ids.size(); ++i) P.row(static_cast<Eigen::Index>(i)) = m.faceCentroids().row(ids[i]);
  using Tree = nanoflann::KDTreeEigenMatrixAdaptor<Mesh::Vertices, 3, nanoflann::metric_L2_Simple>;
  Tree tree(3, std::cref(P), 10);
  for (int f = 0; f < m.numFaces(); ++f) {
    if (labels[f] != kUnlabelled) continue;
    std::size_t index = 0;
    double d2 = 0.0;
    nanoflann::KNNResultSet<double, std::size_t> rs(1);
    rs.init(&index, &d2);
    const Eigen::Vector3d q = m.faceCentroids().row(f).transpose();
    tree.index->findNeighbors(rs, q.data(), nanoflann::SearchParams());
    out[f] = labels[ids[index]];
  }
  return out;
}

double restoredShare(const Mesh& m, const std::vector<int>& truth, const std::vector<char>& band,
                     const std::vector<int>& filled) {
  return bench::bandShareRight(m, truth, filled, [&](int f) { return band[static_cast<std::size_t>(f)] != 0; });
}

}  // namespace

int main(int argc, char** argv) {
  bench::DatasetBenchArgs args;
  std::vector<int> ringsList;
  const bool ok = bench::parseDatasetBenchArgs(argc, argv, args, [&](const std::string& name, const char* value) {
    if (name != "--rings") return false;
    ringsList.push_back(std::max(1, std::atoi(value)));
    return true;
  });
  if (!ok) return 1;
  if (ringsList.empty()) ringsList = {3, 8};
  const fs::path& big = args.big;
  for (int rings : ringsList) {
    std::printf("band of %d rings around every part boundary erased; restored share of the erased area (%%)\n", rings);
    std::printf("%-10s %6s %9s %12s %12s %12s %10s\n", "class", "shapes", "erased %", "fill (ours)", "nearest xyz",
                "small pcs", "fill ms");
    bench::Tally fill, space, pieces, erasedAll;
    for (const fs::path& dir : args.classes) {
      const ShapeSet set = bench::loadLabelledClass(dir);
      bench::Tally cFill, cSpace, cPieces, cErased;
      for (const ShapeEntry& e : set.shapes) {
        if (!e.loaded || !e.labels) continue;
        const Mesh& m = e.mesh;
        const std::vector<int>& truth = e.labels->faceLabels;
        const std::vector<char> band = boundaryBand(m, truth, rings);
        std::vector<int> erased = truth;
        double erasedArea = 0.0;
        for (int f = 0; f < m.numFaces(); ++f)
          if (band[f]) {
            erased[f] = kUnlabelled;
            erasedArea += m.faceAreas()[f];
          }
        LabelGrowthOptions o;
        o.rings = -1;
        const auto t0 = std::chrono::steady_clock::now();
        const LabelGrowthResult r = fillUnlabelled(m, erased, o);
        const double seconds = bench::secondsSince(t0);
        cFill.add(restoredShare(m, truth, band, r.labels), seconds);
        cSpace.add(restoredShare(m, truth, band, nearestInSpace(m, erased)));
        cPieces.add(restoredShare(m, truth, band, removeSmallPieces(m, erased).labels));
        cErased.add(erasedArea / m.totalArea());
      }
      std::printf("%-10s %6d %9.1f %12.2f %12.2f %12.2f %10.2f\n", dir.filename().string().c_str(), cFill.n,
                  100.0 * cErased.mean(), 100.0 * cFill.mean(), 100.0 * cSpace.mean(), 100.0 * cPieces.mean(),
                  1000.0 * cFill.seconds / std::max(1, cFill.n));
      fill.add(cFill);
      space.add(cSpace);
      pieces.add(cPieces);
      erasedAll.add(cErased);
    }
    std::printf("%-10s %6d %9.1f %12.2f %12.2f %12.2f %10.2f\n", "all", fill.n, 100.0 * erasedAll.mean(),
                100.0 * fill.mean(), 100.0 * space.mean(), 100.0 * pieces.mean(),
                1000.0 * fill.seconds / std::max(1, fill.n));
    std::printf("worst shape: fill %.2f%%, nearest in space %.2f%%, small pieces %.2f%%\n\n", 100.0 * fill.worst,
                100.0 * space.worst, 100.0 * pieces.worst);
  }

  if (fs::exists(big)) {
    const Mesh fine = bench::subdivideMidpoints(bench::subdivideMidpoints(readMesh(big)));
    const int F = fine.numFaces();
    std::mt19937_64 rng(7);
    const std::vector<int> parts = bench::nearestCentroidParts(fine, 5, rng);
    fine.adjacency();  // built once, as the app has it when the mesh is open
    LabelGrowthResult r;
    const double grow = bench::medianMs([&] { r = growLabel(fine, parts, 0, {}); });
    const int grown = r.changedFaces;
    const double shrink = bench::medianMs([&] { r = shrinkLabel(fine, parts, 0, {}); });
    const int shrunk = r.changedFaces;
    const std::vector<char> band = boundaryBand(fine, parts, 3);
    std::vector<int> erased = parts;
    int holes = 0;
    for (int f = 0; f < F; ++f)
      if (band[f]) erased[f] = kUnlabelled, ++holes;
    LabelGrowthOptions all;
    all.rings = -1;
    const double fillMs = bench::medianMs([&] { r = fillUnlabelled(fine, erased, all); });
    std::printf(
        "%s subdivided twice (%d faces, 5 parts), median of 3: grow one ring %.1f ms (%d faces), shrink one ring "
        "%.1f ms (%d faces), fill a 3-ring band %.1f ms (%d faces)\n",
        big.filename().string().c_str(), F, grow, grown, shrink, shrunk, fillMs, holes);
  }
  return 0;
}
