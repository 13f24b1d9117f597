// Per-face descriptors of thesis section 3.3. See face_descriptors.h for the block layout.
#include "descriptors/face_descriptors.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Dense>
#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <nanoflann.hpp>
#include <numeric>
#include <random>

#include "geometry/geodesics.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/hash.h"

namespace partscope {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr char kCacheMagic[8] = {'P', 'S', 'D', 'E', 'S', 'C', '0', '1'};
constexpr std::uint32_t kCacheVersion = 2;  // 2: the Curvature block subsamples large meshes
// The cache header records the layout of the first five blocks only (the format predates the Spin
// block; keeping it keeps every existing cache file valid). The Spin block, when on, is the
// remainder of the columns, and its size is checked through the column count.
constexpr int kCachedLayoutBlocks = 5;

// nanoflann adaptor over a row-major N x 3 point array.
struct PointCloud {
  const double* data = nullptr;
  std::size_t n = 0;
  std::size_t kdtree_get_point_count() const { return n; }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return data[3 * i + d]; }
  template <class B>
  bool kdtree_get_bbox(B&) const {
    return false;
  }
};
using KdTree3 =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud>, PointCloud, 3, std::uint32_t>;

// One kd-tree per radius over that radius's cloud (a prefix of one point array), built once per
// distinct cloud: the radii whose balls are not subsampled all search the full array and share its
// tree (a tree depends only on its points, so sharing changes no result).
struct CloudTrees {
  std::vector<std::unique_ptr<PointCloud>> clouds;    // per radius (stable addresses: a tree keeps one)
  std::vector<std::shared_ptr<const KdTree3>> trees;  // per radius
};
CloudTrees buildCloudTrees(const std::vector<PointCloud>& perRadius) {
  CloudTrees t;
  for (std::size_t k = 0; k < perRadius.size(); ++k) {
    t.clouds.push_back(std::make_unique<PointCloud>(perRadius[k]));
    std::shared_ptr<const KdTree3> tree;
    for (std::size_t j = 0; j < k && !tree; ++j)
      if (perRadius[j].data == perRadius[k].data && perRadius[j].n == perRadius[k].n) tree = t.trees[j];
    if (!tree) {
      auto built = std::make_shared<KdTree3>(3, *t.clouds.back(), nanoflann::KDTreeSingleIndexAdaptorParams(16));
      built->buildIndex();
      tree = std::move(built);
    }
    t.trees.push_back(std::move(tree));
  }
  return t;
}

double meshScale(const Mesh& mesh) {
  if (!mesh.hasSurface()) throw InvalidInput("face descriptors: mesh '" + mesh.name() + "' has no faces or zero area");
  return 1.0 / std::sqrt(mesh.totalArea());
}

void validate(const FaceDescriptorOptions& o) {
  auto positive = [](const std::vector<double>& v, const char* what) {
    if (v.empty()) throw InvalidInput(std::string("face descriptors: ") + what + " must not be empty");
    for (double r : v)
      if (!(r > 0.0) || !std::isfinite(r))
        throw InvalidInput(std::string("face descriptors: ") + what + " must be > 0");
  };
  positive(o.pcaRadii, "pcaRadii");
  positive(o.curvatureRadii, "curvatureRadii");
  if (o.sdfRays < 1) throw InvalidInput("face descriptors: sdfRays must be >= 1");
  if (o.geodesicSamples < 8) throw InvalidInput("face descriptors: geodesicSamples must be >= 8");
  if (o.gscDistanceBins < 1 || o.gscAngleBins < 1) throw InvalidInput("face descriptors: GSC bins must be >= 1");
  if (o.spinImages) {
    if (!(o.spinRadius > 0.0) || !std::isfinite(o.spinRadius))
      throw InvalidInput("face descriptors: spinRadius must be > 0");
    if (o.spinAlphaBins < 1 || o.spinBetaBins < 1) throw InvalidInput("face descriptors: spin-image bins must be >= 1");
  }
}

