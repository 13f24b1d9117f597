// partscope-bench-labeling: graph cuts with 5 labels on the dual graph of real meshes, timed
// against CGAL's published Boost-BK figures (Surface_mesh_segmentation manual, i7 3.2 GHz:
// 1,279 ms at 34,986 faces, 4,227 ms at 100,332 faces; Kolmogorov's maxflow 280 / 1,042 ms).
//
// Usage: partscope-bench-labeling [--runs N] [--noise S] [--lambda L] [--no-rebuild] [mesh.off[:4] ...]
//   ":4" subdivides the mesh 1-to-4 (edge midpoints) before the run, to reach ~100K faces.
//   Without meshes: man.off (34,986 faces) and mannequin-devil.off:4 (103,552) from the CGAL demo
//   data: $PARTSCOPE_CGAL_DATA, else build/cgal-data/data/meshes (unpacked at configure time),
//   else /tmp/cgal-data/data/meshes (tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C /tmp/cgal-data).
//
// Problem (thesis eqs. 4.9-4.11): unary D(u, l) = -log p(l | u) with p a softmax of
// -|c_u - m_l|^2 / sigma^2 + N(0, S^2) (S = --noise, default 1: a noisy classifier) over 5 random
// face centroids m_l (seeded), sigma = diagonal / 5; smoothness Potts with
// w_uv = L * -log(theta_uv / pi) * len_uv / mean len (L = --lambda, default 0.3), theta = the mesh's
// dihedral (angle between normals) clamped to [1e-3, pi], so cutting across a flat region costs most.
// "rebuild" re-creates a CGAL-style adjacency_list<listS, vecS, directedS> per move with the same
// construction; it isolates what reusing the CSR network saves on this machine.
#include <algorithm>
// Boost's adjacency_list edge iterator trips GCC 12's -Wmaybe-uninitialized (a false positive).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#pragma GCC diagnostic pop
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "bench_support.h"
#include "labeling/graph_labeling.h"
#include "mesh/mesh_io.h"

using namespace partscope;

