#include "mesh/label_growth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <string>
#include <tuple>

#include "mesh/labels.h"
#include "mesh/shape_set.h"
#include "util/errors.h"

namespace partscope {
namespace {

void checkInput(const Mesh& mesh, const std::vector<int>& faceLabels, const LabelGrowthOptions& options,
                const char* what) {
  const std::string name(what);
  if (faceLabels.size() != static_cast<std::size_t>(mesh.numFaces()))
    throw InvalidInput(name + ": " + std::to_string(faceLabels.size()) + " labels for " +
                       std::to_string(mesh.numFaces()) + " faces");
  for (int l : faceLabels)
    if (l < kUnlabelled) throw InvalidInput(name + ": label id " + std::to_string(l) + " is not valid");
  if (options.rings < -1) throw InvalidInput(name + ": rings must be -1 (no limit) or >= 0");
  if (!(options.distance >= 0.0) || !std::isfinite(options.distance))
    throw InvalidInput(name + ": the distance must be finite and >= 0");
}

bool contains(const std::vector<int>& ids, int id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); }

// The shared kernel: labels flow from the faces whose label isSource into the faces whose label isTarget (never
// both), nearest first, within the margin of options. The queue orders by (distance, label with unlabelled last,
// face), so the result does not depend on the order faces are visited in.
template <typename IsSource, typename IsTarget>
LabelGrowthResult propagate(const Mesh& mesh, const std::vector<int>& faceLabels, IsSource isSource, IsTarget isTarget,
                            const LabelGrowthOptions& options, const RunControl& control) {
  control.throwIfCancelled();
  const int n = mesh.numFaces();
  std::vector<char> source(static_cast<std::size_t>(n)), target(static_cast<std::size_t>(n));
  for (std::size_t f = 0; f < source.size(); ++f) {
    source[f] = isSource(faceLabels[f]);
    target[f] = isTarget(faceLabels[f]);
  }
  const FaceAdjacency& adj = mesh.adjacency();
  const auto& C = mesh.faceCentroids();
  const bool byDistance = options.distance > 0.0;
  const double limit = byDistance          ? options.distance
                       : options.rings < 0 ? std::numeric_limits<double>::infinity()
                                           : static_cast<double>(options.rings);
  // The label's rank in the tie order: unlabelled after every label.
  auto rank = [](int label) { return label == kUnlabelled ? std::numeric_limits<int>::max() : label; };
  using Item = std::tuple<double, int, int, int>;  // distance, rank, face, label
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  std::vector<double> best(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  std::vector<int> bestRank(static_cast<std::size_t>(n), std::numeric_limits<int>::max());
  auto offer = [&](int g, double d, int label) {
    if (d > limit) return;
    const std::size_t gi = static_cast<std::size_t>(g);
    if (d < best[gi] || (d == best[gi] && rank(label) < bestRank[gi])) {
      best[gi] = d;
      bestRank[gi] = rank(label);
      heap.push({d, rank(label), g, label});
    }
  };
  for (int f = 0; f < n; ++f) {
    if (!source[static_cast<std::size_t>(f)]) continue;
    for (int e = adj.offsets[f]; e < adj.offsets[f + 1]; ++e) {
      const int g = adj.neighbours[e];
      if (!target[static_cast<std::size_t>(g)]) continue;
      offer(g, byDistance ? 0.5 * (C.row(f) - C.row(g)).norm() : 1.0, faceLabels[static_cast<std::size_t>(f)]);
    }
  }
  LabelGrowthResult r;
  r.labels = faceLabels;
  std::vector<char> done(static_cast<std::size_t>(n), 0);
  std::size_t popped = 0;
  while (!heap.empty()) {
    const auto [d, rk, f, label] = heap.top();
    heap.pop();
    const std::size_t fi = static_cast<std::size_t>(f);
    if (done[fi] || d > best[fi] || rk > bestRank[fi]) continue;
    done[fi] = 1;
    if ((++popped & 4095) == 0) control.throwIfCancelled();
    if (r.labels[fi] != label) {
      r.labels[fi] = label;
      ++r.changedFaces;
      r.changedArea += mesh.faceAreas()[f];
    }
    for (int e = adj.offsets[f]; e < adj.offsets[f + 1]; ++e) {
      const int g = adj.neighbours[e];
      if (!target[static_cast<std::size_t>(g)] || done[static_cast<std::size_t>(g)]) continue;
      offer(g, d + (byDistance ? (C.row(f) - C.row(g)).norm() : 1.0), label);
    }
  }
  return r;
}

}  // namespace

LabelGrowthResult growLabel(const Mesh& mesh, const std::vector<int>& faceLabels, int label,
                            const LabelGrowthOptions& options, const RunControl& control) {
  checkInput(mesh, faceLabels, options, "growLabel");
  if (label < 0) throw InvalidInput("growLabel: label id " + std::to_string(label) + " is not a label");
  const bool grows = !contains(options.noSourceLabels, label);
  return propagate(
      mesh, faceLabels, [&](int l) { return grows && l == label; },
      [&](int l) {
        return grows && l != label && !contains(options.keepLabels, l) && (!options.unlabelledOnly || l == kUnlabelled);
      },
      options, control);
}

LabelGrowthResult shrinkLabel(const Mesh& mesh, const std::vector<int>& faceLabels, int label,
                              const LabelGrowthOptions& options, const RunControl& control) {
  checkInput(mesh, faceLabels, options, "shrinkLabel");
  if (label < 0) throw InvalidInput("shrinkLabel: label id " + std::to_string(label) + " is not a label");
  const bool shrinks = !contains(options.keepLabels, label);
  return propagate(
      mesh, faceLabels, [&](int l) { return shrinks && l != label && !contains(options.noSourceLabels, l); },
      [&](int l) { return shrinks && l == label; }, options, control);
}

LabelGrowthResult fillUnlabelled(const Mesh& mesh, const std::vector<int>& faceLabels,
                                 const LabelGrowthOptions& options, const RunControl& control) {
  checkInput(mesh, faceLabels, options, "fillUnlabelled");
  return propagate(
      mesh, faceLabels, [&](int l) { return l != kUnlabelled && !contains(options.noSourceLabels, l); },
      [](int l) { return l == kUnlabelled; }, options, control);
}

FolderGrowthReport growLabelsInFolder(const std::filesystem::path& shapesDir, const std::filesystem::path& labelsDir,
                                      const std::filesystem::path& outDir, const FolderGrowthOptions& options,
                                      const RunControl& control) {
  if (options.action != GrowthAction::FillUnlabelled && options.label.empty())
    throw InvalidInput("growLabelsInFolder: the label to grow or shrink has no name");
  if (!(options.distanceFraction >= 0.0 && options.distanceFraction <= 1.0))
    throw InvalidInput("growLabelsInFolder: the distance must be a share of the diagonal in [0, 1]");
  if (options.rings < -1) throw InvalidInput("growLabelsInFolder: rings must be -1 (no limit) or >= 0");
  FolderGrowthReport report;
  report.skipped = rewriteLabelledFolder(
      shapesDir, labelsDir, outDir, "grow-label", "editing the labels",
      [&](const ShapeEntry& e) {
        GrownShape s{e.name, outDir / (e.name + ".json")};
        LabelGrowthOptions o;
        o.rings = options.rings;
        o.distance = options.distanceFraction * e.mesh.boundingDiagonal();
        o.unlabelledOnly = options.unlabelledOnly;
        for (const std::string& name : options.keepNames)
          if (const int id = e.labels->findLabel(name); id >= 0) o.keepLabels.push_back(id);
        Labeling out = *e.labels;
        const int label = options.action == GrowthAction::FillUnlabelled ? -1 : e.labels->findLabel(options.label);
        s.hasLabel = options.action == GrowthAction::FillUnlabelled || label >= 0;
        if (s.hasLabel) {
          const LabelGrowthResult r =
              options.action == GrowthAction::FillUnlabelled ? fillUnlabelled(e.mesh, out.faceLabels, o, control)
              : options.action == GrowthAction::Shrink       ? shrinkLabel(e.mesh, out.faceLabels, label, o, control)
                                                             : growLabel(e.mesh, out.faceLabels, label, o, control);
          out.faceLabels = r.labels;
          s.changedFaces = r.changedFaces;
          s.changedAreaFraction = e.mesh.totalArea() > 0.0 ? r.changedArea / e.mesh.totalArea() : 0.0;
        }
        s.unlabelledFaces = static_cast<int>(std::count(out.faceLabels.begin(), out.faceLabels.end(), kUnlabelled));
        report.shapes.push_back(std::move(s));
        return out;
      },
      control);
  return report;
}

}  // namespace partscope