template <class Body>
void parallelFaces(int n, const RunControl& control, const char* stage, Body body) {
  std::atomic<std::size_t> done{0};
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 256), [&](const tbb::blocked_range<int>& r) {
    control.throwIfCancelled();
    for (int f = r.begin(); f < r.end(); ++f) body(f);
    control.checkpoint(done += r.size(), static_cast<std::size_t>(n), stage);
  });
}

}  // namespace

const char* descriptorBlockName(DescriptorBlock block) {
  switch (block) {
    case DescriptorBlock::Pca:
      return "pca";
    case DescriptorBlock::Curvature:
      return "curvature";
    case DescriptorBlock::Sdf:
      return "sdf";
    case DescriptorBlock::Agd:
      return "agd";
    case DescriptorBlock::Gsc:
      return "gsc";
    case DescriptorBlock::Spin:
      return "spin";
  }
  return "?";
}

std::uint64_t FaceDescriptorOptions::hash() const {
  Hasher h;
  h.text("face-descriptors-v3");  // bump whenever a block changes
  h.value(pcaRadii.size());
  for (double r : pcaRadii) h.value(r);
  h.value(curvatureRadii.size());
  for (double r : curvatureRadii) h.value(r);
  h.value(sdfRays).value(geodesicSamples).value(gscDistanceBins).value(gscAngleBins).value(seed);
  // Only when on: the default options hash as before, so existing cache files stay valid.
  if (spinImages) h.text("spin-v1").value(spinRadius).value(spinAlphaBins).value(spinBetaBins);
  return h.digest();
}

void descriptorLayout(const FaceDescriptorOptions& o, std::array<int, kNumDescriptorBlocks>& begin,
                      std::array<int, kNumDescriptorBlocks>& size) {
  size = {4 * int(o.pcaRadii.size()),
          6 * int(o.curvatureRadii.size()),
          3,
          3,
          o.gscDistanceBins * o.gscAngleBins,
          o.spinImages ? o.spinAlphaBins * o.spinBetaBins : 0};
  int c = 0;
  for (int b = 0; b < kNumDescriptorBlocks; ++b) {
    begin[b] = c;
    c += size[b];
  }
}

namespace {
// The first n points (and areas) of a seeded permutation of all of them (identity order when
// shuffle is false). The permutation depends only on the count and the seed, so rigid motions
// of a mesh do not change which faces are picked.
void seededPrefix(const Mesh::Vertices& pts, const Eigen::VectorXd& areas, int n, std::uint64_t seed, bool shuffle,
                  Mesh::Vertices& out, Eigen::VectorXd& outAreas) {
  std::vector<int> perm(static_cast<std::size_t>(pts.rows()));
  std::iota(perm.begin(), perm.end(), 0);
  if (shuffle) {
    std::mt19937_64 rng(seed);
    std::shuffle(perm.begin(), perm.end(), rng);
  }
  out.resize(n, 3);
  outAreas.resize(n);
  for (int i = 0; i < n; ++i) {
    out.row(i) = pts.row(perm[i]);
    outAreas[i] = areas[perm[i]];
  }
}
}  // namespace

