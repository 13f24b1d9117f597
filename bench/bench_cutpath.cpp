// partscope-bench-cutpath: cutting a part out along a path through a few clicks (core/mesh/cut_path.h: the app's Cut
// tool, `partscope-cli cut-label`) on the ground truth of the 240 labelled meshes of ../shared/data/labeledDb, and
// the time of one cut on a 1.2M-face mesh.
//
// Usage: partscope-bench-cutpath [--data DIR] [--big MESH] [--concavity A ...] [--clicks K ...] [--jitter PERCENT]
//   A unit is a piece of a ground-truth part (faces of one label joined by edges) that is under half of the surface
//   and whose boundary with the rest of the surface is one closed loop of edges (a finger, a leg, a handle's end;
//   not a torso with four limbs, not a part that reaches a hole). A simulated user clicks K points of that loop at
//   equal arc-length spacing (starting at its vertex of smallest id), exactly on it, or each click moved to a random
//   vertex within PERCENT of the mesh's diagonal of it (default 1, seeded: a hand that misses by a few pixels). The
//   closed path through the clicks (cutPathThrough) then cuts the surface, the faces on the piece's side
//   (facesInsideCut from the piece's face farthest from its boundary, labels not used: a mesh painted from nothing)
//   are the cut-out region, and the score is its IoU with the piece, area-weighted. Per concavity weight (default
//   0 2 4 8 16 32; 0 is the shortest path along the edges) and K (default 3 4 6 8): the mean IoU per class and over
//   the classes, and the share of cuts with IoU >= 0.95.
//   The default concavity of cut_path.h was chosen as the best mean over the dev-half classes (Ant, Chair, Cup, Hand,
//   Octopus, Plier; the split of the co-segmentation's candidates) with jittered clicks and K = 4, and is reported
//   on the held-out half (docs/RESULTS.md, "Cutting along a path").
//   Also the time of building the cut graph and of one closed cut through 4 clicks on MESH subdivided twice
//   (default bunny00.off of the CGAL demo data).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "bench_support.h"
#include "mesh/cut_path.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/shape_set.h"
#include "util/errors.h"

using namespace partscope;
namespace fs = std::filesystem;

