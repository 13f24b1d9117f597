// partscope-bench-transfer: labels carried to another tessellation of the same shape and back
// (transferLabels, `partscope-cli transfer-labels`), on the 240 labelled meshes of ../shared/data/labeledDb.
//
// Usage: partscope-bench-transfer [--data DIR] [--ratio R] [--big MESH]
//   Each mesh is decimated by vertex clustering (core/mesh/decimation.h) to about R of its faces (default 0.25):
//   a coarser mesh whose vertices moved and whose faces cross the parts' boundaries. Its labels come from the
//   original (transferLabels with 1, 3 = the default and 6 points per side), then go back to the original, and
//   "kept" is the share of the original's labelled area that ends with its own label. The same round trip
//   through 2048 labelled points (samplePoints, faceLabelsFromPoints: the point-labels command) is the baseline.
//   The same coarse copy, turned by a random rotation, scaled by 0.1-10 and moved, with --align rigid both ways.
//   --big MESH: the time to carry 5 parts (faces nearest 5 seeded centroids) from MESH to MESH subdivided twice
//   (16 x the faces), the largest case a user meets (default: bunny00.off of the CGAL demo data).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "bench_support.h"
#include "geometry/label_transfer.h"
#include "mesh/decimation.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/point_labels.h"
#include "mesh/shape_set.h"
#include "util/errors.h"

using namespace partscope;
namespace fs = std::filesystem;

namespace {

// Share of the labelled area of `truth` whose face has the same label id in `labels` (same names, same ids).
double kept(const Mesh& m, const Labeling& labels, const Labeling& truth) {
  double same = 0.0, total = 0.0;
  for (int f = 0; f < m.numFaces(); ++f) {
    const int t = truth.faceLabels[static_cast<std::size_t>(f)];
    if (t == kUnlabelled) continue;
    total += m.faceAreas()[f];
    if (labels.faceLabels[static_cast<std::size_t>(f)] == t) same += m.faceAreas()[f];
  }
  return total > 0.0 ? same / total : 1.0;
}

}  // namespace