Eigen::MatrixXd computePcaBlock(const Mesh& mesh, const std::vector<double>& radii, const RunControl& control) {
  const double s = meshScale(mesh);
  const int F = mesh.numFaces();
  Mesh::Vertices pts = mesh.faceCentroids() * s;
  const Eigen::VectorXd areas = mesh.faceAreas() * (s * s);
  // Large balls hold thousands of faces; an area-weighted covariance is estimated just as well
  // from a uniform subset of the faces (each keeps its own area as weight). Per radius the subset
  // is the prefix of one fixed permutation, sized for ~kTargetPoints faces per ball: the full
  // version took 3.5 s per 21K-face chair, 70% of all descriptor time (the r = 0.2 ball held
  // ~2500 faces).
  constexpr double kTargetPoints = 300.0;
  Mesh::Vertices shuffled;
  Eigen::VectorXd shuffledArea;
  seededPrefix(pts, areas, F, 0x9ca5u, true, shuffled, shuffledArea);
  std::vector<PointCloud> perRadius;
  for (double r : radii) {
    // Unit total area: a ball of radius r covers about pi r^2 of it.
    const double expected = F * kPi * r * r;
    const int n = expected <= kTargetPoints ? F : std::max(64, static_cast<int>(F * kTargetPoints / expected));
    perRadius.push_back(PointCloud{shuffled.data(), static_cast<std::size_t>(std::min(n, F))});
  }
  const CloudTrees ct = buildCloudTrees(perRadius);
  const auto& clouds = ct.clouds;
  const auto& trees = ct.trees;
  Eigen::MatrixXd out(F, 4 * int(radii.size()));
  parallelFaces(F, control, "descriptors: pca", [&](int f) {
    thread_local std::vector<std::pair<std::uint32_t, double>> hits;
    thread_local std::vector<std::uint32_t> idx;
    thread_local std::vector<std::uint64_t> bits;
    const double* q = pts.data() + 3 * f;
    const Eigen::Vector3d nf = mesh.faceNormals().row(f).transpose();
    for (std::size_t k = 0; k < radii.size(); ++k) {
      hits.clear();
      trees[k]->radiusSearch(q, radii[k] * radii[k], hits, nanoflann::SearchParams(32, 0.f, false));
      // Fixed summation order: ascending point index (the indices are unique). Sorting was a fifth of
      // all descriptor time on a 356K-face mesh; when the cloud is small against the hits (the
      // subsampled large balls), a bitmap of the cloud gives the same order in O(n / 64).
      const std::size_t n = clouds[k]->n;
      idx.resize(hits.size());
      if (n / 64 < 2 * hits.size()) {
        bits.resize(std::max(bits.size(), n / 64 + 1), 0);  // all zero between uses
        for (const auto& h : hits) bits[h.first >> 6] |= std::uint64_t{1} << (h.first & 63);
        std::size_t m = 0;
        for (std::size_t w = 0; w <= n / 64; ++w)
          for (std::uint64_t b = bits[w]; b; b &= b - 1)
            idx[m++] = static_cast<std::uint32_t>(64 * w + static_cast<std::size_t>(std::countr_zero(b)));
        for (std::size_t w = 0; w <= n / 64; ++w) bits[w] = 0;
      } else {
        for (std::size_t i = 0; i < hits.size(); ++i) idx[i] = hits[i].first;
        std::sort(idx.begin(), idx.end());
      }
      double w = 0.0;
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const std::uint32_t h : idx) {
        w += shuffledArea[h];
        mean += shuffledArea[h] * shuffled.row(h).transpose();
      }
      if (idx.size() < 3 || !(w > 0.0)) {
        out.block<1, 4>(f, 4 * k) << 0.0, 0.0, 0.0, 1.0;
        continue;
      }
      mean /= w;
      Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
      for (const std::uint32_t h : idx) {
        const Eigen::Vector3d d = shuffled.row(h).transpose() - mean;
        cov += shuffledArea[h] * d * d.transpose();
      }
      cov /= w;
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
      const Eigen::Vector3d ev = es.eigenvalues().cwiseMax(0.0);  // ascending
      const double l1 = ev[2], l2 = ev[1], l3 = ev[0];
      if (!(l1 > 0.0)) {
        out.block<1, 4>(f, 4 * k) << 0.0, 0.0, 0.0, 1.0;
        continue;
      }
      out.block<1, 4>(f, 4 * k) << l2 / l1, l3 / l1, l3 / (l1 + l2 + l3), std::abs(nf.dot(es.eigenvectors().col(0)));
    }
  });
  return out;
}

