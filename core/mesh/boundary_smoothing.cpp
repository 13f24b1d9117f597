#include "mesh/boundary_smoothing.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "labeling/graph_labeling.h"
#include "mesh/shape_set.h"
#include "util/errors.h"

namespace partscope {
namespace {

void checkOptions(const BoundarySmoothingOptions& options, const std::string& who) {
  if (options.bandRings < 1) throw InvalidInput(who + ": bandRings must be >= 1");
  if (!(options.changePenalty >= 0) || !std::isfinite(options.changePenalty))
    throw InvalidInput(who + ": changePenalty must be finite and >= 0");
  if (!(options.minDihedral > 0) || !(options.minDihedral <= std::numbers::pi))
    throw InvalidInput(who + ": minDihedral must be in (0, pi]");
  if (!(options.convexAngleScale > 0) || !(options.convexAngleScale <= 1))
    throw InvalidInput(who + ": convexAngleScale must be in (0, 1]");
}

}  // namespace

std::map<std::pair<int, int>, double> sharedBoundaryLengths(const Mesh& mesh, const std::vector<int>& faceLabels) {
  const int n = mesh.numFaces();
  if (static_cast<int>(faceLabels.size()) != n)
    throw InvalidInput("sharedBoundaryLengths: " + std::to_string(faceLabels.size()) + " labels for " +
                       std::to_string(n) + " faces");
  const FaceAdjacency& adj = mesh.adjacency();
  std::map<std::pair<int, int>, double> shared;  // each undirected edge once: from the face of the smaller label
  for (int f = 0; f < n; ++f)
    for (int k = adj.offsets[f]; k < adj.offsets[f + 1]; ++k) {
      const int a = faceLabels[static_cast<std::size_t>(f)];
      const int b = faceLabels[static_cast<std::size_t>(adj.neighbours[static_cast<std::size_t>(k)])];
      if (a >= 0 && b >= 0 && a < b) shared[{a, b}] += adj.edgeLength[static_cast<std::size_t>(k)];
    }
  return shared;
}

int longestBoundaryNeighbour(const Mesh& mesh, const std::vector<int>& faceLabels, int label) {
  if (static_cast<int>(faceLabels.size()) != mesh.numFaces())
    throw InvalidInput("longestBoundaryNeighbour: " + std::to_string(faceLabels.size()) + " labels for " +
                       std::to_string(mesh.numFaces()) + " faces");
  if (label < 0) return -1;
  int best = -1;
  double bestLength = 0.0;
  // The map's order meets label's neighbours in increasing id ((x, label) for x < label, then (label, y)), so the
  // strict comparison keeps the smaller id on ties.
  for (const auto& [pair, length] : sharedBoundaryLengths(mesh, faceLabels)) {
    const int other = pair.first == label ? pair.second : pair.second == label ? pair.first : -1;
    if (other < 0) continue;
    if (length > bestLength) {
      best = other;
      bestLength = length;
    }
  }
  return best;
}

BoundarySmoothingResult smoothLabelBoundary(const Mesh& mesh, const std::vector<int>& faceLabels, int labelA,
                                            int labelB, const BoundarySmoothingOptions& options,
                                            const RunControl& control) {
  const int n = mesh.numFaces();
  if (static_cast<int>(faceLabels.size()) != n)
    throw InvalidInput("smoothLabelBoundary: " + std::to_string(faceLabels.size()) + " labels for " +
                       std::to_string(n) + " faces");
  if (labelA < 0 || labelB < 0 || labelA == labelB)
    throw InvalidInput("smoothLabelBoundary: need two different non-negative labels (got " + std::to_string(labelA) +
                       ", " + std::to_string(labelB) + ")");
  checkOptions(options, "smoothLabelBoundary");

  BoundarySmoothingResult result;
  result.labels = faceLabels;
  const FaceAdjacency& adj = mesh.adjacency();
  auto isAB = [&](int f) { return faceLabels[f] == labelA || faceLabels[f] == labelB; };

  // Ring 0: A/B faces with a neighbour of the other of the two labels; then BFS over A/B faces.
  std::vector<int> ring(n, -1), band;
  for (int f = 0; f < n; ++f) {
    if (!isAB(f)) continue;
    for (int k = adj.offsets[f]; k < adj.offsets[f + 1]; ++k) {
      const int g = adj.neighbours[k];
      if (isAB(g) && faceLabels[g] != faceLabels[f]) {
        ring[f] = 0;
        band.push_back(f);
        break;
      }
    }
  }
  if (band.empty()) return result;
  for (std::size_t head = 0; head < band.size(); ++head) {
    const int f = band[head];
    if (ring[f] >= options.bandRings) continue;
    for (int k = adj.offsets[f]; k < adj.offsets[f + 1]; ++k) {
      const int g = adj.neighbours[k];
      if (isAB(g) && ring[g] < 0) {
        ring[g] = ring[f] + 1;
        band.push_back(g);
      }
    }
  }
  control.checkpoint(1, 3, "boundary band");

  // Local node ids; node label 0 = A, 1 = B.
  std::sort(band.begin(), band.end());
  std::vector<int> local(n, -1);
  for (int i = 0; i < static_cast<int>(band.size()); ++i) local[band[i]] = i;
  const int m = static_cast<int>(band.size());
  result.bandFaces = m;

  const Eigen::VectorXd& area = mesh.faceAreas();
  const double meanArea = std::max(area.mean(), 1e-300);
  double meanEdge = 0;
  for (double l : adj.edgeLength) meanEdge += l;
  meanEdge = adj.edgeLength.empty() ? 1.0 : meanEdge / static_cast<double>(adj.edgeLength.size());

  LabelingProblem problem;
  problem.numNodes = m;
  problem.numLabels = 2;
  problem.unary.setZero(m, 2);
  double totalWeight = 0;
  for (int i = 0; i < m; ++i) {
    const int f = band[i];
    for (int k = adj.offsets[f]; k < adj.offsets[f + 1]; ++k) {
      const int g = adj.neighbours[k];
      if (local[g] <= i) continue;  // each undirected edge once, inside the band only
      const double angle = adj.concave[k] ? adj.dihedral[k] : options.convexAngleScale * adj.dihedral[k];
      const double theta = std::clamp(angle, options.minDihedral, std::numbers::pi);
      const double w = -std::log(theta / std::numbers::pi) * adj.edgeLength[k];
      problem.edgeU.push_back(i);
      problem.edgeV.push_back(local[g]);
      problem.edgeWeight.push_back(w);
      totalWeight += w;
    }
  }
  // Hard constraint: larger than any possible cut plus all change penalties.
  const double hard = 10.0 * (totalWeight + options.changePenalty * meanEdge * n) + 1.0;
  std::vector<int> initial(m);
  for (int i = 0; i < m; ++i) {
    const int f = band[i];
    const int cur = faceLabels[f] == labelA ? 0 : 1;
    initial[i] = cur;
    bool border = false;
    for (int k = adj.offsets[f]; k < adj.offsets[f + 1] && !border; ++k) {
      const int g = adj.neighbours[k];
      border = isAB(g) && local[g] < 0;
    }
    problem.unary(i, 1 - cur) = border ? hard : options.changePenalty * area[f] / meanArea * meanEdge;
  }
  control.checkpoint(2, 3, "boundary graph cut");

  GraphLabelingOptions gopt;
  gopt.initialLabels = initial;
  const GraphLabelingResult cut = alphaBetaSwap(problem, gopt, control.sub(2.0 / 3.0, 1.0));
  result.energyBefore = cut.initialEnergy;
  result.energyAfter = cut.energy;
  for (int i = 0; i < m; ++i) {
    const int newLabel = cut.labels[i] == 0 ? labelA : labelB;
    if (newLabel != faceLabels[band[i]]) {
      result.labels[band[i]] = newLabel;
      ++result.changedFaces;
    }
  }
  control.checkpoint(3, 3, "boundary graph cut");
  return result;
}

AllBoundariesSmoothingResult smoothAllLabelBoundaries(const Mesh& mesh, const std::vector<int>& faceLabels,
                                                      const BoundarySmoothingOptions& options,
                                                      const RunControl& control) {
  const int n = mesh.numFaces();
  if (static_cast<int>(faceLabels.size()) != n)
    throw InvalidInput("smoothAllLabelBoundaries: " + std::to_string(faceLabels.size()) + " labels for " +
                       std::to_string(n) + " faces");
  const std::map<std::pair<int, int>, double> shared = sharedBoundaryLengths(mesh, faceLabels);
  std::vector<std::pair<std::pair<int, int>, double>> pairs(shared.begin(), shared.end());
  std::stable_sort(pairs.begin(), pairs.end(), [](const auto& x, const auto& y) { return x.second > y.second; });
  AllBoundariesSmoothingResult result;
  result.labels = faceLabels;
  checkOptions(options, "smoothAllLabelBoundaries");
  const double N = static_cast<double>(std::max<std::size_t>(1, pairs.size()));
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto [a, b] = pairs[i].first;
    result.labels = smoothLabelBoundary(mesh, result.labels, a, b, options, control.sub(i / N, (i + 1) / N)).labels;
    ++result.boundaries;
  }
  for (int f = 0; f < n; ++f)
    result.changedFaces += result.labels[static_cast<std::size_t>(f)] != faceLabels[static_cast<std::size_t>(f)];
  return result;
}

