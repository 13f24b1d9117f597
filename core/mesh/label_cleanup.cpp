#include "mesh/label_cleanup.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <utility>

#include "mesh/export.h"
#include "mesh/labels.h"
#include "mesh/shape_set.h"
#include "util/errors.h"

namespace partscope {

namespace {

// The pieces of a labeling as a graph that shrinks while small pieces join their neighbours: a
// union-find over the pieces of labelSegments, with the label, area and borders of every root.
struct PieceGraph {
  std::vector<int> parent;
  std::vector<int> label;
  std::vector<double> area;
  std::vector<std::map<int, double>> border;  // root -> neighbouring root -> shared boundary length

  int find(int p) {
    while (parent[p] != p) {
      parent[p] = parent[parent[p]];
      p = parent[p];
    }
    return p;
  }
  // Piece s (a root) becomes part of root t: its area and borders move to t.
  void join(int t, int s) {
    parent[s] = t;
    area[t] += area[s];
    for (const auto& [u, length] : border[s]) {
      if (u == t) continue;
      border[u].erase(s);
      border[u][t] += length;
      border[t][u] += length;
    }
    border[t].erase(s);
    border[s].clear();
  }
};

void checkInput(const char* what, const Mesh& mesh, const std::vector<int>& faceLabels, double maxAreaFraction) {
  const int F = mesh.numFaces();
  if (static_cast<int>(faceLabels.size()) != F)
    throw InvalidInput(std::string(what) + ": " + std::to_string(faceLabels.size()) + " labels for " +
                       std::to_string(F) + " faces");
  for (int l : faceLabels)
    if (l < kUnlabelled) throw InvalidInput(std::string(what) + ": label id " + std::to_string(l) + " (ids are >= -1)");
  if (!(maxAreaFraction >= 0.0 && maxAreaFraction < 1.0))
    throw InvalidInput(std::string(what) + ": the area share must be in [0, 1), got " +
                       std::to_string(maxAreaFraction));
}

// Every piece of a labeling, numbered by its first face (labelSegments).
std::vector<LabelPiece> labelPieces(const Mesh& mesh, const std::vector<int>& faceLabels) {
  int n = 0;
  const std::vector<int> seg = labelSegments(mesh, faceLabels, &n);
  std::vector<LabelPiece> pieces(static_cast<std::size_t>(n));
  for (int f = 0; f < mesh.numFaces(); ++f) {
    LabelPiece& p = pieces[seg[f]];
    p.label = faceLabels[f];
    p.area += mesh.faceAreas()[f];
    p.faces.push_back(f);
  }
  return pieces;
}

}  // namespace

std::vector<LabelPiece> findSmallPieces(const Mesh& mesh, const std::vector<int>& faceLabels, double maxAreaFraction,
                                        const std::vector<int>& skipLabels) {
  checkInput("findSmallPieces", mesh, faceLabels, maxAreaFraction);
  std::vector<LabelPiece> pieces = labelPieces(mesh, faceLabels);
  const double minArea = maxAreaFraction * mesh.totalArea();
  std::erase_if(pieces, [&](const LabelPiece& p) {
    return !(p.area < minArea) || std::find(skipLabels.begin(), skipLabels.end(), p.label) != skipLabels.end();
  });
  // labelSegments numbers the pieces by their first face, so a stable sort keeps equal areas in that order.
  std::stable_sort(pieces.begin(), pieces.end(),
                   [](const LabelPiece& a, const LabelPiece& b) { return a.area < b.area; });
  return pieces;
}

SmallPieceResult removeSmallPieces(const Mesh& mesh, const std::vector<int>& faceLabels,
                                   const SmallPieceOptions& options, const RunControl& control) {
  const int F = mesh.numFaces();
  checkInput("removeSmallPieces", mesh, faceLabels, options.maxAreaFraction);
  const auto listed = [](const std::vector<int>& list, int l) {
    return std::find(list.begin(), list.end(), l) != list.end();
  };

  SmallPieceResult r;
  r.labels = faceLabels;
  int n = 0;
  const std::vector<int> seg = labelSegments(mesh, faceLabels, &n);
  r.piecesBefore = n;
  PieceGraph g;
  g.parent.resize(static_cast<std::size_t>(n));
  std::iota(g.parent.begin(), g.parent.end(), 0);
  g.label.assign(static_cast<std::size_t>(n), kUnlabelled);
  g.area.assign(static_cast<std::size_t>(n), 0.0);
  for (int f = 0; f < F; ++f) {
    g.label[seg[f]] = faceLabels[f];
    g.area[seg[f]] += mesh.faceAreas()[f];
  }
  g.border = segmentBorders(mesh, seg, n);

  const double minArea = options.maxAreaFraction * mesh.totalArea();
  const auto mayChange = [&](int p) {
    return g.label[p] == kUnlabelled ? options.fillHoles : !listed(options.keepLabels, g.label[p]);
  };
  const auto mayTake = [&](int l) { return l != kUnlabelled && !listed(options.noTargetLabels, l); };
  // Small pieces that may change, smallest first (ties: the lower piece id, so the order is fixed).
  std::set<std::pair<double, int>> queue;
  for (int p = 0; p < n; ++p)
    if (g.area[p] < minArea && mayChange(p)) queue.emplace(g.area[p], p);

  control.checkpoint(0, static_cast<std::size_t>(n), "small pieces");
  std::vector<int> waiting;  // small pieces with no neighbour to join yet (one may fill in later)
  int joins = 0, joinsBeforeWaiting = 0;
  for (;;) {
    if (queue.empty()) {
      // A waiting piece can gain a labelled neighbour only when a neighbour changed since it waited.
      if (waiting.empty() || joins == joinsBeforeWaiting) break;
      for (int p : waiting)
        if (g.parent[p] == p && g.area[p] < minArea) queue.emplace(g.area[p], p);
      waiting.clear();
      joinsBeforeWaiting = joins;
      continue;
    }
    const int s = queue.begin()->second;
    queue.erase(queue.begin());
    if ((joins & 255) == 0)
      control.checkpoint(static_cast<std::size_t>(joins), static_cast<std::size_t>(n), "small pieces");
    int t = -1;
    double best = -1.0;
    for (const auto& [u, length] : g.border[s]) {
      if (!mayTake(g.label[u])) continue;
      if (length > best || (length == best && g.label[u] < g.label[t])) {
        best = length;
        t = u;
      }
    }
    if (t < 0) {
      waiting.push_back(s);
      continue;
    }
    // s takes t's label; the neighbours of s with that label are now connected to t through s.
    const bool tQueued = queue.erase({g.area[t], t}) > 0;  // its key changes with its area
    std::vector<int> sameLabel;
    for (const auto& [u, length] : g.border[s])
      if (u != t && g.label[u] == g.label[t]) sameLabel.push_back(u);
    g.join(t, s);
    ++joins;
    ++r.piecesRemoved;
    for (int u : sameLabel) {
      queue.erase({g.area[u], u});
      g.join(t, u);
    }
    if (tQueued && g.area[t] < minArea) queue.emplace(g.area[t], t);
  }

  for (int f = 0; f < F; ++f) {
    const int l = g.label[g.find(seg[f])];
    if (l == faceLabels[f]) continue;
    r.labels[f] = l;
    ++r.changedFaces;
    r.changedArea += mesh.faceAreas()[f];
  }
  for (int p = 0; p < n; ++p)
    if (g.parent[p] == p) {
      ++r.piecesAfter;
      if (g.area[p] < minArea) ++r.smallPiecesLeft;
    }
  return r;
}

LabelSplit splitLabelIntoPieces(const Mesh& mesh, const Labeling& labels, int label, double minAreaFraction,
                                PieceOrder order) {
  checkInput("splitLabelIntoPieces", mesh, labels.faceLabels, minAreaFraction);
  if (label < 0 || label >= labels.numLabels())
    throw InvalidInput("splitLabelIntoPieces: no label " + std::to_string(label));
  std::vector<LabelPiece> pieces = labelPieces(mesh, labels.faceLabels);
  std::erase_if(pieces, [label](const LabelPiece& p) { return p.label != label; });
  LabelSplit r;
  r.labels = labels;
  const double minArea = minAreaFraction * mesh.totalArea();
  r.smallPiecesKept =
      static_cast<int>(std::erase_if(pieces, [minArea](const LabelPiece& p) { return p.area < minArea; }));
  // The sort key of each piece: its area (largest first) or its area centroid along the axis.
  std::vector<std::pair<double, std::size_t>> keys;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    double key = -pieces[k].area;
    if (order != PieceOrder::Area) {
      const int axis = order == PieceOrder::X ? 0 : order == PieceOrder::Y ? 1 : 2;
      double sum = 0.0;
      for (int f : pieces[k].faces) sum += mesh.faceAreas()[f] * mesh.faceCentroids()(f, axis);
      key = pieces[k].area > 0.0 ? sum / pieces[k].area : mesh.faceCentroids()(pieces[k].faces.front(), axis);
    }
    keys.emplace_back(key, k);
  }
  std::stable_sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const std::string& name = labels.names[static_cast<std::size_t>(label)];
  int suffix = 2;
  for (std::size_t i = 1; i < keys.size(); ++i) {  // the first piece keeps the label
    const LabelPiece& piece = pieces[keys[i].second];
    while (r.labels.findLabel(name + " " + std::to_string(suffix)) >= 0) ++suffix;
    const int id = r.labels.labelId(name + " " + std::to_string(suffix));
    for (int f : piece.faces) r.labels.faceLabels[static_cast<std::size_t>(f)] = id;
    r.newLabels.push_back(id);
  }
  return r;
}