Eigen::MatrixXd computeSpinImageBlock(const Mesh& mesh, double radius, int alphaBins, int betaBins,
                                      const RunControl& control) {
  if (!(radius > 0.0) || !std::isfinite(radius) || alphaBins < 1 || betaBins < 1)
    throw InvalidInput("spin images: radius must be > 0 and bins >= 1");
  const double s = meshScale(mesh);
  const int F = mesh.numFaces();
  const Mesh::Vertices pts = mesh.faceCentroids() * s;
  const Eigen::VectorXd areas = mesh.faceAreas() * (s * s);
  // Subsampling as in the Pca block (see there): a fixed permutation's prefix, sized so that a
  // ball of area ~pi r^2 (unit total area) holds ~kTargetPoints faces. The permutation depends
  // only on the face count, so rigid motions of the mesh do not change which faces are used.
  constexpr double kTargetPoints = 300.0;
  const double expected = F * kPi * radius * radius;
  const int n =
      expected <= kTargetPoints ? F : std::min(F, std::max(64, static_cast<int>(F * kTargetPoints / expected)));
  Mesh::Vertices sub;
  Eigen::VectorXd subArea;
  seededPrefix(pts, areas, n, 0x5b1aull, n < F, sub, subArea);
  PointCloud cloud{sub.data(), static_cast<std::size_t>(n)};
  KdTree3 tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();
  const int na = alphaBins, nb = betaBins;
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(F, na * nb);
  parallelFaces(F, control, "descriptors: spin images", [&](int f) {
    std::vector<std::pair<std::uint32_t, double>> hits;
    const Eigen::Vector3d p = pts.row(f).transpose();
    Eigen::Vector3d nf = mesh.faceNormals().row(f).transpose();
    if (nf.squaredNorm() < 0.5) nf.setZero();  // degenerate face: no orientation, beta = 0
    tree.radiusSearch(p.data(), radius * radius, hits, nanoflann::SearchParams(32, 0.f, false));
    std::sort(hits.begin(), hits.end());  // fixed summation order
    Eigen::VectorXd hist = Eigen::VectorXd::Zero(na * nb);
    double total = 0.0;
    for (const auto& h : hits) {
      const Eigen::Vector3d d = sub.row(h.first).transpose() - p;
      const double beta = nf.dot(d);
      const double alpha = std::sqrt(std::max(0.0, d.squaredNorm() - beta * beta));
      const int ai = std::clamp(static_cast<int>(alpha / radius * na), 0, na - 1);
      const int bi = std::clamp(static_cast<int>(std::floor((beta + radius) / (2.0 * radius) * nb)), 0, nb - 1);
      hist[ai * nb + bi] += subArea[h.first];
      total += subArea[h.first];
    }
    if (total > 0.0) {
      out.row(f) = (hist / total).transpose();
    } else {
      out(f, nb / 2) = 1.0;  // only the face itself: alpha 0, beta 0
    }
  });
  return out;
}