FolderSmoothingReport smoothBoundariesInFolder(const std::filesystem::path& shapesDir,
                                               const std::filesystem::path& labelsDir,
                                               const std::filesystem::path& outDir,
                                               const BoundarySmoothingOptions& options, const RunControl& control) {
  checkOptions(options, "smoothBoundariesInFolder");  // before any file is read
  FolderSmoothingReport report;
  report.skipped = rewriteLabelledFolder(
      shapesDir, labelsDir, outDir, "smooth-boundary", "smoothing the boundaries",
      [&](const ShapeEntry& e) {
        SmoothedShape s;
        s.name = e.name;
        s.out = outDir / (e.name + ".json");
        AllBoundariesSmoothingResult r;
        try {  // cancellation only: the folder's progress is per shape
          r = smoothAllLabelBoundaries(e.mesh, e.labels->faceLabels, options, RunControl({}, control.token()));
        } catch (const InvalidInput& ex) {  // written as it is, with the reason
          s.problem = ex.what();
          r.labels = e.labels->faceLabels;
        }
        s.changedFaces = r.changedFaces;
        s.boundaries = r.boundaries;
        double changed = 0.0;
        for (int f = 0; f < e.mesh.numFaces(); ++f)
          if (r.labels[static_cast<std::size_t>(f)] != e.labels->faceLabels[static_cast<std::size_t>(f)])
            changed += e.mesh.faceAreas()[f];
        s.changedAreaFraction = e.mesh.totalArea() > 0.0 ? changed / e.mesh.totalArea() : 0.0;
        report.shapes.push_back(std::move(s));
        Labeling out = *e.labels;
        out.faceLabels = r.labels;
        return out;
      },
      control);
  return report;
}

}  // namespace partscope
