#include "eval/segmentation_metrics.h"

#include <Eigen/Core>
#include <tbb/parallel_invoke.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <string>
#include <utility>

#include "geometry/geodesics.h"
#include "mesh/export.h"
#include "mesh/labels.h"
#include "util/errors.h"

namespace partscope {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The fields meanSegmentationMetrics averages over every comparison, and over those with a cut discrepancy.
constexpr double SegmentationMetrics::*kAveragedEverywhere[] = {
    &SegmentationMetrics::comparedArea,          &SegmentationMetrics::hammingMissing,
    &SegmentationMetrics::hammingFalseAlarm,     &SegmentationMetrics::hammingDistance,
    &SegmentationMetrics::randIndexError,        &SegmentationMetrics::globalConsistencyError,
    &SegmentationMetrics::localConsistencyError, &SegmentationMetrics::cutLength,
    &SegmentationMetrics::referenceCutLength,    &SegmentationMetrics::unreachableCutLength};
constexpr double SegmentationMetrics::*kAveragedWhereCut[] = {&SegmentationMetrics::cutDiscrepancy,
                                                              &SegmentationMetrics::cutDistanceToReference,
                                                              &SegmentationMetrics::cutDistanceFromReference};

void checkIds(const Mesh& mesh, const std::vector<int>& ids, const char* which) {
  if (static_cast<int>(ids.size()) != mesh.numFaces())
    throw InvalidInput(std::string("compareSegmentations: ") + which + " has " + std::to_string(ids.size()) +
                       " entries for " + std::to_string(mesh.numFaces()) + " faces");
  for (int l : ids)
    if (l < kUnlabelled)
      throw InvalidInput(std::string("compareSegmentations: ") + which + " has the id " + std::to_string(l) +
                         " (ids are >= -1)");
}

// Segment ids 0..n-1 per face, in order of first appearance (deterministic).
std::vector<int> compactIds(const std::vector<int>& ids, int* count) {
  std::map<int, int> index;
  std::vector<int> out(ids.size());
  for (std::size_t f = 0; f < ids.size(); ++f)
    out[f] = index.emplace(ids[f], static_cast<int>(index.size())).first->second;
  *count = static_cast<int>(index.size());
  return out;
}

// The mesh edges, as sorted vertex pairs with their length, between adjacent compared faces that `ids` puts in
// different segments. Sorted and unique (a non-manifold edge joins several pairs of faces).
struct CutEdge {
  int a = 0, b = 0;  // vertex ids, a < b
  double length = 0.0;
  bool operator<(const CutEdge& o) const { return std::pair(a, b) < std::pair(o.a, o.b); }
  bool operator==(const CutEdge& o) const { return a == o.a && b == o.b; }
};

std::vector<CutEdge> cutEdges(const Mesh& mesh, const std::vector<int>& ids, const std::vector<char>& compared) {
  const FaceAdjacency& adj = mesh.adjacency();
  const Mesh::Faces& F = mesh.faces();
  std::vector<CutEdge> cut;
  for (int f = 0; f < mesh.numFaces(); ++f) {
    if (!compared[static_cast<std::size_t>(f)]) continue;
    for (int k = adj.offsets[f]; k < adj.offsets[f + 1]; ++k) {
      const int g = adj.neighbours[k];
      if (g <= f || !compared[static_cast<std::size_t>(g)] ||
          ids[static_cast<std::size_t>(f)] == ids[static_cast<std::size_t>(g)])
        continue;
      int shared[2], n = 0;  // the two vertices the faces share
      for (int i = 0; i < 3 && n < 2; ++i)
        for (int j = 0; j < 3; ++j)
          if (F(f, i) == F(g, j)) {
            shared[n++] = F(f, i);
            break;
          }
      if (n < 2) continue;  // adjacency without a shared vertex pair cannot happen; skip defensively
      cut.push_back({std::min(shared[0], shared[1]), std::max(shared[0], shared[1]), adj.edgeLength[k]});
    }
  }
  std::sort(cut.begin(), cut.end());
  cut.erase(std::unique(cut.begin(), cut.end()), cut.end());
  return cut;
}

// DCD(from => to): the length-weighted mean distance of from's cut to to's cut; adds the length it cannot
// measure to *unreachable. NaN when nothing is measured.
double directionalCutDistance(const Mesh& mesh, const std::vector<CutEdge>& from, const std::vector<CutEdge>& to,
                              double* unreachable, const RunControl& control) {
  std::vector<int> sources;
  sources.reserve(2 * to.size());
  for (const CutEdge& e : to) {
    sources.push_back(e.a);
    sources.push_back(e.b);
  }
  std::sort(sources.begin(), sources.end());
  sources.erase(std::unique(sources.begin(), sources.end()), sources.end());
  const Eigen::VectorXd d = vertexGeodesicDistances(mesh, sources, control);
  double sum = 0.0, length = 0.0;
  for (const CutEdge& e : from) {
    // The edge joins its two ends, so they are both reachable or neither is.
    const double da = d[e.a], db = d[e.b];
    if (!std::isfinite(da) || !std::isfinite(db)) {
      *unreachable += e.length;
      continue;
    }
    sum += 0.5 * (da + db) * e.length;  // the distance interpolated linearly along the edge
    length += e.length;
  }
  return length > 0.0 ? sum / length : kNaN;
}

double averageRadius(const Mesh& mesh) {
  const Eigen::VectorXd& a = mesh.faceAreas();
  const double total = a.sum();
  if (!(total > 0.0)) return 0.0;
  const Eigen::RowVector3d centroid = (a.transpose() * mesh.faceCentroids()) / total;
  double sum = 0.0;
  for (int f = 0; f < mesh.numFaces(); ++f) sum += a[f] * (mesh.faceCentroids().row(f) - centroid).norm();
  return sum / total;
}

}  // namespace

