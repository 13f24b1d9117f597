// partscope-bench-cleanup: removeSmallPieces (Edit > Remove small pieces, `partscope-cli clean-labels`)
// on real meshes with specks of known origin, timed; the dialog's preview is the same call.
//
// Usage: partscope-bench-cleanup [--runs N] [--specks S] [mesh.off[:4][:4] ...]
//   ":4" subdivides the mesh 1-to-4 (edge midpoints) before the run, once per ":4".
//   Without meshes: bunny00.off (75,408 faces), bunny00.off:4 (301,632) and bunny00.off:4:4 (1,206,528)
//   from the CGAL demo data: $PARTSCOPE_CGAL_DATA, else build/cgal-data/data/meshes.
//
// Labels: 5 parts, each face taking the nearest of 5 seeded face centroids (the "truth"), then a share S
// (--specks, default 0.01) of the faces, drawn at random (seed 7), given another part's label: specks of
// one to a few faces, as a noisy per-face classifier or a hasty brush leaves them. removeSmallPieces at
// its default share (0.1% of the area) should give every speck back to its part: "restored" is the share of
// the specked faces that end with their part's label, "wrong" the faces that end with another label
// (specks on a boundary between two parts may join the other part). "wall ms" is the median run,
// "first ms" the first, which also builds the mesh's face adjacency.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "bench_support.h"
#include "mesh/label_cleanup.h"
#include "mesh/mesh_io.h"

using namespace partscope;

int main(int argc, char** argv) {
  int runs = 3;
  double speckShare = 0.01;
  std::vector<std::string> specs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc)
      runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--specks" && i + 1 < argc)
      speckShare = std::atof(argv[++i]);
    else
      specs.push_back(a);
  }
  if (specs.empty()) {
    std::filesystem::path dir = PARTSCOPE_CGAL_DATA;
    if (const char* env = std::getenv("PARTSCOPE_CGAL_DATA")) dir = env;
    const std::string bunny = (dir / "bunny00.off").string();
    specs = {bunny, bunny + ":4", bunny + ":4:4"};
  }
  std::printf("median of %d runs; specks: %.1f%% of the faces; small = under %.1f%% of the area\n", runs,
              100.0 * speckShare, 100.0 * SmallPieceOptions{}.maxAreaFraction);
  std::printf("%-20s %9s %9s %9s %9s %9s %9s %8s %10s %10s\n", "mesh", "faces", "pieces", "removed", "after", "changed",
              "restored", "wrong", "wall ms", "first ms");
  for (const std::string& spec : specs) {
    std::string path = spec;
    int levels = 0;
    while (path.size() > 2 && path.substr(path.size() - 2) == ":4") {
      ++levels;
      path.resize(path.size() - 2);
    }
    if (!std::filesystem::exists(path)) {
      std::printf("%s: not found (unpack the CGAL demo data, see the header)\n", path.c_str());
      continue;
    }
    Mesh mesh = readMesh(path);
    for (int k = 0; k < levels; ++k) mesh = bench::subdivideMidpoints(mesh);
    const int F = mesh.numFaces();
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<int> anyFace(0, F - 1);
    const std::vector<int> truth = bench::nearestCentroidParts(mesh, 5, rng);
    std::vector<int> specked = truth;
    std::uniform_int_distribution<int> shift(1, 4);
    const int numSpecks = static_cast<int>(speckShare * F);
    for (int i = 0; i < numSpecks; ++i) {
      const int f = anyFace(rng);
      specked[f] = (truth[f] + shift(rng)) % 5;
    }
    SmallPieceResult r;
    std::vector<double> ms;
    for (int run = 0; run < runs; ++run) {
      const auto t0 = std::chrono::steady_clock::now();
      r = removeSmallPieces(mesh, specked);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    const double first = ms.front();  // includes building the mesh's face adjacency (the app has it already)
    std::sort(ms.begin(), ms.end());
    int wasSpecked = 0, restored = 0, wrong = 0;
    for (int f = 0; f < F; ++f) {
      if (specked[f] != truth[f]) {
        ++wasSpecked;
        restored += r.labels[f] == truth[f];
      }
      wrong += r.labels[f] != truth[f];
    }
    std::string name = std::filesystem::path(path).filename().string();
    for (int k = 0; k < levels; ++k) name += ":4";
    std::printf("%-20s %9d %9d %9d %9d %9d %8.2f%% %8d %10.1f %10.1f\n", name.c_str(), F, r.piecesBefore,
                r.piecesRemoved, r.piecesAfter, r.changedFaces, wasSpecked > 0 ? 100.0 * restored / wasSpecked : 100.0,
                wrong, ms[ms.size() / 2], first);
  }
  return 0;
}