Eigen::MatrixXd computeCurvatureBlock(const Mesh& mesh, const std::vector<double>& radii, const RunControl& control) {
  const double s = meshScale(mesh);
  const int F = mesh.numFaces();
  Mesh::Vertices verts = mesh.vertices() * s;
  const Mesh::Vertices cents = mesh.faceCentroids() * s;
  const int V = static_cast<int>(verts.rows());
  // Large meshes: a ball of radius r holds about V pi r^2 vertices (unit total area), 3600 for the
  // 0.08 ball of a 178K-vertex mesh, which made this block 26 s of 63 for a 356K-face mesh. Above
  // kTargetPoints expected vertices the fit uses a seeded uniform subset of the vertices sized for
  // ~kTargetPoints per ball (as the Pca block does); a quadric fit to 1000 points is as well posed.
  // Below it (every ball of a mesh up to ~50K vertices, so all of ../shared/data/labeledDb) all
  // vertices are used, exactly as before.
  constexpr double kTargetPoints = 1000.0;
  Mesh::Vertices shuffled;
  Eigen::VectorXd unusedArea;
  bool anySubsampled = false;
  for (double r : radii) anySubsampled |= V * kPi * r * r > kTargetPoints;
  if (anySubsampled) seededPrefix(verts, Eigen::VectorXd::Zero(V), V, 0xc0a7u, true, shuffled, unusedArea);
  std::vector<PointCloud> perRadius;
  for (double r : radii) {
    const double expected = V * kPi * r * r;
    const bool sub = expected > kTargetPoints;
    const int n = sub ? std::min(V, std::max(64, static_cast<int>(V * kTargetPoints / expected))) : V;
    perRadius.push_back(PointCloud{sub ? shuffled.data() : verts.data(), std::size_t(n)});
  }
  const CloudTrees ct = buildCloudTrees(perRadius);
  const auto& clouds = ct.clouds;
  const auto& trees = ct.trees;
  const std::size_t minPoints = std::min<std::size_t>(12, verts.rows());
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(F, 6 * int(radii.size()));
  parallelFaces(F, control, "descriptors: curvature", [&](int f) {
    std::vector<std::pair<std::uint32_t, double>> hits;
    std::vector<std::uint32_t> knnIdx(minPoints);
    std::vector<double> knnDist(minPoints);
    const Eigen::Vector3d c = cents.row(f).transpose();
    Eigen::Vector3d n = mesh.faceNormals().row(f).transpose();
    if (n.squaredNorm() < 0.5) n = Eigen::Vector3d::UnitZ();  // degenerate face: any frame
    // Tangent frame (t1, t2, n).
    const Eigen::Vector3d a = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d t1 = n.cross(a).normalized();
    const Eigen::Vector3d t2 = n.cross(t1);
    for (std::size_t k = 0; k < radii.size(); ++k) {
      const KdTree3& tree = *trees[k];
      const double* pts = clouds[k]->data;
      hits.clear();
      tree.radiusSearch(c.data(), radii[k] * radii[k], hits, nanoflann::SearchParams(32, 0.f, false));
      double r = radii[k];
      if (hits.size() < minPoints) {
        // Too few vertices inside the ball (coarse mesh): use the nearest ones and their radius.
        const std::size_t got = tree.knnSearch(c.data(), minPoints, knnIdx.data(), knnDist.data());
        hits.clear();
        for (std::size_t i = 0; i < got; ++i) hits.emplace_back(knnIdx[i], knnDist[i]);
        if (got > 0) r = std::max(r, std::sqrt(knnDist[got - 1]));
      }
      if (hits.size() < 6) continue;  // too few points for the quadric: flat
      Eigen::MatrixXd A(hits.size(), 6);
      Eigen::VectorXd b(hits.size());
      for (std::size_t i = 0; i < hits.size(); ++i) {
        const Eigen::Vector3d d =
            (Eigen::Map<const Eigen::Vector3d>(pts + 3 * hits[i].first) - c) / r;  // unit-scale fit
        const double x = d.dot(t1), y = d.dot(t2);
        A.row(i) << x * x, x * y, y * y, x, y, 1.0;
        b[i] = d.dot(n);
      }
      // Small ridge keeps ill-posed fits (collinear points) finite; it is negligible otherwise.
      Eigen::Matrix<double, 6, 6> AtA = A.transpose() * A;
      AtA.diagonal().array() += 1e-9 * (1.0 + AtA.diagonal().array());
      const Eigen::Matrix<double, 6, 1> p = AtA.ldlt().solve(A.transpose() * b);
      // Shape operator of the graph z(x, y) at the origin, in units of 1/r (fit was scaled by r).
      const double fx = p[3], fy = p[4], fxx = 2 * p[0], fxy = p[1], fyy = 2 * p[2];
      const double W = std::sqrt(1 + fx * fx + fy * fy);
      Eigen::Matrix2d I, II;
      I << 1 + fx * fx, fx * fy, fx * fy, 1 + fy * fy;
      II << fxx / W, fxy / W, fxy / W, fyy / W;
      const Eigen::Matrix2d S = I.inverse() * II;
      // Eigenvalues of a 2x2 matrix that is similar to a symmetric one: real.
      const double tr = S.trace(), det = S.determinant();
      const double disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
      // Sign: the normal points outwards, so a convex bump has z'' < 0; report convex as positive.
      double k1 = -(tr / 2 - disc), k2 = -(tr / 2 + disc);
      if (k1 < k2) std::swap(k1, k2);
      if (!std::isfinite(k1) || !std::isfinite(k2)) k1 = k2 = 0.0;
      // Radius ratio: curvatures scaled by the nominal radius, whatever the fit radius was.
      const double scale = radii[k] / r;
      k1 *= scale;
      k2 *= scale;
      const double H = 0.5 * (k1 + k2), K = k1 * k2;
      const double curvedness = std::sqrt(0.5 * (k1 * k1 + k2 * k2));
      // atan2 keeps umbilics defined: +1 convex sphere, -1 concave, 0 plane.
      const double shapeIndex = std::abs(k1) + std::abs(k2) < 1e-9 ? 0.0 : (2.0 / kPi) * std::atan2(k1 + k2, k1 - k2);
      out.block<1, 6>(f, 6 * k) << k1, k2, H, K, curvedness, shapeIndex;
    }
  });
  return out;
}