SegmentationMetrics compareSegmentations(const Mesh& mesh, const std::vector<int>& segments,
                                         const std::vector<int>& reference, const SegmentationMetricsOptions& options,
                                         const RunControl& control) {
  checkIds(mesh, segments, "the segmentation");
  checkIds(mesh, reference, "the reference");
  control.throwIfCancelled();
  const std::size_t nf = segments.size();
  std::vector<char> compared(nf);
  for (std::size_t f = 0; f < nf; ++f) compared[f] = reference[f] >= 0;
  // Segment ids: labels as they are (-1 included, as one segment), or the pieces of each label.
  const bool pieces = options.unit == SegmentUnit::Pieces;
  int ns = 0, nr = 0;
  const std::vector<int> s = compactIds(pieces ? labelSegments(mesh, segments) : segments, &ns);
  const std::vector<int> r = compactIds(pieces ? labelSegments(mesh, reference) : reference, &nr);

  // The overlap of the regions on the compared faces, as its nonzero cells (i, j, area): at most one per face, so
  // two segmentations into many pieces (every face its own segment) cost O(faces), not segments x segments.
  const Eigen::VectorXd& area = mesh.faceAreas();
  struct Cell {
    int i = 0, j = 0;
    double area = 0.0;
  };
  std::vector<Cell> cells;
  cells.reserve(nf);
  for (std::size_t f = 0; f < nf; ++f)
    if (compared[f]) cells.push_back({s[f], r[f], area[static_cast<Eigen::Index>(f)]});
  std::sort(cells.begin(), cells.end(),
            [](const Cell& a, const Cell& b) { return std::pair(a.i, a.j) < std::pair(b.i, b.j); });
  std::size_t used = 0;  // merge the faces of one cell (in face order within it: deterministic sums)
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (used > 0 && cells[used - 1].i == cells[k].i && cells[used - 1].j == cells[k].j)
      cells[used - 1].area += cells[k].area;
    else
      cells[used++] = cells[k];
  }
  cells.resize(used);
  std::vector<double> sArea(static_cast<std::size_t>(ns)), rArea(static_cast<std::size_t>(nr)),
      sMax(static_cast<std::size_t>(ns)), rMax(static_cast<std::size_t>(nr));
  double cellSquares = 0.0;
  for (const Cell& c : cells) {
    sArea[static_cast<std::size_t>(c.i)] += c.area;
    rArea[static_cast<std::size_t>(c.j)] += c.area;
    sMax[static_cast<std::size_t>(c.i)] = std::max(sMax[static_cast<std::size_t>(c.i)], c.area);
    rMax[static_cast<std::size_t>(c.j)] = std::max(rMax[static_cast<std::size_t>(c.j)], c.area);
    cellSquares += c.area * c.area;
  }
  auto sum = [](const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); };
  auto squares = [](const std::vector<double>& v) { return std::inner_product(v.begin(), v.end(), v.begin(), 0.0); };
  auto positive = [](const std::vector<double>& v) {
    return static_cast<int>(std::count_if(v.begin(), v.end(), [](double x) { return x > 0.0; }));
  };
  SegmentationMetrics m;
  m.comparedArea = sum(sArea);
  m.segments = positive(sArea);
  m.referenceSegments = positive(rArea);
  const double A = m.comparedArea;
  if (A > 0.0) {
    m.hammingMissing = (sum(rArea) - sum(rMax)) / A;
    m.hammingFalseAlarm = (A - sum(sMax)) / A;
    m.hammingDistance = 0.5 * (m.hammingMissing + m.hammingFalseAlarm);
    // P(two random points are together in exactly one of the two) = (sum s_i^2 + sum r_j^2 - 2 sum n_ij^2) / A^2.
    m.randIndexError = std::clamp((squares(sArea) + squares(rArea) - 2.0 * cellSquares) / (A * A), 0.0, 1.0);
    // E(S, R, p) = |S(p) \ R(p)| / |S(p)| at a point p of cell (i, j) is (s_i - n_ij) / s_i.
    double sToR = 0.0, rToS = 0.0, local = 0.0;
    for (const Cell& c : cells) {
      if (c.area <= 0.0) continue;
      const double si = sArea[static_cast<std::size_t>(c.i)], rj = rArea[static_cast<std::size_t>(c.j)];
      const double e1 = (si - c.area) / si, e2 = (rj - c.area) / rj;
      sToR += c.area * e1;
      rToS += c.area * e2;
      local += c.area * std::min(e1, e2);
    }
    m.globalConsistencyError = std::min(sToR, rToS) / A;
    m.localConsistencyError = local / A;
  }

  m.cutDiscrepancy = m.cutDistanceToReference = m.cutDistanceFromReference = kNaN;
  if (options.cutDiscrepancy) {
    const std::vector<CutEdge> cutS = cutEdges(mesh, s, compared), cutR = cutEdges(mesh, r, compared);
    for (const CutEdge& e : cutS) m.cutLength += e.length;
    for (const CutEdge& e : cutR) m.referenceCutLength += e.length;
    const double radius = averageRadius(mesh);
    if (cutS.empty() && cutR.empty()) {
      m.cutDiscrepancy = m.cutDistanceToReference = m.cutDistanceFromReference = 0.0;
    } else if (!cutS.empty() && !cutR.empty() && radius > 0.0) {
      // The two directions at once (two independent Dijkstra runs; the result does not depend on the threads).
      double unreachableS = 0.0, unreachableR = 0.0;
      tbb::parallel_invoke(
          [&] { m.cutDistanceToReference = directionalCutDistance(mesh, cutS, cutR, &unreachableS, control) / radius; },
          [&] {
            m.cutDistanceFromReference = directionalCutDistance(mesh, cutR, cutS, &unreachableR, control) / radius;
          });
      m.unreachableCutLength = unreachableS + unreachableR;
      m.cutDiscrepancy = m.cutDistanceToReference + m.cutDistanceFromReference;  // NaN if either is
    }
  }
  return m;
}