int main(int argc, char** argv) {
  bench::DatasetBenchArgs args;
  double ratio = 0.25;
  const bool ok = bench::parseDatasetBenchArgs(argc, argv, args, [&](const std::string& name, const char* value) {
    if (name != "--ratio") return false;
    ratio = std::atof(value);
    return true;
  });
  if (!ok) return 1;
  const fs::path& big = args.big;

  const int sides[] = {1, 3, 6};
  std::map<int, bench::Tally> direct;
  bench::Tally points, rigid;
  int rigidRefused = 0, rigidWorse = 0;  // shapes where the turned copy keeps over 1 point less than the unturned
  std::string rigidWorst;
  double largestDistance = 0.0, medianSum = 0.0;
  long long facesBefore = 0, facesAfter = 0, farFaces = 0;
  int farShapes = 0;
  int shapes = 0;
  std::printf("%-10s %6s %10s %10s %10s %10s\n", "class", "shapes", "k=1 %", "k=3 %", "k=6 %", "points %");
  for (const fs::path& dir : args.classes) {
    const ShapeSet set = bench::loadLabelledClass(dir);
    std::map<int, bench::Tally> classDirect;
    bench::Tally classPoints;
    for (const ShapeEntry& e : set.shapes) {
      if (!e.loaded || !e.labels) continue;
      const ClusterDecimation coarse =
          decimateByVertexClustering(e.mesh, std::max(4, static_cast<int>(ratio * e.mesh.numFaces())));
      facesBefore += e.mesh.numFaces();
      facesAfter += coarse.mesh.numFaces();
      ++shapes;
      double unturned = 0.0;
      for (int k : sides) {
        LabelTransferOptions o;
        o.samplesPerSide = k;
        LabelTransferReport there;
        const auto t0 = std::chrono::steady_clock::now();
        const Labeling onCoarse = transferLabels(e.mesh, *e.labels, coarse.mesh, o, &there);
        LabelTransferReport backReport;
        const Labeling back = transferLabels(coarse.mesh, onCoarse, e.mesh, o, &backReport);
        const double s = bench::secondsSince(t0);
        const double v = kept(e.mesh, back, *e.labels);
        direct[k].add(v, s);
        classDirect[k].add(v, s);
        if (k == LabelTransferOptions{}.samplesPerSide) {
          unturned = v;
          largestDistance = std::max(largestDistance, there.largestDistance);
          medianSum += there.medianDistance;
          farFaces += there.farFaces + backReport.farFaces;
          farShapes += there.farFaces + backReport.farFaces > 0;
        }
      }
      {  // The coarse copy turned by a random rotation (seeded by the shape's place in the run), scaled and moved:
         // --align rigid there, and back.
        std::mt19937_64 rng(1000 + static_cast<std::uint64_t>(shapes));
        std::normal_distribution<double> g;
        const Eigen::Quaterniond q = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();
        const double scale = std::exp(std::uniform_real_distribution<double>(std::log(0.1), std::log(10.0))(rng));
        const Eigen::Vector3d shift(g(rng), g(rng), g(rng));
        Mesh::Vertices V = coarse.mesh.vertices();
        for (int v = 0; v < V.rows(); ++v) V.row(v) = (scale * (q * V.row(v).transpose()) + shift).transpose();
        const Mesh turned(V, coarse.mesh.faces());
        LabelTransferOptions o;
        o.alignment = TransferAlignment::Rigid;
        const auto t0 = std::chrono::steady_clock::now();
        double v = 0.0;
        try {
          const Labeling onTurned = transferLabels(e.mesh, *e.labels, turned, o);
          v = kept(e.mesh, transferLabels(turned, onTurned, e.mesh, o), *e.labels);
        } catch (const InvalidInput&) {  // refused as not overlapping: nothing kept
          ++rigidRefused;
        }
        rigid.add(v, bench::secondsSince(t0));
        if (v < unturned - 0.01) {
          ++rigidWorse;
          rigidWorst += " " + dir.filename().string() + "/" + e.name;
        }
      }
      const auto t0 = std::chrono::steady_clock::now();
      const Labeling onCoarse = faceLabelsFromPoints(coarse.mesh, samplePoints(e.mesh, *e.labels));
      const Labeling back = faceLabelsFromPoints(e.mesh, samplePoints(coarse.mesh, onCoarse));
      const double s = bench::secondsSince(t0);
      const double v = kept(e.mesh, back, *e.labels);
      points.add(v, s);
      classPoints.add(v, s);
    }
    std::printf("%-10s %6d %10.2f %10.2f %10.2f %10.2f\n", dir.filename().string().c_str(), classPoints.n,
                100.0 * classDirect[1].mean(), 100.0 * classDirect[3].mean(), 100.0 * classDirect[6].mean(),
                100.0 * classPoints.mean());
  }
  std::printf("\n%d shapes, %lld faces decimated to %lld (%.1f%%)\n", shapes, facesBefore, facesAfter,
              100.0 * static_cast<double>(facesAfter) / static_cast<double>(std::max(1LL, facesBefore)));
  for (int k : sides)
    std::printf(
        "transfer, %d x %d points per face: kept %.2f%% of the area on average (worst shape %.2f%%), "
        "%.2f s for all round trips\n",
        k, k, 100.0 * direct[k].mean(), 100.0 * direct[k].worst, direct[k].seconds);
  std::printf(
      "through 2048 points:            kept %.2f%% of the area on average (worst shape %.2f%%), "
      "%.2f s for all round trips\n",
      100.0 * points.mean(), 100.0 * points.worst, points.seconds);
  std::printf(
      "the coarse copy turned, scaled and moved at random, --align rigid both ways: kept %.2f%% on average "
      "(worst shape %.2f%%); %d shapes keep over 1 point less than unturned (%d refused as not overlapping):%s; "
      "%.2f s\n",
      100.0 * rigid.mean(), 100.0 * rigid.worst, rigidWorse, rigidRefused, rigidWorst.c_str(), rigid.seconds);
  std::printf(
      "distance of the decimated meshes to the originals (k = 3): median %.3f%%, largest %.3f%% of the "
      "diagonal\n",
      100.0 * medianSum / std::max(1, shapes), 100.0 * largestDistance);
  std::printf(
      "faces left unlabelled for being farther than %.0f%% of the diagonal (k = 3, both ways): %lld, in %d "
      "shapes\n",
      100.0 * LabelTransferOptions{}.maxDistance, farFaces, farShapes);

  if (fs::exists(big)) {
    const Mesh source = readMesh(big);
    Labeling labels;
    labels.names = {"p0", "p1", "p2", "p3", "p4"};
    labels.colours.assign(5, Rgb{});
    std::mt19937_64 rng(7);
    std::vector<Eigen::Vector3d> seeds;
    for (int i = 0; i < 5; ++i)
      seeds.push_back(source.faceCentroids().row(static_cast<Eigen::Index>(rng() % source.numFaces())).transpose());
    for (int f = 0; f < source.numFaces(); ++f) {
      const Eigen::Vector3d c = source.faceCentroids().row(f).transpose();
      int best = 0;
      for (int i = 1; i < 5; ++i)
        if ((c - seeds[i]).squaredNorm() < (c - seeds[best]).squaredNorm()) best = i;
      labels.faceLabels.push_back(best);
    }
    const Mesh target = bench::subdivideMidpoints(bench::subdivideMidpoints(source));
    const auto t0 = std::chrono::steady_clock::now();
    LabelTransferReport r;
    const Labeling out = transferLabels(source, labels, target, {}, &r);
    const double s = bench::secondsSince(t0);
    int same = 0;  // child 16 f + j of the twice-subdivided mesh lies on face f
    for (int f = 0; f < target.numFaces(); ++f) same += out.faceLabels[f] == labels.faceLabels[f / 16];
    std::printf(
        "\n%s (%d faces) to its twice-subdivided copy (%d faces): %.2f s, %d of %d faces with their "
        "parent's label\n",
        big.filename().string().c_str(), source.numFaces(), target.numFaces(), s, same, target.numFaces());
  }
  return 0;
}
