// Stage 2 helpers of the co-segmentation (declared in coseg.h): segments made edge-connected, the
// borders between segments, the context histograms of candidate CTX, small segments merged into
// their neighbours, and the two sides of thin parts merged (candidate OS). The pipeline: coseg.cpp.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <set>
#include <utility>
#include <vector>

#include "geometry/ray_caster.h"
#include "mesh/export.h"
#include "methods/coseg/coseg.h"
#include "util/errors.h"

namespace partscope {

std::vector<int> splitByConnectivity(const Mesh& mesh, const std::vector<int>& labels) {
  if (static_cast<int>(labels.size()) != mesh.numFaces())
    throw InvalidInput("splitByConnectivity: one label per face required");
  return labelSegments(mesh, labels);  // the same flood fill; ids numbered by first face
}

std::vector<std::array<Eigen::VectorXd, kCosegFaceDescriptors>> segmentContextHistograms(
    const Mesh& mesh, const std::vector<int>& segments, const std::vector<CosegSegmentDescriptor>& desc) {
  const int n = static_cast<int>(desc.size());
  const std::vector<std::map<int, double>> border = segmentBorders(mesh, segments, n);
  std::vector<std::array<Eigen::VectorXd, kCosegFaceDescriptors>> out(n);
  for (int s = 0; s < n; ++s) {
    double total = 0.0;
    for (const auto& [t, len] : border[s]) total += len;
    for (int d = 0; d < kCosegFaceDescriptors; ++d) {
      if (!(total > 0.0)) {  // no neighbour (a component of its own): its own histograms
        out[s][d] = desc[s].histograms[d];
        continue;
      }
      out[s][d] = Eigen::VectorXd::Zero(desc[s].histograms[d].size());
      for (const auto& [t, len] : border[s]) {
        if (desc[t].histograms[d].size() != out[s][d].size())
          throw InvalidInput("segmentContextHistograms: histograms of different sizes");
        out[s][d] += (len / total) * desc[t].histograms[d];
      }
    }
  }
  return out;
}

std::vector<int> mergeClustersAcrossSmoothBorders(const std::vector<const Mesh*>& meshes,
                                                  const std::vector<const std::vector<int>*>& faceClusters,
                                                  int numClusters, int target, const Eigen::MatrixXd& centroids,
                                                  const Eigen::VectorXd& weights, double borderShare) {
  const int K = numClusters;
  if (!(target >= 1 && target <= K))
    throw InvalidInput("mergeClustersAcrossSmoothBorders: need 1 <= target <= clusters");
  if (meshes.size() != faceClusters.size() || centroids.rows() != K || weights.size() != K)
    throw InvalidInput(
        "mergeClustersAcrossSmoothBorders: one labeling per mesh and one centroid and weight per cluster");
  if (!(borderShare > 0.0 && borderShare <= 1.0))
    throw InvalidInput("mergeClustersAcrossSmoothBorders: borderShare must be in (0, 1]");
  if (!(weights.array() > 0.0).all() || !centroids.allFinite())
    throw InvalidInput("mergeClustersAcrossSmoothBorders: weights > 0 and finite centroids required");
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(K, K), C = Eigen::MatrixXd::Zero(K, K);
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    if (!meshes[i] || !faceClusters[i]) continue;
    const Mesh& m = *meshes[i];
    const std::vector<int>& lab = *faceClusters[i];
    if (static_cast<int>(lab.size()) != m.numFaces())
      throw InvalidInput("mergeClustersAcrossSmoothBorders: one cluster id per face required");
    const FaceAdjacency& adj = m.adjacency();
    for (int u = 0; u < m.numFaces(); ++u)
      for (int k = adj.offsets[u]; k < adj.offsets[u + 1]; ++k) {
        const int v = adj.neighbours[k];
        if (v <= u) continue;
        const int a = lab[u], b = lab[v];
        if (a == b || a < 0 || b < 0 || a >= K || b >= K) continue;
        const double len = adj.edgeLength[k];
        const double crease = adj.concave[k] ? len * adj.dihedral[k] / std::numbers::pi : 0.0;
        B(a, b) += len;
        B(b, a) += len;
        C(a, b) += crease;
        C(b, a) += crease;
      }
  }
  Eigen::MatrixXd centre = centroids;
  Eigen::VectorXd weight = weights;
  std::vector<int> owner(K);  // old id -> the cluster it is in now (an old id)
  std::iota(owner.begin(), owner.end(), 0);
  std::vector<char> alive(K, 1);
  for (int remaining = K; remaining > target; --remaining) {
    Eigen::VectorXd perimeter = B.rowwise().sum();
    int ba = -1, bb = -1;
    double best = std::numeric_limits<double>::infinity();
    for (int a = 0; a < K; ++a)
      for (int b = a + 1; b < K; ++b) {
        if (!alive[a] || !alive[b] || !(B(a, b) > 0.0)) continue;
        if (B(a, b) < borderShare * std::min(perimeter[a], perimeter[b])) continue;
        const double concavity = C(a, b) / B(a, b);
        if (concavity < best) {
          best = concavity;
          ba = a;
          bb = b;
        }
      }
    if (ba < 0) {  // no pair may merge: the nearest centroids
      for (int a = 0; a < K; ++a)
        for (int b = a + 1; b < K; ++b) {
          if (!alive[a] || !alive[b]) continue;
          const double d = (centre.row(a) - centre.row(b)).squaredNorm();
          if (d < best) {
            best = d;
            ba = a;
            bb = b;
          }
        }
    }
    // bb joins ba (ba < bb keeps the smaller id as the survivor).
    centre.row(ba) = (weight[ba] * centre.row(ba) + weight[bb] * centre.row(bb)) / (weight[ba] + weight[bb]);
    weight[ba] += weight[bb];
    for (int c = 0; c < K; ++c) {
      if (c == ba || c == bb) continue;
      B(ba, c) += B(bb, c);
      B(c, ba) = B(ba, c);
      C(ba, c) += C(bb, c);
      C(c, ba) = C(ba, c);
    }
    B.row(bb).setZero();
    B.col(bb).setZero();
    C.row(bb).setZero();
    C.col(bb).setZero();
    B(ba, ba) = C(ba, ba) = 0.0;
    alive[bb] = 0;
    for (int& w : owner)
      if (w == bb) w = ba;
  }
  std::vector<int> id(K, -1), out(K);
  int next = 0;
  for (int c = 0; c < K; ++c) {  // survivors are the smallest old id of their group, so ids follow it
    if (id[owner[c]] < 0) id[owner[c]] = next++;
    out[c] = id[owner[c]];
  }
  return out;
}