namespace {

LabelingProblem makeProblem(const Mesh& mesh, int numLabels, std::uint64_t seed, double noise, double lambda) {
  LabelingProblem p;
  p.numNodes = mesh.numFaces();
  p.numLabels = numLabels;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> pick(0, mesh.numFaces() - 1);
  std::normal_distribution<double> gauss(0.0, noise);
  std::vector<Eigen::Vector3d> centres;
  for (int l = 0; l < numLabels; ++l) centres.push_back(mesh.faceCentroids().row(pick(rng)).transpose());
  const double sigma2 = std::pow(mesh.boundingDiagonal() / 5.0, 2);
  p.unary.resize(p.numNodes, numLabels);
  for (int u = 0; u < p.numNodes; ++u) {
    const Eigen::Vector3d c = mesh.faceCentroids().row(u).transpose();
    Eigen::VectorXd logit(numLabels);
    for (int l = 0; l < numLabels; ++l) logit[l] = -(c - centres[l]).squaredNorm() / sigma2 + gauss(rng);
    const double m = logit.maxCoeff();
    const double lse = m + std::log((logit.array() - m).exp().sum());
    for (int l = 0; l < numLabels; ++l) p.unary(u, l) = lse - logit[l];  // -log softmax
  }
  const FaceAdjacency& adj = mesh.adjacency();
  constexpr double kPi = 3.14159265358979323846;
  // Lengths in units of the mean shared-edge length, so lambda means the same on every mesh.
  double meanLength = 0.0;
  for (double len : adj.edgeLength) meanLength += len;
  meanLength = adj.edgeLength.empty() ? 1.0 : meanLength / adj.edgeLength.size();
  for (int f = 0; f < mesh.numFaces(); ++f)
    for (int i = adj.offsets[f]; i < adj.offsets[f + 1]; ++i) {
      const int g = adj.neighbours[i];
      if (g <= f) continue;
      const double theta = std::clamp(adj.dihedral[i], 1e-3, kPi);
      p.edgeU.push_back(f);
      p.edgeV.push_back(g);
      p.edgeWeight.push_back(lambda * -std::log(theta / kPi) * adj.edgeLength[i] / meanLength);
    }
  return p;
}

// Reference: expansion with the flow graph rebuilt per move (CGAL's Boost back-end style; no
// auxiliary vertices so only the rebuild differs).
std::vector<int> expansionRebuild(const LabelingProblem& p, int cycles) {
  using Traits = boost::adjacency_list_traits<boost::listS, boost::vecS, boost::directedS>;
  using Graph = boost::adjacency_list<
      boost::listS, boost::vecS, boost::directedS,
      boost::property<boost::vertex_color_t, boost::default_color_type,
                      boost::property<boost::vertex_distance_t, long,
                                      boost::property<boost::vertex_predecessor_t, Traits::edge_descriptor>>>,
      boost::property<boost::edge_capacity_t, double,
                      boost::property<boost::edge_residual_capacity_t, double,
                                      boost::property<boost::edge_reverse_t, Traits::edge_descriptor>>>>;
  std::vector<int> labels(p.numNodes);
  for (int u = 0; u < p.numNodes; ++u) p.unary.row(u).minCoeff(&labels[u]);
  double energy = labelingEnergy(p, labels);
  for (int cycle = 0; cycle < cycles; ++cycle) {
    bool changed = false;
    for (int alpha = 0; alpha < p.numLabels; ++alpha) {
      Graph g(p.numNodes + 2);
      const int s = p.numNodes, t = p.numNodes + 1;
      auto cap = boost::get(boost::edge_capacity, g);
      auto rev = boost::get(boost::edge_reverse, g);
      auto addPair = [&](int a, int b, double ab, double ba) {
        auto e1 = boost::add_edge(a, b, g).first, e2 = boost::add_edge(b, a, g).first;
        cap[e1] = ab;
        cap[e2] = ba;
        rev[e1] = e2;
        rev[e2] = e1;
      };
      std::vector<double> c0(p.numNodes, 0.0), c1(p.numNodes, 0.0);
      for (int u = 0; u < p.numNodes; ++u)
        if (labels[u] != alpha) c0[u] = p.unary(u, labels[u]), c1[u] = p.unary(u, alpha);
      for (std::size_t k = 0; k < p.edgeU.size(); ++k) {
        const int u = p.edgeU[k], v = p.edgeV[k];
        const double w = p.edgeWeight[k];
        const int lu = labels[u], lv = labels[v];
        if (lu == alpha && lv == alpha) continue;
        if (lu == alpha) {
          c0[v] += w * (lv != alpha);
        } else if (lv == alpha) {
          c0[u] += w * (lu != alpha);
        } else {
          const double A = w * (lu != lv), B = w, C = w;
          c0[u] += A;
          c1[u] += C;
          c1[v] -= C;
          addPair(u, v, std::max(0.0, B + C - A), 0.0);
        }
      }
      for (int u = 0; u < p.numNodes; ++u) {
        const double base = std::min(c0[u], c1[u]);
        addPair(s, u, c1[u] - base, 0.0);
        addPair(u, t, c0[u] - base, 0.0);
      }
      boost::boykov_kolmogorov_max_flow(g, s, t);
      auto color = boost::get(boost::vertex_color, g);
      std::vector<int> next = labels;
      for (int u = 0; u < p.numNodes; ++u)
        if (color[u] != boost::black_color) next[u] = alpha;
      const double e = labelingEnergy(p, next);
      if (e < energy) {
        energy = e;
        labels.swap(next);
        changed = true;
      }
    }
    if (!changed) break;
  }
  return labels;
}

struct Timing {
  double wallMs = 0.0;  // median wall-clock time
  double cpuMs = 0.0;   // median process CPU time: the labeling is single-threaded, so on a machine
                        // shared with other jobs this is the figure closer to an idle-machine run
};

template <typename F>
Timing medianMs(int runs, F&& f) {
  std::vector<double> wall, cpu;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    f();
    cpu.push_back(1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC);
    wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 3;
  bool rebuild = true;
  double noise = 1.0, lambda = 0.3;
  std::vector<std::string> specs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc)
      runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--noise" && i + 1 < argc)
      noise = std::atof(argv[++i]);
    else if (a == "--lambda" && i + 1 < argc)
      lambda = std::atof(argv[++i]);
    else if (a == "--no-rebuild")
      rebuild = false;
    else
      specs.push_back(a);
  }
  if (specs.empty()) {
    // $PARTSCOPE_CGAL_DATA, else the build folder's unpacked copy (tests/core/CMakeLists.txt
    // unpacks it at configure time), else /tmp/cgal-data/data/meshes.
    std::filesystem::path dir = "/tmp/cgal-data/data/meshes";
#ifdef PARTSCOPE_CGAL_DATA
    if (std::filesystem::is_directory(PARTSCOPE_CGAL_DATA)) dir = PARTSCOPE_CGAL_DATA;
#endif
    if (const char* env = std::getenv("PARTSCOPE_CGAL_DATA")) dir = env;
    specs = {(dir / "man.off").string(), (dir / "mannequin-devil.off").string() + ":4"};
  }
  std::printf("times: median of %d runs, wall ms / CPU ms; moved = faces not at their unary argmin\n", runs);
  std::printf("%-22s %7s %7s | %15s %3s %10s %10s %6s | %15s %3s %10s | %15s\n", "mesh", "faces", "edges", "expansion",
              "cyc", "E initial", "E expand", "moved", "swap", "cyc", "E swap", "rebuild/move");
  for (const std::string& spec : specs) {
    std::string path = spec;
    bool sub = false;
    if (path.size() > 2 && path.substr(path.size() - 2) == ":4") {
      sub = true;
      path.resize(path.size() - 2);
    }
    if (!std::filesystem::exists(path)) {
      std::printf("%s: not found (unpack the CGAL demo data, see the header)\n", path.c_str());
      continue;
    }
    Mesh mesh = readMesh(path);
    if (sub) mesh = bench::subdivideMidpoints(mesh);
    const LabelingProblem p = makeProblem(mesh, 5, 42, noise, lambda);
    GraphLabelingResult exp, swp;
    const Timing expMs = medianMs(runs, [&] { exp = alphaExpansion(p); });
    const Timing swapMs = medianMs(runs, [&] { swp = alphaBetaSwap(p); });
    Timing rebuildMs;
    if (rebuild) {
      std::vector<int> ref;
      rebuildMs = medianMs(runs, [&] { ref = expansionRebuild(p, 20); });
      if (std::abs(labelingEnergy(p, ref) - exp.energy) > 1e-6 * std::abs(exp.energy))
        std::printf("  note: rebuild reference reached E = %.6f\n", labelingEnergy(p, ref));
    }
    int changed = 0;  // faces whose label differs from the unary argmin (how much smoothing did)
    for (int u = 0; u < p.numNodes; ++u) {
      int best = 0;
      p.unary.row(u).minCoeff(&best);
      changed += exp.labels[u] != best;
    }
    std::printf("%-22s %7d %7zu | %7.1f/%7.1f %3d %10.1f %10.1f %6d | %7.1f/%7.1f %3d %10.1f | %7.1f/%7.1f\n",
                std::filesystem::path(path).filename().string().append(sub ? ":4" : "").c_str(), p.numNodes,
                p.edgeU.size(), expMs.wallMs, expMs.cpuMs, exp.cycles, exp.initialEnergy, exp.energy, changed,
                swapMs.wallMs, swapMs.cpuMs, swp.cycles, swp.energy, rebuildMs.wallMs, rebuildMs.cpuMs);
  }
  std::printf(
      "CGAL published (i7 3.2 GHz, 5 clusters): Boost BK 1,279 ms @ 34,986 faces, 4,227 ms @ 100,332;\n"
      "Kolmogorov maxflow 280 ms / 1,042 ms.\n");
  return 0;
}