void computeGeodesicBlocks(const Mesh& mesh, const FaceDescriptorOptions& options, Eigen::MatrixXd& agd,
                           Eigen::MatrixXd& gsc, const RunControl& control) {
  const double s = meshScale(mesh);
  const int F = mesh.numFaces();
  const int S = std::min(options.geodesicSamples, F);
  const double inf = std::numeric_limits<double>::infinity();
  // Farthest-point sampling: the next sample is the face farthest (geodesically) from all chosen
  // ones; faces of a component without a sample are infinitely far, so every component is sampled.
  Eigen::MatrixXd D(S, F);
  Eigen::VectorXd nearest = Eigen::VectorXd::Constant(F, inf);
  std::vector<int> owner(F, -1);
  std::mt19937_64 rng(options.seed);
  int next = static_cast<int>(rng() % static_cast<std::uint64_t>(F));
  std::vector<int> sampleFace(S);
  for (int i = 0; i < S; ++i) {
    control.checkpoint(i, S, "descriptors: geodesics");
    sampleFace[i] = next;
    D.row(i) = faceGeodesicDistances(mesh, {next}, {}).transpose() * s;
    for (int f = 0; f < F; ++f)
      if (D(i, f) < nearest[f]) {
        nearest[f] = D(i, f);
        owner[f] = i;
      }
    int best = 0;
    for (int f = 1; f < F; ++f)
      if (nearest[f] > nearest[best]) best = f;
    next = best;
  }
  // Voronoi-cell area of each sample (fraction of the total area).
  Eigen::VectorXd cell = Eigen::VectorXd::Zero(S);
  for (int f = 0; f < F; ++f)
    if (owner[f] >= 0) cell[owner[f]] += mesh.faceAreas()[f];
  cell /= mesh.totalArea();
  double maxD = 0.0;
  for (int i = 0; i < S; ++i)
    for (int f = 0; f < F; ++f)
      if (std::isfinite(D(i, f))) maxD = std::max(maxD, D(i, f));
  if (!(maxD > 0.0)) maxD = 1.0;

  Eigen::VectorXd raw(F);
  for (int f = 0; f < F; ++f) {
    double sw = 0.0, sd = 0.0;
    for (int i = 0; i < S; ++i)
      if (std::isfinite(D(i, f))) {
        sw += cell[i];
        sd += cell[i] * D(i, f);
      }
    raw[f] = sw > 0.0 ? sd / sw : 0.0;
  }
  const double lo = raw.minCoeff(), hi = raw.maxCoeff();
  agd.resize(F, 3);
  agd.col(0) = hi > 0 ? Eigen::VectorXd(raw / hi) : Eigen::VectorXd::Zero(F);
  agd.col(1) = hi > lo ? Eigen::VectorXd((raw.array() - lo) / (hi - lo)) : Eigen::VectorXd::Zero(F);
  agd.col(2) = raw;

  const int nd = options.gscDistanceBins, na = options.gscAngleBins;
  std::vector<double> edges(nd);
  for (int b = 0; b < nd; ++b) edges[b] = maxD / std::pow(2.0, nd - 1 - b);
  gsc = Eigen::MatrixXd::Zero(F, nd * na);
  const auto& N = mesh.faceNormals();
  parallelFaces(F, control, "descriptors: shape contexts", [&](int f) {
    const Eigen::Vector3d nf = N.row(f).transpose();
    for (int i = 0; i < S; ++i) {
      const double d = D(i, f);
      if (!std::isfinite(d)) continue;
      const int db = static_cast<int>(std::lower_bound(edges.begin(), edges.end(), d) - edges.begin());
      const double cosang = std::clamp(nf.dot(N.row(sampleFace[i]).transpose()), -1.0, 1.0);
      const int ab = std::min(na - 1, static_cast<int>(std::acos(cosang) / kPi * na));
      gsc(f, std::min(db, nd - 1) * na + ab) += cell[i];
    }
  });
}