std::vector<int> mergeSmallSegments(const Mesh& mesh, const std::vector<int>& segments, double minAreaFraction,
                                    int maxSegments) {
  const int F = mesh.numFaces();
  if (static_cast<int>(segments.size()) != F) throw InvalidInput("mergeSmallSegments: one id per face required");
  int n = 0;
  for (int s : segments) {
    if (s < 0) throw InvalidInput("mergeSmallSegments: negative segment id");
    n = std::max(n, s + 1);
  }
  std::vector<double> area(n, 0.0);
  for (int f = 0; f < F; ++f) area[segments[f]] += mesh.faceAreas()[f];
  std::vector<std::map<int, double>> border = segmentBorders(mesh, segments, n);
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> alive(n, 1);
  int numAlive = n;
  const double minArea = minAreaFraction * mesh.totalArea();
  // Repeatedly merge the smallest segment that is too small (or any, while too many) into its
  // longest-boundary neighbour. Isolated segments (no neighbour: other components) stay.
  std::set<std::pair<double, int>> bySize;
  for (int s = 0; s < n; ++s) bySize.emplace(area[s], s);
  std::set<int> stuck;
  while (!bySize.empty()) {
    auto it = bySize.begin();
    const auto [a, s] = *it;
    if (!(a < minArea || numAlive > maxSegments)) break;
    bySize.erase(it);
    if (border[s].empty()) continue;  // cannot merge: leave it
    int target = -1;
    double best = -1.0;
    for (const auto& [t, len] : border[s])
      if (len > best) {
        best = len;
        target = t;
      }
    // Merge s into target.
    bySize.erase({area[target], target});
    area[target] += area[s];
    bySize.emplace(area[target], target);
    for (const auto& [t, len] : border[s]) {
      border[t].erase(s);
      if (t != target) {
        border[t][target] += len;
        border[target][t] += len;
      }
    }
    border[s].clear();
    parent[s] = target;
    alive[s] = 0;
    --numAlive;
  }
  auto root = [&](int s) {
    while (parent[s] != s) s = parent[s];
    return s;
  };
  std::vector<int> id(n, -1), out(F);
  int next = 0;
  for (int f = 0; f < F; ++f) {
    const int r = root(segments[f]);
    if (id[r] < 0) id[r] = next++;
    out[f] = id[r];
  }
  return out;
}

