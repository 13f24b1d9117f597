// partscope-bench-smoothing: Smooth boundary (core/mesh/boundary_smoothing.h: the app's Edit > Smooth boundary)
// on perturbed ground-truth boundaries of the 240 labelled meshes of ../shared/data/labeledDb, and the time of one
// smoothing on a 1.2M-face mesh.
//
// Usage: partscope-bench-smoothing [--data DIR] [--big MESH] [--scale S ...]
//   A unit is a pair of ground-truth labels (A, B) of a shape that share at least one edge. Its band T is the faces
//   of A or B within 3 rings (edge steps through faces of A or B) of the true A/B boundary. Two perturbations of
//   the truth on T:
//   - ragged: each face of T is a blotch seed with probability 0.15 (seeded per shape and pair), each seed takes A
//     or B with probability 1/2, and every face of T takes the label of the seed it is reached from first by a
//     breadth-first search inside T (seeds in face order; a face no seed reaches keeps its label);
//   - shifted: the faces of B within 2 rings of the boundary take A (A painted 2 rings too far).
//   Then smoothLabelBoundary(A, B) with the tool's band (3 rings) and change penalty (0.05), and the convex factor
//   S of its options (default grid 1 0.5 0.2 0.1; 1 = eq. 4.11 as the thesis writes it). The score is the
//   area-weighted share of T with its true label, before and after; a class's score is the mean over its pairs, a
//   half's the mean of its class means. The default S is the one with the highest dev mean after smoothing (Ant,
//   Chair, Cup, Hand, Octopus, Plier; the two perturbations averaged; ties to the larger S), reported on the
//   held-out half (docs/RESULTS.md, "Smoothing a boundary onto the crease between two parts").
//   Also the time of one smoothing on MESH subdivided twice (default bunny00.off of the CGAL demo data), five parts
//   by nearest seeded centroid as in partscope-bench-cleanup.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <functional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "bench_support.h"
#include "mesh/boundary_smoothing.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/shape_set.h"

using namespace partscope;
namespace fs = std::filesystem;

namespace {

const std::set<std::string> kDevClasses = {"Ant", "Chair", "Cup", "Hand", "Octopus", "Plier"};
constexpr int kBandRings = 3;
constexpr int kShiftRings = 2;
constexpr double kSeedProbability = 0.15;

// The ragged perturbation of the header: blotches of A and B grown from random seeds inside the band.
std::vector<int> ragged(const Mesh& m, const std::vector<int>& truth, const std::vector<int>& ring, int a, int b,
                        std::mt19937_64& rng) {
  const FaceAdjacency& adj = m.adjacency();
  std::bernoulli_distribution isSeed(kSeedProbability), takesA(0.5);
  std::vector<int> out = truth;
  std::vector<char> reached(out.size(), 0);
  std::deque<int> queue;
  for (int f = 0; f < m.numFaces(); ++f) {
    if (ring[f] == 0 || !isSeed(rng)) continue;
    out[f] = takesA(rng) ? a : b;
    reached[f] = 1;
    queue.push_back(f);
  }
  while (!queue.empty()) {
    const int f = queue.front();
    queue.pop_front();
    for (int e = adj.offsets[f]; e < adj.offsets[f + 1]; ++e) {
      const int g = adj.neighbours[e];
      if (ring[g] == 0 || reached[g]) continue;
      reached[g] = 1;
      out[g] = out[f];
      queue.push_back(g);
    }
  }
  return out;
}

// The shifted perturbation: B's faces within kShiftRings of the boundary take A.
std::vector<int> shifted(const std::vector<int>& truth, const std::vector<int>& ring, int a, int b) {
  std::vector<int> out = truth;
  for (std::size_t f = 0; f < out.size(); ++f)
    if (truth[f] == b && ring[f] > 0 && ring[f] <= kShiftRings) out[f] = a;
  return out;
}

// The area-weighted share of the band with its true label.
double bandAccuracy(const Mesh& m, const std::vector<int>& truth, const std::vector<int>& ring,
                    const std::vector<int>& labels) {
  return bench::bandShareRight(m, truth, labels, [&](int f) { return ring[static_cast<std::size_t>(f)] > 0; });
}

struct ClassScores {
  std::string name;
  // [perturbation][0 = before, 1 + s = after with scale s]
  std::vector<std::vector<bench::Tally>> score;
};

}  // namespace