int FolderCleanupReport::piecesRemoved() const {
  int n = 0;
  for (const CleanedShape& c : cleaned) n += c.result.piecesRemoved;
  return n;
}

int FolderCleanupReport::changedShapes() const {
  return static_cast<int>(
      std::count_if(cleaned.begin(), cleaned.end(), [](const CleanedShape& c) { return c.result.changedFaces > 0; }));
}

FolderCleanupReport cleanLabelledFolder(const std::filesystem::path& shapesDir, const std::filesystem::path& labelsDir,
                                        const std::filesystem::path& outDir, const FolderCleanupOptions& options,
                                        const RunControl& control) {
  FolderCleanupReport report;
  std::vector<bool> keptSomewhere(options.keepNames.size(), false);
  report.skipped = rewriteLabelledFolder(
      shapesDir, labelsDir, outDir, "clean-labels", "removing small pieces",
      [&](const ShapeEntry& e) {
        SmallPieceOptions o = options.pieces;
        o.keepLabels.clear();
        o.noTargetLabels.clear();
        for (std::size_t k = 0; k < options.keepNames.size(); ++k) {
          const int id = e.labels->findLabel(options.keepNames[k]);
          if (id < 0) continue;
          o.keepLabels.push_back(id);
          keptSomewhere[k] = true;
        }
        CleanedShape c{e.name, *e.labelPath, outDir / (e.name + ".json"),
                       removeSmallPieces(e.mesh, e.labels->faceLabels, o), 0.0};
        Labeling cleaned = *e.labels;
        cleaned.faceLabels = std::move(c.result.labels);
        c.result.labels.clear();
        const double total = e.mesh.totalArea();
        c.changedAreaFraction = total > 0.0 ? c.result.changedArea / total : 0.0;
        report.cleaned.push_back(std::move(c));
        return cleaned;
      },
      control);
  for (std::size_t k = 0; k < options.keepNames.size(); ++k)
    if (!keptSomewhere[k] && !report.cleaned.empty()) report.unusedKeepNames.push_back(options.keepNames[k]);
  return report;
}

FolderSplitReport splitLabelInFolder(const std::filesystem::path& shapesDir, const std::filesystem::path& labelsDir,
                                     const std::filesystem::path& outDir, const std::string& labelName,
                                     double minAreaFraction, PieceOrder order, const RunControl& control) {
  FolderSplitReport report;
  report.skipped = rewriteLabelledFolder(
      shapesDir, labelsDir, outDir, "split-label", "splitting " + labelName,
      [&](const ShapeEntry& e) {
        SplitShape s{e.name, outDir / (e.name + ".json"), false, {}};
        const int label = e.labels->findLabel(labelName);
        Labeling out = *e.labels;
        if (label >= 0) {
          s.hasLabel = true;
          s.split = splitLabelIntoPieces(e.mesh, *e.labels, label, minAreaFraction, order);
          out = std::move(s.split.labels);
          s.split.labels = {};
        }
        report.shapes.push_back(std::move(s));
        return out;
      },
      control);
  return report;
}

}  // namespace partscope