std::vector<int> mergeOppositeSides(const Mesh& mesh, const std::vector<int>& segments, double minShare) {
  const int m = mesh.numFaces();
  if (static_cast<int>(segments.size()) != m) throw InvalidInput("mergeOppositeSides: one segment id per face needed");
  if (!(minShare > 0.0 && minShare <= 1.0)) throw InvalidInput("mergeOppositeSides: minShare must be in (0, 1]");
  if (m == 0) return {};
  int k = 0;
  for (int s : segments) {
    if (s < 0) throw InvalidInput("mergeOppositeSides: negative segment id");
    k = std::max(k, s + 1);
  }
  const auto& normals = mesh.faceNormals();
  const auto& centroids = mesh.faceCentroids();
  const RayCaster caster(mesh);
  std::vector<int> target(static_cast<std::size_t>(m), -1);  // segment the face's inward ray ends on
  tbb::parallel_for(tbb::blocked_range<int>(0, m, 256), [&](const tbb::blocked_range<int>& range) {
    for (int f = range.begin(); f != range.end(); ++f) {
      const Eigen::Vector3d n = normals.row(f).transpose();
      if (n.squaredNorm() < 0.5) continue;  // degenerate face: no direction
      Ray r;
      r.origin = centroids.row(f).transpose();
      r.direction = -n;
      r.ignoreFace = f;
      const RayHit h = caster.closestHit(r);
      if (!h.hit() || !(h.distance > 0.0)) continue;
      if (normals.row(h.face).dot(r.direction) <= 0.0) continue;  // outer side: through a hole or a fold
      target[static_cast<std::size_t>(f)] = segments[static_cast<std::size_t>(h.face)];
    }
  });
  std::vector<double> area(static_cast<std::size_t>(k), 0.0);
  std::map<std::pair<int, int>, double> seen;  // (from, to) -> area of from's faces whose ray ends on to
  for (int f = 0; f < m; ++f) {
    const int a = segments[static_cast<std::size_t>(f)];
    const double w = mesh.faceAreas()[f];
    area[static_cast<std::size_t>(a)] += w;
    const int b = target[static_cast<std::size_t>(f)];
    if (b >= 0 && b != a) seen[{a, b}] += w;
  }
  std::vector<int> parent(static_cast<std::size_t>(k));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x)
      x = parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    return x;
  };
  for (const auto& [ab, w] : seen) {
    const auto [a, b] = ab;
    if (a > b) continue;  // each unordered pair once, from its (a < b) entry
    const auto back = seen.find({b, a});
    if (back == seen.end()) continue;
    if (w >= minShare * area[static_cast<std::size_t>(a)] &&
        back->second >= minShare * area[static_cast<std::size_t>(b)]) {
      const int ra = find(a), rb = find(b);
      if (ra != rb) parent[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
    }
  }
  std::vector<int> id(static_cast<std::size_t>(k), -1), out(static_cast<std::size_t>(m));
  int next = 0;
  for (int f = 0; f < m; ++f) {
    const int r = find(segments[static_cast<std::size_t>(f)]);
    if (id[static_cast<std::size_t>(r)] < 0) id[static_cast<std::size_t>(r)] = next++;
    out[static_cast<std::size_t>(f)] = id[static_cast<std::size_t>(r)];
  }
  return out;
}

}  // namespace partscope
