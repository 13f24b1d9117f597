#include "mesh/selection.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <string>

#include "util/errors.h"

namespace partscope {
namespace {

void checkSeed(const Mesh& mesh, int seed, std::span<const int> faceLabels, const char* what) {
  if (seed < 0 || seed >= mesh.numFaces())
    throw InvalidInput(std::string(what) + ": seed face " + std::to_string(seed) + " out of range [0, " +
                       std::to_string(mesh.numFaces()) + ")");
  if (!faceLabels.empty() && faceLabels.size() != static_cast<std::size_t>(mesh.numFaces()))
    throw InvalidInput(std::string(what) + ": " + std::to_string(faceLabels.size()) + " labels for " +
                       std::to_string(mesh.numFaces()) + " faces");
}

// Breadth-first growth from seed through edges accepted by pass(e, g); explicit queue, no recursion.
template <class Pass>
std::vector<int> grow(const Mesh& mesh, int seed, int maxFaces, Pass pass) {
  const FaceAdjacency& adj = mesh.adjacency();
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(mesh.numFaces()), 0);
  std::vector<int> out{seed};
  seen[seed] = 1;
  for (std::size_t head = 0; head < out.size(); ++head) {
    const int f = out[head];
    for (int e = adj.offsets[f]; e < adj.offsets[f + 1]; ++e) {
      const int g = adj.neighbours[e];
      if (seen[g] || !pass(e, g)) continue;
      if (maxFaces >= 0 && static_cast<int>(out.size()) >= maxFaces) break;
      seen[g] = 1;
      out.push_back(g);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::vector<int> angleBoundedFill(const Mesh& mesh, int seed, std::span<const int> faceLabels,
                                  const AngleFillOptions& options) {
  checkSeed(mesh, seed, faceLabels, "angleBoundedFill");
  if (!(options.maxDihedral >= 0.0 && options.maxDihedral <= M_PI))
    throw InvalidInput("angleBoundedFill: maxDihedral must be in [0, pi]");
  const FaceAdjacency& adj = mesh.adjacency();
  const bool labels = options.stopAtLabels && !faceLabels.empty();
  const int seedLabel = labels ? faceLabels[seed] : 0;
  return grow(mesh, seed, options.maxFaces, [&](int e, int g) {
    return adj.dihedral[e] <= options.maxDihedral && (!labels || faceLabels[g] == seedLabel);
  });
}

std::vector<int> connectedComponentFaces(const Mesh& mesh, int seed, std::span<const int> faceLabels,
                                         bool sameLabelOnly) {
  checkSeed(mesh, seed, faceLabels, "connectedComponentFaces");
  if (!sameLabelOnly || faceLabels.empty()) {
    // The cached component ids answer this in one pass without a search.
    const std::vector<int>& comp = mesh.faceComponents();
    std::vector<int> out;
    for (int f = 0; f < mesh.numFaces(); ++f)
      if (comp[f] == comp[seed]) out.push_back(f);
    return out;
  }
  const int seedLabel = faceLabels[seed];
  return grow(mesh, seed, -1, [&](int, int g) { return faceLabels[g] == seedLabel; });
}

std::vector<int> geodesicDisk(const Mesh& mesh, int seed, double radius) {
  checkSeed(mesh, seed, {}, "geodesicDisk");
  if (!(radius >= 0.0)) throw InvalidInput("geodesicDisk: radius must be >= 0");
  const FaceAdjacency& adj = mesh.adjacency();
  const auto& C = mesh.faceCentroids();
  std::vector<double> dist(static_cast<std::size_t>(mesh.numFaces()), INFINITY);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  dist[seed] = 0.0;
  heap.push({0.0, seed});
  std::vector<int> out;
  while (!heap.empty()) {
    const auto [d, f] = heap.top();
    heap.pop();
    if (d > dist[f]) continue;
    out.push_back(f);
    for (int e = adj.offsets[f]; e < adj.offsets[f + 1]; ++e) {
      const int g = adj.neighbours[e];
      const double step = (C.row(f) - C.row(g)).norm();
      const double nd = d + step;
      if (nd <= radius && nd < dist[g]) {
        dist[g] = nd;
        heap.push({nd, g});
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool pointInPolygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  if (poly.size() < 3) return false;
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

bool ScreenRegion::contains(const Eigen::Vector2d& p) const {
  switch (kind) {
    case Kind::Disk:
      return (p - centre).norm() <= radius;
    case Kind::Rectangle: {
      const Eigen::Vector2d lo = corner0.cwiseMin(corner1), hi = corner0.cwiseMax(corner1);
      return p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y();
    }
    case Kind::Polygon:
      return pointInPolygon(polygon, p);
  }
  return false;
}

std::vector<int> facesInScreenRegion(const Mesh& mesh, const Eigen::Matrix4d& worldToClip, int width, int height,
                                     const ScreenRegion& region, bool frontFacingOnly, const Eigen::Vector3d& eye) {
  if (width <= 0 || height <= 0) throw InvalidInput("facesInScreenRegion: viewport must be positive");
  const auto& C = mesh.faceCentroids();
  const auto& N = mesh.faceNormals();
  std::vector<int> out;
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const Eigen::Vector4d c = worldToClip * Eigen::Vector4d(C(f, 0), C(f, 1), C(f, 2), 1.0);
    if (c.w() <= 0.0) continue;
    // NDC -> pixels, y down (as QWidget coordinates).
    const Eigen::Vector2d px((c.x() / c.w() + 1.0) * 0.5 * width, (1.0 - c.y() / c.w()) * 0.5 * height);
    if (!region.contains(px)) continue;
    if (frontFacingOnly && N.row(f).dot(eye.transpose() - C.row(f)) <= 0.0) continue;
    out.push_back(f);
  }
  return out;
}

}  // namespace partscope