namespace {

const std::set<std::string> kDevClasses = {"Ant", "Chair", "Cup", "Hand", "Octopus", "Plier"};

struct Unit {
  std::vector<char> inPiece;  // per face
  double area = 0.0;
  std::vector<int> loop;  // boundary vertices in order, closed implicitly
  int seed = -1;          // the piece's face farthest (in rings) from its boundary
};

// The pieces of the truth whose boundary is one closed loop (see the header comment).
std::vector<Unit> singleLoopPieces(const Mesh& m, const std::vector<int>& labels) {
  const int nf = m.numFaces();
  const FaceAdjacency& adj = m.adjacency();
  const auto& F = m.faces();
  // Faces per undirected edge, to tell interior, boundary and non-manifold edges apart.
  std::map<std::pair<int, int>, int> facesOfEdge;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) ++facesOfEdge[std::minmax(F(f, k), F(f, (k + 1) % 3))];
  std::vector<char> visited(static_cast<std::size_t>(nf), 0);
  std::vector<Unit> units;
  for (int s = 0; s < nf; ++s) {
    if (visited[s] || labels[s] == kUnlabelled) continue;
    Unit u;
    u.inPiece.assign(static_cast<std::size_t>(nf), 0);
    std::vector<int> faces = {s}, stack = {s};
    visited[s] = 1;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int e = adj.offsets[f]; e < adj.offsets[f + 1]; ++e) {
        const int g = adj.neighbours[e];
        if (!visited[g] && labels[g] == labels[s]) {
          visited[g] = 1;
          faces.push_back(g);
          stack.push_back(g);
        }
      }
    }
    for (int f : faces) {
      u.inPiece[f] = 1;
      u.area += m.faceAreas()[f];
    }
    if (u.area >= 0.5 * m.totalArea()) continue;
    // Boundary edges: edges of the piece used by one face of it and one other face.
    std::map<std::pair<int, int>, int> inside;
    for (int f : faces)
      for (int k = 0; k < 3; ++k) ++inside[std::minmax(F(f, k), F(f, (k + 1) % 3))];
    bool usable = true;
    std::map<int, std::vector<int>> next;
    for (const auto& [edge, count] : inside) {
      const int total = facesOfEdge[edge];
      if (count == 1 && total == 2) {
        next[edge.first].push_back(edge.second);
        next[edge.second].push_back(edge.first);
      } else if (count == 1 || total > 2) {
        usable = false;  // a hole's edge or a non-manifold edge
      }
    }
    if (!usable || next.empty()) continue;
    for (const auto& [v, ns] : next)
      if (ns.size() != 2) usable = false;
    if (!usable) continue;
    // Walk the loop from its smallest vertex; it must visit every boundary vertex.
    std::vector<int> loop = {next.begin()->first};
    int prev = -1;
    while (true) {
      const auto& ns = next[loop.back()];
      const int to = ns[0] != prev ? ns[0] : ns[1];
      prev = loop.back();
      if (to == loop.front()) break;
      loop.push_back(to);
      if (loop.size() > next.size()) break;
    }
    if (loop.size() != next.size() || loop.size() < 6) continue;
    // The seed: the face of the piece farthest in rings from the faces next to its boundary.
    std::vector<int> ring(static_cast<std::size_t>(nf), -1);
    std::deque<int> queue;
    for (int f : faces)
      for (int e = adj.offsets[f]; e < adj.offsets[f + 1]; ++e)
        if (!u.inPiece[adj.neighbours[e]]) {
          ring[f] = 0;
          queue.push_back(f);
          break;
        }
    int seed = faces.front();
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop_front();
      seed = f;
      for (int e = adj.offsets[f]; e < adj.offsets[f + 1]; ++e) {
        const int g = adj.neighbours[e];
        if (u.inPiece[g] && ring[g] < 0) {
          ring[g] = ring[f] + 1;
          queue.push_back(g);
        }
      }
    }
    u.loop = std::move(loop);
    u.seed = seed;
    units.push_back(std::move(u));
  }
  return units;
}

// K vertices of the loop at equal arc-length spacing from its first vertex.
std::vector<int> clicksOnLoop(const Mesh& m, const std::vector<int>& loop, int k) {
  std::vector<double> at = {0.0};
  for (std::size_t i = 1; i <= loop.size(); ++i)
    at.push_back(at.back() + (m.vertex(loop[i % loop.size()]) - m.vertex(loop[i - 1])).norm());
  std::vector<int> clicks;
  std::size_t j = 0;
  for (int c = 0; c < k; ++c) {
    const double target = at.back() * c / k;
    while (j + 1 < loop.size() && at[j + 1] <= target) ++j;
    clicks.push_back(loop[j]);
  }
  return clicks;
}

// A random vertex within `radius` (in space) of v, reached through vertices that are all within it.
int jittered(const std::vector<std::vector<int>>& neighbours, const Mesh& m, int v, double radius, std::mt19937& rng) {
  std::vector<int> ball = {v}, stack = {v};
  std::set<int> seen = {v};
  while (!stack.empty()) {
    const int a = stack.back();
    stack.pop_back();
    for (int b : neighbours[a])
      if (!seen.count(b) && (m.vertex(b) - m.vertex(v)).norm() <= radius) {
        seen.insert(b);
        ball.push_back(b);
        stack.push_back(b);
      }
  }
  std::sort(ball.begin(), ball.end());
  return ball[std::uniform_int_distribution<std::size_t>(0, ball.size() - 1)(rng)];
}