namespace {

std::filesystem::path cachePath(const Mesh& mesh, const FaceDescriptorOptions& o, std::uint64_t* key) {
  Hasher h;
  h.value(mesh.contentHash()).value(o.hash()).value(kCacheVersion);
  *key = h.digest();
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.psdesc", static_cast<unsigned long long>(*key));
  return o.cacheDir / name;
}

bool readCache(const std::filesystem::path& path, std::uint64_t key, int F, FaceDescriptors& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  char magic[8];
  std::uint32_t version = 0;
  std::uint64_t fileKey = 0;
  std::int32_t rows = 0, cols = 0;
  std::array<std::int32_t, 2 * kCachedLayoutBlocks> layout{};
  in.read(magic, 8);
  in.read(reinterpret_cast<char*>(&version), sizeof version);
  in.read(reinterpret_cast<char*>(&fileKey), sizeof fileKey);
  in.read(reinterpret_cast<char*>(&rows), sizeof rows);
  in.read(reinterpret_cast<char*>(&cols), sizeof cols);
  in.read(reinterpret_cast<char*>(layout.data()), sizeof layout);
  if (!in || std::memcmp(magic, kCacheMagic, 8) != 0 || version != kCacheVersion || fileKey != key || rows != F)
    return false;
  for (int b = 0; b < kCachedLayoutBlocks; ++b)
    if (layout[b] != out.blockBegin[b] || layout[kCachedLayoutBlocks + b] != out.blockSize[b]) return false;
  if (cols != out.blockBegin.back() + out.blockSize.back()) return false;
  Eigen::MatrixXd v(rows, cols);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(sizeof(double) * rows * cols));
  if (!in || in.peek() != std::char_traits<char>::eof()) return false;
  if (!v.allFinite()) return false;
  out.values = std::move(v);
  out.fromCache = true;
  return true;
}

void writeCache(const std::filesystem::path& path, std::uint64_t key, const FaceDescriptors& d) {
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  writeFileAtomically(
      path,
      [&](std::ostream& os) {
        const std::uint32_t version = kCacheVersion;
        const std::int32_t rows = static_cast<std::int32_t>(d.values.rows()),
                           cols = static_cast<std::int32_t>(d.values.cols());
        std::array<std::int32_t, 2 * kCachedLayoutBlocks> layout{};
        for (int b = 0; b < kCachedLayoutBlocks; ++b) {
          layout[b] = d.blockBegin[b];
          layout[kCachedLayoutBlocks + b] = d.blockSize[b];
        }
        os.write(kCacheMagic, 8);
        os.write(reinterpret_cast<const char*>(&version), sizeof version);
        os.write(reinterpret_cast<const char*>(&key), sizeof key);
        os.write(reinterpret_cast<const char*>(&rows), sizeof rows);
        os.write(reinterpret_cast<const char*>(&cols), sizeof cols);
        os.write(reinterpret_cast<const char*>(layout.data()), sizeof layout);
        os.write(reinterpret_cast<const char*>(d.values.data()),
                 static_cast<std::streamsize>(sizeof(double) * d.values.size()));
      },
      true);
}

}  // namespace

