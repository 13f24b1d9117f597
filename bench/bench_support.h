#pragma once
// Shared by the benchmarks: the midpoint subdivision that turns a real mesh into a larger one with
// the same shape (partscope-bench-read, -labeling, -cleanup), the class folders of a labelled dataset, and a
// running mean of per-shape scores (partscope-bench-transfer, -mirror).
#include <algorithm>
#include <chrono>
#include <deque>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/shape_set.h"

namespace partscope::bench {

// Wall-clock seconds since `since`.
inline double secondsSince(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// The median wall time of `runs` calls of run, in milliseconds.
inline double medianMs(const std::function<void()>& run, int runs = 3) {
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    run();
    ms.push_back(1000.0 * secondsSince(t0));
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

// Per-shape scores in [0, 1] (and, when given, the seconds each took): their mean, the worst, how many reach 0.95.
struct Tally {
  double sum = 0.0, worst = 1.0, seconds = 0.0;
  int n = 0, atLeast95 = 0;
  void add(double v, double s = 0.0) {
    sum += v;
    worst = std::min(worst, v);
    seconds += s;
    atLeast95 += v >= 0.95;
    ++n;
  }
  // Another tally's scores as well (a class's into the whole set's).
  void add(const Tally& o) {
    sum += o.sum;
    worst = std::min(worst, o.worst);
    seconds += o.seconds;
    atLeast95 += o.atLeast95;
    n += o.n;
  }
  double mean() const { return n > 0 ? sum / n : 0.0; }
};

// The sub-folders of a dataset folder such as labeledDb (one per class), sorted by name; empty when `data` is not a
// folder.
inline std::vector<std::filesystem::path> classFolders(const std::filesystem::path& data) {
  std::vector<std::filesystem::path> classes;
  std::error_code ec;
  if (!std::filesystem::is_directory(data, ec)) return classes;
  for (const auto& e : std::filesystem::directory_iterator(data, ec))
    if (e.is_directory()) classes.push_back(e.path());
  std::sort(classes.begin(), classes.end());
  return classes;
}

// The command line of the benchmarks over a labelled dataset (partscope-bench-growth, -mirror, -transfer): "--data
// DIR" (the dataset: class folders of labelled shapes), "--big MESH" (the large mesh timed at the end) and the
// benchmark's own "--NAME VALUE" options, given to `other`, which returns false for a name it does not take. Sets
// classes to the class folders of data. Prints the problem and returns false for an unknown option or a dataset
// without class folders. The defaults: ../shared/data/labeledDb and the CGAL demo data's bunny00.off (the folders
// partscope_add_bench in bench/CMakeLists.txt gives every benchmark).
struct DatasetBenchArgs {
  std::filesystem::path data = std::filesystem::path(PARTSCOPE_SHARED_DATA) / "labeledDb";
  std::filesystem::path big = std::filesystem::path(PARTSCOPE_CGAL_DATA) / "bunny00.off";
  std::vector<std::filesystem::path> classes;
};
inline bool parseDatasetBenchArgs(int argc, char** argv, DatasetBenchArgs& args,
                                  const std::function<bool(const std::string&, const char*)>& other = {}) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--data") {
      args.data = argv[i + 1];
    } else if (a == "--big") {
      args.big = argv[i + 1];
    } else if (!other || !other(a, argv[i + 1])) {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return false;
    }
  }
  args.classes = classFolders(args.data);
  if (args.classes.empty()) {
    std::fprintf(stderr, "no labelled data at %s\n", args.data.string().c_str());
    return false;
  }
  return true;
}

// A class folder of a labelled dataset as it is: every shape with its own label file, names not mapped to a shared
// vocabulary (each benchmark scores a shape against its own truth).
inline ShapeSet loadLabelledClass(const std::filesystem::path& dir) {
  ShapeSetOptions options;
  options.remapToVocabulary = false;
  return loadShapeSet(dir, options);
}