double iou(const Mesh& m, const Unit& u, const std::vector<int>& region) {
  double inter = 0.0, area = 0.0;
  for (int f : region) {
    area += m.faceAreas()[f];
    if (u.inPiece[f]) inter += m.faceAreas()[f];
  }
  return inter / (area + u.area - inter);
}

}  // namespace

int main(int argc, char** argv) {
  bench::DatasetBenchArgs args;
  std::vector<double> weights;
  std::vector<int> clickCounts;
  double jitterPercent = 1.0;
  const bool ok = bench::parseDatasetBenchArgs(argc, argv, args, [&](const std::string& name, const char* value) {
    if (name == "--concavity") {
      weights.push_back(std::max(0.0, std::atof(value)));
    } else if (name == "--clicks") {
      clickCounts.push_back(std::max(3, std::atoi(value)));
    } else if (name == "--jitter") {
      jitterPercent = std::max(0.0, std::atof(value));
    } else {
      return false;
    }
    return true;
  });
  if (!ok) return 1;
  if (weights.empty()) weights = {0, 2, 4, 8, 16, 32};
  if (clickCounts.empty()) clickCounts = {3, 4, 6, 8};

  // score[jitter][weight][clicks][class] = tally of the class's cuts.
  const int nw = static_cast<int>(weights.size()), nk = static_cast<int>(clickCounts.size());
  std::vector<std::string> classNames;
  std::vector<int> unitsPerClass;
  std::vector<std::vector<std::vector<std::vector<bench::Tally>>>> score(
      2, std::vector<std::vector<std::vector<bench::Tally>>>(nw, std::vector<std::vector<bench::Tally>>(nk)));
  double cutSeconds = 0.0;
  int cuts = 0;
  for (const fs::path& dir : args.classes) {
    classNames.push_back(dir.filename().string());
    for (auto& j : score)
      for (auto& w : j)
        for (auto& k : w) k.emplace_back();
    const ShapeSet set = bench::loadLabelledClass(dir);
    int units = 0;
    for (const ShapeEntry& e : set.shapes) {
      if (!e.loaded || !e.labels) continue;
      const Mesh& m = e.mesh;
      const std::vector<Unit> pieces = singleLoopPieces(m, e.labels->faceLabels);
      units += static_cast<int>(pieces.size());
      std::vector<std::vector<int>> neighbours(static_cast<std::size_t>(m.numVertices()));
      for (int f = 0; f < m.numFaces(); ++f)
        for (int k = 0; k < 3; ++k) {
          neighbours[m.faces()(f, k)].push_back(m.faces()(f, (k + 1) % 3));
          neighbours[m.faces()(f, (k + 1) % 3)].push_back(m.faces()(f, k));
        }
      for (int wi = 0; wi < nw; ++wi) {
        const CutGraph graph(m, CutPathOptions{weights[wi]});
        for (int ki = 0; ki < nk; ++ki) {
          // The same jittered clicks for every weight: the generator restarts per shape and K.
          std::mt19937 rng(static_cast<unsigned>(1000 * clickCounts[ki] + m.numFaces()));
          for (const Unit& u : pieces) {
            const std::vector<int> exact = clicksOnLoop(m, u.loop, clickCounts[ki]);
            std::vector<int> moved;
            for (int c : exact)
              moved.push_back(jittered(neighbours, m, c, jitterPercent / 100.0 * m.boundingDiagonal(), rng));
            for (int j = 0; j < 2; ++j) {
              const auto t0 = std::chrono::steady_clock::now();
              double s = 0.0;
              try {
                s = iou(m, u, facesInsideCut(m, cutPathThrough(graph, j == 0 ? exact : moved, true), u.seed));
              } catch (const InvalidInput&) {
                s = 0.0;  // clicks that collapse to fewer than 3 vertices: no cut
              }
              cutSeconds += bench::secondsSince(t0);
              ++cuts;
              score[j][wi][ki].back().add(s);
            }
          }
        }
      }
    }
    unitsPerClass.push_back(units);
    std::fprintf(stderr, "%s: %d units\n", classNames.back().c_str(), units);
  }

  for (int j = 0; j < 2; ++j) {
    for (int ki = 0; ki < nk; ++ki) {
      std::printf("%s clicks, K = %d: mean IoU of the cut-out region with the piece (%%)\n",
                  j == 0 ? "exact" : "jittered", clickCounts[ki]);
      std::printf("%-10s %6s", "class", "units");
      for (double w : weights) std::printf(" %8s%-4g", "conc. ", w);
      std::printf("\n");
      for (std::size_t c = 0; c < classNames.size(); ++c) {
        std::printf("%-10s %6d", (classNames[c] + (kDevClasses.count(classNames[c]) ? "*" : "")).c_str(),
                    unitsPerClass[c]);
        for (int wi = 0; wi < nw; ++wi) std::printf(" %12.1f", 100.0 * score[j][wi][ki][c].mean());
        std::printf("\n");
      }
      for (int half = 0; half < 3; ++half) {
        std::printf("%-17s", half == 0 ? "dev half*" : half == 1 ? "held-out half" : "12 classes");
        for (int wi = 0; wi < nw; ++wi) {
          double sum = 0.0;
          int n = 0, good = 0, all = 0;
          for (std::size_t c = 0; c < classNames.size(); ++c) {
            const bool dev = kDevClasses.count(classNames[c]) > 0;
            if ((half == 0 && !dev) || (half == 1 && dev) || score[j][wi][ki][c].n == 0) continue;
            sum += score[j][wi][ki][c].mean();
            ++n;
            good += score[j][wi][ki][c].atLeast95;
            all += score[j][wi][ki][c].n;
          }
          std::printf(" %6.2f (%3.0f%%)", n ? 100.0 * sum / n : 0.0, all ? 100.0 * good / all : 0.0);
        }
        std::printf("\n");
      }
      std::printf("(class means averaged; in brackets the share of cuts with IoU >= 0.95)\n\n");
    }
  }
  std::printf("%d cuts, %.2f ms per cut (path and region)\n", cuts, 1000.0 * cutSeconds / std::max(1, cuts));

  if (fs::exists(args.big)) {
    const Mesh fine = bench::subdivideMidpoints(bench::subdivideMidpoints(readMesh(args.big)));
    fine.adjacency();  // built once, as the app has it when the mesh is open
    std::unique_ptr<CutGraph> graph;
    const double build = bench::medianMs([&] { graph = std::make_unique<CutGraph>(fine); });
    // Four clicks around the middle of the shape: the vertices nearest four points of a ring about its centre.
    const Eigen::Vector3d lo = fine.boundsMin(), hi = fine.boundsMax(), mid = (lo + hi) / 2;
    std::vector<int> clicks;
    for (int c = 0; c < 4; ++c) {
      Eigen::Vector3d p = mid;
      p.x() += 0.5 * (hi.x() - lo.x()) * std::cos(c * M_PI / 2);
      p.z() += 0.5 * (hi.z() - lo.z()) * std::sin(c * M_PI / 2);
      int best = 0;
      for (int v = 1; v < fine.numVertices(); ++v)
        if ((fine.vertex(v) - p).squaredNorm() < (fine.vertex(best) - p).squaredNorm()) best = v;
      clicks.push_back(best);
    }
    std::vector<int> path, region;
    const double cut = bench::medianMs([&] { path = cutPathThrough(*graph, clicks, true); });
    const double fill = bench::medianMs([&] { region = facesInsideCut(fine, path, 0); });
    std::printf(
        "%s subdivided twice (%d faces), median of 3: cut graph %.0f ms, closed path through 4 clicks %.0f ms (%zu "
        "vertices), region %.0f ms (%zu faces)\n",
        args.big.filename().string().c_str(), fine.numFaces(), build, cut, path.size(), fill, region.size());
  }
  return 0;
}