SegmentationMetrics meanSegmentationMetrics(const std::vector<SegmentationMetrics>& metrics, int* withCut) {
  SegmentationMetrics mean;
  double segments = 0.0, referenceSegments = 0.0;
  int cut = 0;
  for (const SegmentationMetrics& m : metrics) {
    segments += m.segments;
    referenceSegments += m.referenceSegments;
    for (auto field : kAveragedEverywhere) mean.*field += m.*field;
    if (std::isnan(m.cutDiscrepancy)) continue;
    ++cut;
    for (auto field : kAveragedWhereCut) mean.*field += m.*field;
  }
  const double n = static_cast<double>(std::max<std::size_t>(metrics.size(), 1));
  mean.segments = static_cast<int>(std::lround(segments / n));
  mean.referenceSegments = static_cast<int>(std::lround(referenceSegments / n));
  for (auto field : kAveragedEverywhere) mean.*field /= n;
  for (auto field : kAveragedWhereCut) mean.*field = cut > 0 ? mean.*field / cut : kNaN;
  if (withCut) *withCut = cut;
  return mean;
}

double meanPartIou(const Eigen::VectorXd& faceAreas, const std::vector<int>& labels, const std::vector<int>& reference,
                   int numParts, const std::vector<int>& labelToPart) {
  if (numParts < 1) throw InvalidInput("meanPartIou: the vocabulary has no part");
  if (labels.size() != reference.size() || static_cast<Eigen::Index>(labels.size()) != faceAreas.size())
    throw InvalidInput("meanPartIou: " + std::to_string(labels.size()) + " labels, " +
                       std::to_string(reference.size()) + " reference labels and " + std::to_string(faceAreas.size()) +
                       " face areas");
  std::vector<double> both(static_cast<std::size_t>(numParts)), either(static_cast<std::size_t>(numParts));
  for (std::size_t f = 0; f < labels.size(); ++f) {
    const int t = reference[f];
    if (t >= numParts)
      throw InvalidInput("meanPartIou: reference id " + std::to_string(t) + " outside the " + std::to_string(numParts) +
                         " parts");
    int l = labels[f];
    if (l >= 0 && !labelToPart.empty()) {
      if (l >= static_cast<int>(labelToPart.size()))
        throw InvalidInput("meanPartIou: label id " + std::to_string(l) + " outside the mapping of " +
                           std::to_string(labelToPart.size()) + " labels");
      l = labelToPart[static_cast<std::size_t>(l)];
    }
    const double a = faceAreas[static_cast<Eigen::Index>(f)];
    if (t >= 0) either[static_cast<std::size_t>(t)] += a;
    if (l == t && t >= 0)
      both[static_cast<std::size_t>(t)] += a;
    else if (l >= 0 && l < numParts)  // a face of another part, or one the reference leaves unlabelled, claimed by l
      either[static_cast<std::size_t>(l)] += a;
  }
  double sum = 0.0;
  for (int k = 0; k < numParts; ++k)
    sum += either[static_cast<std::size_t>(k)] > 0.0
               ? both[static_cast<std::size_t>(k)] / either[static_cast<std::size_t>(k)]
               : 1.0;
  return sum / numParts;
}

}  // namespace partscope