FaceDescriptors computeFaceDescriptors(const Mesh& mesh, const FaceDescriptorOptions& options,
                                       const RunControl& control) {
  validate(options);
  const double s = meshScale(mesh);
  const int F = mesh.numFaces();
  FaceDescriptors out;
  descriptorLayout(options, out.blockBegin, out.blockSize);
  std::uint64_t key = 0;
  std::filesystem::path path;
  if (!options.cacheDir.empty()) {
    path = cachePath(mesh, options, &key);
    if (readCache(path, key, F, out)) return out;
  }
  using Clock = std::chrono::steady_clock;
  if (options.spinImages) {
    // The first five blocks come from (or go to) the cache entry of the default options, so that
    // turning spin images on recomputes only the Spin block.
    FaceDescriptorOptions base = options;
    base.spinImages = false;
    const FaceDescriptors b = computeFaceDescriptors(mesh, base, control.sub(0.0, 0.85));
    out.values.resize(F, out.blockBegin.back() + out.blockSize.back());
    out.values.leftCols(b.dims()) = b.values;
    out.seconds = b.seconds;
    const auto t0 = Clock::now();
    out.values.middleCols(out.blockBegin[5], out.blockSize[5]) = computeSpinImageBlock(
        mesh, options.spinRadius, options.spinAlphaBins, options.spinBetaBins, control.sub(0.85, 1.0));
    out.seconds[int(DescriptorBlock::Spin)] = std::chrono::duration<double>(Clock::now() - t0).count();
    out.values = out.values.array().isFinite().select(out.values, 0.0);
    if (!path.empty()) writeCache(path, key, out);
    return out;
  }
  out.values.resize(F, out.blockBegin.back() + out.blockSize.back());
  auto timed = [&](DescriptorBlock b, auto fn) {
    const auto t0 = Clock::now();
    fn();
    out.seconds[int(b)] = std::chrono::duration<double>(Clock::now() - t0).count();
  };
  // Stage fractions roughly follow the measured cost of each block.
  timed(DescriptorBlock::Pca, [&] {
    out.values.middleCols(out.blockBegin[0], out.blockSize[0]) =
        computePcaBlock(mesh, options.pcaRadii, control.sub(0.0, 0.2));
  });
  timed(DescriptorBlock::Curvature, [&] {
    out.values.middleCols(out.blockBegin[1], out.blockSize[1]) =
        computeCurvatureBlock(mesh, options.curvatureRadii, control.sub(0.2, 0.4));
  });
  timed(DescriptorBlock::Sdf, [&] {
    ShapeDiameterOptions so;
    so.raysPerFace = options.sdfRays;
    so.seed = options.seed;
    const ShapeDiameterResult sdf = computeShapeDiameter(mesh, so, control.sub(0.4, 0.7));
    std::vector<double> finite;
    for (int f = 0; f < F; ++f)
      if (std::isfinite(sdf.values[f])) finite.push_back(sdf.values[f]);
    double median = 0.0;
    if (!finite.empty()) {
      std::nth_element(finite.begin(), finite.begin() + finite.size() / 2, finite.end());
      median = finite[finite.size() / 2];
    }
    const int c = out.blockBegin[2];
    for (int f = 0; f < F; ++f) {
      const double v = (std::isfinite(sdf.values[f]) ? sdf.values[f] : median) * s;
      const double nv = sdf.normalized.size() == F && std::isfinite(sdf.normalized[f]) ? sdf.normalized[f] : 0.5;
      out.values(f, c) = v;
      out.values(f, c + 1) = std::log1p(4.0 * v);
      out.values(f, c + 2) = nv;
    }
  });
  Eigen::MatrixXd agd, gsc;
  const auto t0 = Clock::now();
  computeGeodesicBlocks(mesh, options, agd, gsc, control.sub(0.7, 1.0));
  const double tg = std::chrono::duration<double>(Clock::now() - t0).count();
  out.seconds[int(DescriptorBlock::Agd)] = 0.5 * tg;  // the two blocks share their distances
  out.seconds[int(DescriptorBlock::Gsc)] = 0.5 * tg;
  out.values.middleCols(out.blockBegin[3], out.blockSize[3]) = agd;
  out.values.middleCols(out.blockBegin[4], out.blockSize[4]) = gsc;
  // Any residual non-finite value (degenerate input) becomes 0 so that classifiers stay defined.
  out.values = out.values.array().isFinite().select(out.values, 0.0);
  if (!path.empty()) writeCache(path, key, out);
  return out;
}

}  // namespace partscope