// Each face the part (0 .. parts - 1) of the nearest of `parts` face centroids drawn from rng (uniformly over the
// faces, in order): a labelling with straight boundaries on any mesh (partscope-bench-cleanup, -growth).
template <typename Rng>
std::vector<int> nearestCentroidParts(const Mesh& mesh, int parts, Rng& rng) {
  const int F = mesh.numFaces();
  std::uniform_int_distribution<int> anyFace(0, F - 1);
  std::vector<Eigen::Vector3d> centres;
  for (int l = 0; l < parts; ++l) centres.push_back(mesh.faceCentroids().row(anyFace(rng)).transpose());
  std::vector<int> labels(static_cast<std::size_t>(F));
  for (int f = 0; f < F; ++f) {
    double best = std::numeric_limits<double>::infinity();
    for (int l = 0; l < parts; ++l) {
      const double d = (mesh.faceCentroids().row(f).transpose() - centres[static_cast<std::size_t>(l)]).squaredNorm();
      if (d < best) {
        best = d;
        labels[static_cast<std::size_t>(f)] = l;
      }
    }
  }
  return labels;
}

// Per face, its distance in rings of faces from the boundaries between labels: 1 for a face with `admit(label)`
// whose neighbour has another label with `admit`, then breadth-first through the faces with `admit(label)`, up to
// maxRings; 0 for every other face (partscope-bench-growth: every labelled face; -smoothing: one pair of labels).
template <class Admit>
std::vector<int> ringsFromLabelBoundaries(const Mesh& m, const std::vector<int>& labels, int maxRings, Admit admit) {
  const FaceAdjacency& adj = m.adjacency();
  std::vector<int> ring(static_cast<std::size_t>(m.numFaces()), 0);
  std::deque<int> queue;
  for (int f = 0; f < m.numFaces(); ++f) {
    if (!admit(labels[f])) continue;
    for (int e = adj.offsets[f]; e < adj.offsets[f + 1]; ++e) {
      const int g = adj.neighbours[e];
      if (admit(labels[g]) && labels[g] != labels[f]) {
        ring[f] = 1;
        queue.push_back(f);
        break;
      }
    }
  }
  while (!queue.empty()) {
    const int f = queue.front();
    queue.pop_front();
    if (ring[f] >= maxRings) continue;
    for (int e = adj.offsets[f]; e < adj.offsets[f + 1]; ++e) {
      const int g = adj.neighbours[e];
      if (ring[g] > 0 || !admit(labels[g])) continue;
      ring[g] = ring[f] + 1;
      queue.push_back(g);
    }
  }
  return ring;
}

// The area-weighted share of the faces with inBand(f) and a labelled truth that carry their true label in `labels`;
// 1 when there is none (partscope-bench-growth: the erased band; -smoothing: the band around one boundary).
template <class InBand>
double bandShareRight(const Mesh& m, const std::vector<int>& truth, const std::vector<int>& labels, InBand inBand) {
  double same = 0.0, total = 0.0;
  for (int f = 0; f < m.numFaces(); ++f) {
    const std::size_t i = static_cast<std::size_t>(f);
    if (!inBand(f) || truth[i] < 0) continue;
    total += m.faceAreas()[f];
    if (labels[i] == truth[i]) same += m.faceAreas()[f];
  }
  return total > 0.0 ? same / total : 1.0;
}

// Midpoint subdivision: each edge gets one new vertex, each triangle becomes 4 (face order:
// the 4 children of face i are faces 4i..4i+3).
inline Mesh subdivideMidpoints(const Mesh& m) {
  const auto& V = m.vertices();
  const auto& F = m.faces();
  std::unordered_map<std::uint64_t, int> mid;
  mid.reserve(static_cast<std::size_t>(m.numFaces()) * 2);
  std::vector<double> pos(V.data(), V.data() + V.size());
  auto midpoint = [&](int a, int b) {
    const std::uint64_t key =
        (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
    const auto [it, added] = mid.try_emplace(key, static_cast<int>(pos.size() / 3));
    if (added)
      for (int k = 0; k < 3; ++k) pos.push_back(0.5 * (V(a, k) + V(b, k)));
    return it->second;
  };
  Mesh::Faces G(m.numFaces() * 4, 3);
  for (int f = 0; f < m.numFaces(); ++f) {
    const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
    const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    G.row(4 * f + 0) << a, ab, ca;
    G.row(4 * f + 1) << ab, b, bc;
    G.row(4 * f + 2) << ca, bc, c;
    G.row(4 * f + 3) << ab, bc, ca;
  }
  Mesh::Vertices W(static_cast<Eigen::Index>(pos.size() / 3), 3);
  std::copy(pos.begin(), pos.end(), W.data());
  return Mesh(std::move(W), std::move(G), {}, m.name());
}

}  // namespace partscope::bench