int main(int argc, char** argv) {
  bench::DatasetBenchArgs args;
  std::vector<double> scales;
  const bool ok = bench::parseDatasetBenchArgs(argc, argv, args, [&](const std::string& name, const char* value) {
    if (name != "--scale") return false;
    scales.push_back(std::atof(value));
    return true;
  });
  if (!ok) return 1;
  if (scales.empty()) scales = {1.0, 0.5, 0.2, 0.1};
  for (double s : scales)
    if (!(s > 0.0 && s <= 1.0)) {
      std::fprintf(stderr, "--scale must be in (0, 1]\n");
      return 1;
    }
  const char* kPerturbation[2] = {"ragged", "shifted"};
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<ClassScores> classes;
  int pairs = 0;
  double smoothSeconds = 0.0;
  int smoothRuns = 0;
  for (const fs::path& dir : args.classes) {
    const ShapeSet set = bench::loadLabelledClass(dir);
    ClassScores cs{dir.filename().string(), std::vector<std::vector<bench::Tally>>(2)};
    for (auto& p : cs.score) p.resize(1 + scales.size());
    for (std::size_t si = 0; si < set.shapes.size(); ++si) {
      const ShapeEntry& e = set.shapes[si];
      if (!e.loaded || !e.labels) continue;
      const Mesh& m = e.mesh;
      const std::vector<int>& truth = e.labels->faceLabels;
      int unit = 0;
      for (const auto& [pair, length] : sharedBoundaryLengths(m, truth)) {
        const auto [a, b] = pair;
        ++pairs;
        const std::vector<int> ring =
            bench::ringsFromLabelBoundaries(m, truth, kBandRings, [a, b](int l) { return l == a || l == b; });
        std::mt19937_64 rng(1000003ULL * (si + 1) + 7919ULL * static_cast<unsigned>(++unit) +
                            std::hash<std::string>{}(cs.name) % 65536);
        const std::vector<int> perturbed[2] = {ragged(m, truth, ring, a, b, rng), shifted(truth, ring, a, b)};
        for (int p = 0; p < 2; ++p) {
          cs.score[p][0].add(bandAccuracy(m, truth, ring, perturbed[p]));
          for (std::size_t k = 0; k < scales.size(); ++k) {
            BoundarySmoothingOptions o;
            o.convexAngleScale = scales[k];
            const auto ts = std::chrono::steady_clock::now();
            const BoundarySmoothingResult r = smoothLabelBoundary(m, perturbed[p], a, b, o);
            smoothSeconds += bench::secondsSince(ts);
            ++smoothRuns;
            cs.score[p][1 + k].add(bandAccuracy(m, truth, ring, r.labels));
          }
        }
      }
    }
    classes.push_back(std::move(cs));
  }

  std::printf("share of the 3-ring band around each true boundary with its true label (%%), %d label pairs\n", pairs);
  for (int p = 0; p < 2; ++p) {
    std::printf("\n%s boundaries\n%-14s %6s %8s", kPerturbation[p], "class", "pairs", "before");
    for (double s : scales) std::printf("  s=%-5.2f", s);
    std::printf("\n");
    for (const ClassScores& c : classes) {
      std::printf("%-14s %6d %8.2f", (c.name + (kDevClasses.count(c.name) ? "*" : "")).c_str(), c.score[p][0].n,
                  100.0 * c.score[p][0].mean());
      for (std::size_t k = 0; k < scales.size(); ++k) std::printf("  %7.2f", 100.0 * c.score[p][1 + k].mean());
      std::printf("\n");
    }
  }
  // Half means (of class means), per perturbation and averaged over the two.
  auto halfMean = [&](int half, int p, std::size_t column) {
    double sum = 0.0;
    int n = 0;
    for (const ClassScores& c : classes) {
      const bool dev = kDevClasses.count(c.name) > 0;
      if ((half == 0 && !dev) || (half == 1 && dev) || c.score[p][column].n == 0) continue;
      sum += c.score[p][column].mean();
      ++n;
    }
    return n > 0 ? sum / n : 0.0;
  };
  std::printf("\n%-24s %8s", "half (class means)", "before");
  for (double s : scales) std::printf("  s=%-5.2f", s);
  std::printf("\n");
  for (int half = 0; half < 3; ++half)
    for (int p = 0; p < 3; ++p) {
      const std::string name = std::string(half == 0   ? "dev*"
                                           : half == 1 ? "held-out"
                                                       : "12 classes") +
                               ", " + (p < 2 ? kPerturbation[p] : "both");
      std::printf("%-24s", name.c_str());
      for (std::size_t column = 0; column <= scales.size(); ++column) {
        const double v =
            p < 2 ? halfMean(half, p, column) : 0.5 * (halfMean(half, 0, column) + halfMean(half, 1, column));
        std::printf(column == 0 ? " %8.2f" : "  %7.2f", 100.0 * v);
      }
      std::printf("\n");
    }
  std::size_t chosen = 0;
  for (std::size_t k = 1; k < scales.size(); ++k) {
    const double v = halfMean(0, 0, 1 + k) + halfMean(0, 1, 1 + k);
    const double best = halfMean(0, 0, 1 + chosen) + halfMean(0, 1, 1 + chosen);
    if (v > best || (v == best && scales[k] > scales[chosen])) chosen = k;
  }
  std::printf("\nrule (highest dev mean, both perturbations; ties to the larger s): s = %.2f\n", scales[chosen]);
  std::printf("%d smoothings, %.2f ms each on average; %.0f s in all\n", smoothRuns,
              1000.0 * smoothSeconds / std::max(1, smoothRuns), bench::secondsSince(t0));

  if (fs::exists(args.big)) {
    const Mesh fine = bench::subdivideMidpoints(bench::subdivideMidpoints(readMesh(args.big)));
    std::mt19937_64 rng(7);
    const std::vector<int> parts = bench::nearestCentroidParts(fine, 5, rng);
    fine.adjacency();  // built once, as the app has it when the mesh is open
    const int a = parts[0];
    const int b = longestBoundaryNeighbour(fine, parts, a);
    BoundarySmoothingResult r;
    const double ms = bench::medianMs([&] { r = smoothLabelBoundary(fine, parts, a, b); });
    std::printf("%s subdivided twice (%d faces, 5 parts), median of 3: one smoothing %.1f ms (%d band faces)\n",
                args.big.filename().string().c_str(), fine.numFaces(), ms, r.bandFaces);
  }
  return 0;
}
