#include "methods/partial/bilateral.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <random>
#include <string>

#include "geometry/geodesics.h"
#include "util/errors.h"

namespace partscope {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Largest L1 distance between two histograms that each sum to 1: the dissimilarity given to a
// pair of matches that has no descriptor (coincident or unreachable points).
constexpr double kMaxL1 = 2.0;

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void checkMesh(const Mesh& mesh, const char* what) {
  if (!mesh.hasSurface())
    throw InvalidInput(std::string(what) + ": mesh '" + mesh.name() + "' has no faces or zero area");
}

void checkMapOptions(const BilateralMapOptions& o) {
  if (o.bins < 1) throw InvalidInput("bilateral map: bins must be >= 1");
  if (!(o.width > 0.0) || !std::isfinite(o.width)) throw InvalidInput("bilateral map: width must be > 0");
}

struct Workspace {
  std::vector<double> dist;  // distance to the path, +inf when untouched
  std::vector<int> touched;
  std::vector<int> path;
};

// The region of interest and its histogram for the ordered pair (i, j); out has options.bins
// entries. Returns false (out zero) for coincident points or points in different components.
bool bilateralInto(const Mesh& mesh, const std::vector<double>& weights, const FeatureSet& fs, int i, int j,
                   const BilateralMapOptions& o, Workspace& ws, float* out, std::vector<int>* region,
                   std::vector<int>* regionBins) {
  std::fill(out, out + o.bins, 0.0f);
  const int F = mesh.numFaces();
  const int p = fs.faces[static_cast<std::size_t>(i)], q = fs.faces[static_cast<std::size_t>(j)];
  const auto dp = fs.distances.row(i);
  const auto dq = fs.distances.row(j);
  const double delta = dp(q);
  if (p == q || !(delta > 0.0) || !std::isfinite(delta)) return false;
  const FaceAdjacency& adj = mesh.adjacency();
  const double toUnit = 1.0 / fs.unit;
  // Shortest path q -> p: descend d(p, .) through the neighbour with the smallest d(p, y) + w(x, y).
  ws.path.clear();
  int x = q;
  ws.path.push_back(x);
  for (int steps = 0; x != p && steps < F; ++steps) {
    int best = -1;
    double bestValue = kInf;
    for (int k = adj.offsets[x]; k < adj.offsets[x + 1]; ++k) {
      const int y = adj.neighbours[k];
      const double v = dp(y) + weights[k] * toUnit;
      if (dp(y) < dp(x) && v < bestValue) {
        bestValue = v;
        best = y;
      }
    }
    if (best < 0) break;  // cannot happen on an exact field; the partial path still anchors the region
    x = best;
    ws.path.push_back(x);
  }
  // Distance to the path, Dijkstra from every path face, stopped at width * delta.
  if (ws.dist.size() != static_cast<std::size_t>(F)) ws.dist.assign(static_cast<std::size_t>(F), kInf);
  for (int f : ws.touched) ws.dist[static_cast<std::size_t>(f)] = kInf;
  ws.touched.clear();
  const double cutoff = o.width * delta;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  for (int f : ws.path) {
    if (ws.dist[static_cast<std::size_t>(f)] == 0.0) continue;
    ws.dist[static_cast<std::size_t>(f)] = 0.0;
    ws.touched.push_back(f);
    heap.emplace(0.0, f);
  }
  while (!heap.empty()) {
    const auto [d, u] = heap.top();
    heap.pop();
    if (d > ws.dist[static_cast<std::size_t>(u)]) continue;
    for (int k = adj.offsets[u]; k < adj.offsets[u + 1]; ++k) {
      const int v = adj.neighbours[k];
      const double nd = d + weights[k] * toUnit;
      if (nd >= cutoff || nd >= ws.dist[static_cast<std::size_t>(v)]) continue;
      if (ws.dist[static_cast<std::size_t>(v)] == kInf) ws.touched.push_back(v);
      ws.dist[static_cast<std::size_t>(v)] = nd;
      heap.emplace(nd, v);
    }
  }
  // Region of interest = initial region (near the path) AND filtering region (within delta of
  // both points); bins of d(p, x) over [0, delta].
  double total = 0.0;
  std::vector<double> acc(static_cast<std::size_t>(o.bins), 0.0);
  for (int f : ws.touched) {
    if (!(dp(f) <= delta && dq(f) <= delta)) continue;
    const int b = std::min(o.bins - 1, static_cast<int>(std::floor(dp(f) / delta * o.bins)));
    const double a = mesh.faceAreas()[f];
    acc[static_cast<std::size_t>(b)] += a;
    total += a;
    if (region) region->push_back(f);
    if (regionBins) regionBins->push_back(b);
  }
  if (!(total > 0.0)) return false;
  for (int b = 0; b < o.bins; ++b) out[b] = static_cast<float>(acc[static_cast<std::size_t>(b)] / total);
  return true;
}

float l1(const float* a, const float* b, int n) {
  float s = 0.0f;
  for (int k = 0; k < n; ++k) s += std::abs(a[k] - b[k]);
  return s;
}

// A signature of the descriptors that exist (rows of coincident or unreachable pairs are zero).
ShapeSignature signatureOfRows(const DescriptorRows& all) {
  ShapeSignature s;
  std::vector<Eigen::Index> rows;
  for (Eigen::Index r = 0; r < all.rows(); ++r)
    if (all.row(r).sum() > 0.0f) rows.push_back(r);
  s.maps.resize(static_cast<Eigen::Index>(rows.size()), all.cols());
  for (std::size_t k = 0; k < rows.size(); ++k) s.maps.row(static_cast<Eigen::Index>(k)) = all.row(rows[k]);
  return s;
}

void checkMatchOptions(const PartialMatchOptions& o) {
  checkMapOptions(o.map);
  if (o.features < 3) throw InvalidInput("partial matching: features must be >= 3");
  if (!(o.alpha >= 0.0) || !std::isfinite(o.alpha)) throw InvalidInput("partial matching: alpha must be >= 0");
  if (!(o.keepFraction > 0.0 && o.keepFraction <= 1.0))
    throw InvalidInput("partial matching: keepFraction must be in (0, 1]");
  if (o.filterPasses < 0) throw InvalidInput("partial matching: filterPasses must be >= 0");
  if (!(o.geodesicExtent > 0.0 && o.geodesicExtent <= 1.0))
    throw InvalidInput("partial matching: geodesicExtent must be in (0, 1]");
}

double longestFinite(const FeatureSet& fs) {
  double m = 0.0;
  for (Eigen::Index r = 0; r < fs.distances.rows(); ++r)
    for (Eigen::Index c = 0; c < fs.distances.cols(); ++c)
      if (std::isfinite(fs.distances(r, c))) m = std::max(m, fs.distances(r, c));
  return m;
}

}  // namespace

int areaWeightedFace(const Mesh& mesh, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double r = std::uniform_real_distribution<double>(0.0, mesh.totalArea())(rng);
  double acc = 0.0;
  for (int f = 0; f < mesh.numFaces(); ++f) {
    acc += mesh.faceAreas()[f];
    if (acc >= r) return f;
  }
  return mesh.numFaces() - 1;
}

FeatureSet featureSetFromFaces(const Mesh& mesh, std::vector<int> faces, const RunControl& control) {
  checkMesh(mesh, "feature points");
  for (int f : faces)
    if (f < 0 || f >= mesh.numFaces())
      throw InvalidInput("feature points: face " + std::to_string(f) + " out of range");
  FeatureSet fs;
  fs.unit = std::sqrt(mesh.totalArea());
  fs.faces = std::move(faces);
  fs.distances.resize(static_cast<Eigen::Index>(fs.faces.size()), mesh.numFaces());
  tbb::parallel_for(std::size_t(0), fs.faces.size(), std::size_t(1), [&](std::size_t k) {
    control.throwIfCancelled();
    fs.distances.row(static_cast<Eigen::Index>(k)) = faceGeodesicDistances(mesh, {fs.faces[k]}).transpose() / fs.unit;
  });
  control.throwIfCancelled();
  return fs;
}

FeatureSet sampleFeaturePoints(const Mesh& mesh, int count, std::uint64_t seed, const RunControl& control) {
  checkMesh(mesh, "feature points");
  if (count < 1) throw InvalidInput("feature points: count must be >= 1");
  const int F = mesh.numFaces();
  const int n = std::min(count, F);
  FeatureSet fs;
  fs.unit = std::sqrt(mesh.totalArea());
  fs.distances.resize(n, F);
  const int first = areaWeightedFace(mesh, seed * 0x9E3779B97F4A7C15ull + 0xB11A7);
  Eigen::VectorXd nearest = Eigen::VectorXd::Constant(F, kInf);
  int next = first;
  for (int k = 0; k < n; ++k) {
    control.checkpoint(static_cast<std::size_t>(k), static_cast<std::size_t>(n), "feature points");
    fs.faces.push_back(next);
    fs.distances.row(k) = faceGeodesicDistances(mesh, {next}).transpose() / fs.unit;
    nearest = nearest.cwiseMin(fs.distances.row(k).transpose());
    // Farthest face; unreachable (another component) counts as farthest; ties: smallest id.
    double best = -1.0;
    for (int f = 0; f < F; ++f) {
      const double d = nearest[f];
      if (d > best) {
        best = d;
        next = f;
      }
    }
  }
  return fs;
}

Eigen::VectorXd bilateralMap(const Mesh& mesh, const FeatureSet& fs, int i, int j, const BilateralMapOptions& o,
                             std::vector<int>* regionOut, std::vector<int>* binOut) {
  checkMapOptions(o);
  const int n = static_cast<int>(fs.faces.size());
  if (i < 0 || j < 0 || i >= n || j >= n || fs.distances.cols() != mesh.numFaces())
    throw InvalidInput("bilateral map: feature index out of range or feature set of another mesh");
  const std::vector<double> w = dualGraphWeights(mesh);
  Workspace ws;
  std::vector<float> out(static_cast<std::size_t>(o.bins));
  if (regionOut) regionOut->clear();
  if (binOut) binOut->clear();
  bilateralInto(mesh, w, fs, i, j, o, ws, out.data(), regionOut, binOut);
  Eigen::VectorXd v(o.bins);
  for (int b = 0; b < o.bins; ++b) v[b] = out[static_cast<std::size_t>(b)];
  return v;
}

DescriptorRows bilateralMaps(const Mesh& mesh, const FeatureSet& fs, const BilateralMapOptions& o,
                             const RunControl& control) {
  checkMapOptions(o);
  if (fs.distances.cols() != mesh.numFaces() || fs.distances.rows() != static_cast<Eigen::Index>(fs.faces.size()))
    throw InvalidInput("bilateral maps: feature set of another mesh");
  const int n = static_cast<int>(fs.faces.size());
  const std::vector<double> w = dualGraphWeights(mesh);
  // Row-major storage so that each descriptor is contiguous.
  DescriptorRows out = DescriptorRows::Zero(static_cast<Eigen::Index>(n) * n, o.bins);
  tbb::enumerable_thread_specific<Workspace> spaces;
  tbb::parallel_for(0, n, 1, [&](int i) {
    control.throwIfCancelled();
    Workspace& ws = spaces.local();
    for (int j = 0; j < n; ++j)
      if (i != j)
        bilateralInto(mesh, w, fs, i, j, o, ws, out.row(static_cast<Eigen::Index>(i) * n + j).data(), nullptr, nullptr);
  });
  control.throwIfCancelled();
  return out;
}

DescriptorRows geodesicMaps(const Mesh& mesh, const FeatureSet& fs, double extent, int bins) {
  if (!(extent > 0.0 && extent <= 1.0) || bins < 1) throw InvalidInput("geodesic maps: extent in (0, 1], bins >= 1");
  if (fs.distances.cols() != mesh.numFaces()) throw InvalidInput("geodesic maps: feature set of another mesh");
  const double range = extent * longestFinite(fs);
  DescriptorRows out = DescriptorRows::Zero(fs.distances.rows(), bins);
  if (!(range > 0.0)) return out;
  for (Eigen::Index k = 0; k < fs.distances.rows(); ++k) {
    double total = 0.0;
    std::vector<double> acc(static_cast<std::size_t>(bins), 0.0);
    for (int f = 0; f < mesh.numFaces(); ++f) {
      const double d = fs.distances(k, f);
      if (!(d <= range)) continue;
      const int b = std::min(bins - 1, static_cast<int>(std::floor(d / range * bins)));
      acc[static_cast<std::size_t>(b)] += mesh.faceAreas()[f];
      total += mesh.faceAreas()[f];
    }
    if (total > 0.0)
      for (int b = 0; b < bins; ++b) out(k, b) = static_cast<float>(acc[static_cast<std::size_t>(b)] / total);
  }
  return out;
}

PartialMatchResult matchPartial(const Mesh& a, const Mesh& b, const PartialMatchOptions& o, const RunControl& control) {
  checkMatchOptions(o);
  checkMesh(a, "partial matching");
  checkMesh(b, "partial matching");
  FeatureSet fa = sampleFeaturePoints(a, o.features, o.seed, control.sub(0.0, 0.2));
  FeatureSet fb = sampleFeaturePoints(b, o.features, o.seed, control.sub(0.2, 0.4));
  return matchPartial(a, std::move(fa), b, std::move(fb), o, control.sub(0.4, 1.0));
}

PartialMatchResult matchPartial(const Mesh& a, FeatureSet fa, const Mesh& b, FeatureSet fb,
                                const PartialMatchOptions& o, const RunControl& control) {
  checkMatchOptions(o);
  checkMesh(a, "partial matching");
  checkMesh(b, "partial matching");
  if (fa.distances.cols() != a.numFaces() || fb.distances.cols() != b.numFaces())
    throw InvalidInput("partial matching: feature sets do not belong to the meshes");
  PartialMatchResult res;
  const int nA = static_cast<int>(fa.faces.size()), nB = static_cast<int>(fb.faces.size());
  if (nA < 2 || nB < 2) {
    const Mesh& m = nA < 2 ? a : b;
    throw InvalidInput("partial matching: mesh '" + m.name() + "' gives " + std::to_string(nA < 2 ? nA : nB) +
                       " feature point(s) (it has " + std::to_string(m.numFaces()) +
                       " face(s)); at least 2 are needed");
  }
  const bool bilateral = o.descriptor == PartialMatchOptions::Descriptor::Bilateral;
  auto t0 = std::chrono::steady_clock::now();
  DescriptorRows DA, DB;
  if (bilateral) {
    DA = bilateralMaps(a, fa, o.map, control.sub(0.0, 0.45));
    DB = bilateralMaps(b, fb, o.map, control.sub(0.45, 0.9));
  } else {
    DA = geodesicMaps(a, fa, o.geodesicExtent, o.map.bins);
    DB = geodesicMaps(b, fb, o.geodesicExtent, o.map.bins);
  }
  res.descriptorSeconds = secondsSince(t0);
  t0 = std::chrono::steady_clock::now();
  const int bins = static_cast<int>(DA.cols());
  std::vector<char> validB(static_cast<std::size_t>(DB.rows()));
  for (Eigen::Index r = 0; r < DB.rows(); ++r) validB[static_cast<std::size_t>(r)] = DB.row(r).sum() > 0.0f;

  // Step 1: candidates. Bilateral: each map of A votes for the two matches implied by its most
  // similar map of B; each feature takes the match with most votes (ties: lowest index of B).
  // GeodesicMap: each feature takes the most similar single-point descriptor.
  std::vector<int> pi(static_cast<std::size_t>(nA), -1);
  std::vector<int> votesOf(static_cast<std::size_t>(nA), 0);
  if (bilateral) {
    std::vector<int> nearest(static_cast<std::size_t>(DA.rows()), -1);
    tbb::parallel_for(Eigen::Index(0), DA.rows(), Eigen::Index(1), [&](Eigen::Index r) {
      if (!(DA.row(r).sum() > 0.0f)) return;
      float best = std::numeric_limits<float>::infinity();
      int arg = -1;
      for (Eigen::Index s = 0; s < DB.rows(); ++s) {
        if (!validB[static_cast<std::size_t>(s)]) continue;
        const float d = l1(DA.row(r).data(), DB.row(s).data(), bins);
        if (d < best) {
          best = d;
          arg = static_cast<int>(s);
        }
      }
      nearest[static_cast<std::size_t>(r)] = arg;
    });
    control.throwIfCancelled();
    Eigen::MatrixXi votes = Eigen::MatrixXi::Zero(nA, nB);
    for (Eigen::Index r = 0; r < DA.rows(); ++r) {
      const int s = nearest[static_cast<std::size_t>(r)];
      if (s < 0) continue;
      ++votes(static_cast<int>(r / nA), s / nB);
      ++votes(static_cast<int>(r % nA), s % nB);
    }
    for (int p = 0; p < nA; ++p) {
      int best = 0, arg = -1;
      for (int q = 0; q < nB; ++q)
        if (votes(p, q) > best) {
          best = votes(p, q);
          arg = q;
        }
      pi[static_cast<std::size_t>(p)] = arg;
      votesOf[static_cast<std::size_t>(p)] = best;
    }
  } else {
    for (int p = 0; p < nA; ++p) {
      if (!(DA.row(p).sum() > 0.0f)) continue;
      float best = std::numeric_limits<float>::infinity();
      for (int q = 0; q < nB; ++q) {
        if (!validB[static_cast<std::size_t>(q)]) continue;
        const float d = l1(DA.row(p).data(), DB.row(q).data(), bins);
        if (d < best) {
          best = d;
          pi[static_cast<std::size_t>(p)] = q;
        }
      }
    }
  }
  std::vector<int> kept;
  for (int p = 0; p < nA; ++p)
    if (pi[static_cast<std::size_t>(p)] >= 0) kept.push_back(p);
  auto makeMatch = [&](int p, double consistency) {
    PointMatch m;
    m.featureA = p;
    m.featureB = pi[static_cast<std::size_t>(p)];
    m.faceA = fa.faces[static_cast<std::size_t>(p)];
    m.faceB = fb.faces[static_cast<std::size_t>(m.featureB)];
    m.votes = votesOf[static_cast<std::size_t>(p)];
    m.consistency = consistency;
    return m;
  };
  for (int p : kept) res.candidates.push_back(makeMatch(p, 0.0));

  // Step 2: eq. 5.3 over the matches still kept, both terms min-max normalised to [0, 1], alpha
  // on the geodesic term; the keepFraction best are kept; filterPasses times.
  const double cap = std::max(longestFinite(fa), longestFinite(fb));  // for unreachable pairs
  auto geo = [&](const FeatureSet& fs, int i, int j) {
    const double d = fs.distances(i, fs.faces[static_cast<std::size_t>(j)]);
    return std::isfinite(d) ? d : cap;
  };
  auto dissim = [&](int p, int q) -> double {
    const int r = pi[static_cast<std::size_t>(p)], s = pi[static_cast<std::size_t>(q)];
    if (bilateral) {
      if (r == s) return kMaxL1;
      const Eigen::Index ra = static_cast<Eigen::Index>(p) * nA + q, rb = static_cast<Eigen::Index>(r) * nB + s;
      if (!(DA.row(ra).sum() > 0.0f) || !validB[static_cast<std::size_t>(rb)]) return kMaxL1;
      return l1(DA.row(ra).data(), DB.row(rb).data(), bins);
    }
    return 0.5 * (l1(DA.row(p).data(), DB.row(r).data(), bins) + l1(DA.row(q).data(), DB.row(s).data(), bins));
  };
  std::vector<double> cost(static_cast<std::size_t>(nA), 0.0);
  for (int pass = 0; pass < o.filterPasses && kept.size() > 1; ++pass) {
    control.throwIfCancelled();
    const std::size_t K = kept.size();
    std::vector<double> c1(K, 0.0), c2(K, 0.0);
    for (std::size_t x = 0; x < K; ++x)
      for (std::size_t y = 0; y < K; ++y) {
        if (x == y) continue;
        const int p = kept[x], q = kept[y];
        c1[x] += dissim(p, q);
        c2[x] += std::abs(geo(fa, p, q) - geo(fb, pi[static_cast<std::size_t>(p)], pi[static_cast<std::size_t>(q)]));
      }
    auto normalise = [](std::vector<double>& v) {
      const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
      const double a = *lo, span = *hi - *lo;
      for (double& x : v) x = span > 0.0 ? (x - a) / span : 0.0;
    };
    normalise(c1);
    normalise(c2);
    std::vector<std::size_t> order(K);
    std::iota(order.begin(), order.end(), std::size_t(0));
    for (std::size_t x = 0; x < K; ++x) cost[static_cast<std::size_t>(kept[x])] = c1[x] + o.alpha * c2[x];
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return cost[static_cast<std::size_t>(kept[x])] < cost[static_cast<std::size_t>(kept[y])];
    });
    const std::size_t keep = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(o.keepFraction * K)));
    std::vector<int> next;
    for (std::size_t k = 0; k < keep; ++k) next.push_back(kept[order[k]]);
    std::sort(next.begin(), next.end());
    kept = std::move(next);
  }
  for (int p : kept) res.matches.push_back(makeMatch(p, cost[static_cast<std::size_t>(p)]));
  res.matchSeconds = secondsSince(t0);
  res.featuresA = std::move(fa);
  res.featuresB = std::move(fb);
  return res;
}

std::vector<int> featurePatches(const Mesh& mesh, const FeatureSet& fs, const std::vector<int>& features,
                                double radius) {
  if (fs.distances.cols() != mesh.numFaces()) throw InvalidInput("feature patches: feature set of another mesh");
  if (!(radius >= 0.0)) throw InvalidInput("feature patches: radius must be >= 0");
  for (int k : features)
    if (k < 0 || k >= fs.distances.rows()) throw InvalidInput("feature patches: feature index out of range");
  std::vector<int> out(static_cast<std::size_t>(mesh.numFaces()), -1);
  for (int f = 0; f < mesh.numFaces(); ++f) {
    double best = radius;
    for (std::size_t k = 0; k < features.size(); ++k) {
      const double d = fs.distances(features[k], f);
      if (d <= best && (out[static_cast<std::size_t>(f)] < 0 || d < best)) {
        best = d;
        out[static_cast<std::size_t>(f)] = static_cast<int>(k);
      }
    }
  }
  return out;
}

ShapeSignature bilateralSignature(const Mesh& mesh, int features, const BilateralMapOptions& o, std::uint64_t seed,
                                  const RunControl& control) {
  checkMapOptions(o);
  if (features < 2) throw InvalidInput("bilateral signature: features must be >= 2");
  const FeatureSet fs = sampleFeaturePoints(mesh, features, seed, control.sub(0.0, 0.5));
  const DescriptorRows all = bilateralMaps(mesh, fs, o, control.sub(0.5, 1.0));
  return signatureOfRows(all);
}

ShapeSignature geodesicMapSignature(const Mesh& mesh, int features, double extent, int bins, std::uint64_t seed,
                                    const RunControl& control) {
  if (features < 1) throw InvalidInput("geodesic-map signature: features must be >= 1");
  const FeatureSet fs = sampleFeaturePoints(mesh, features, seed, control);
  const DescriptorRows all = geodesicMaps(mesh, fs, extent, bins);
  return signatureOfRows(all);
}

double signatureDistance(const ShapeSignature& a, const ShapeSignature& b) {
  if (a.maps.rows() == 0 || b.maps.rows() == 0) return kInf;
  if (a.maps.cols() != b.maps.cols()) throw InvalidInput("signature distance: descriptors of different sizes");
  const DescriptorRows& A = a.maps;
  const DescriptorRows& B = b.maps;
  const int bins = static_cast<int>(A.cols());
  std::vector<float> minB(static_cast<std::size_t>(B.rows()), std::numeric_limits<float>::infinity());
  double sumA = 0.0;
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    float best = std::numeric_limits<float>::infinity();
    for (Eigen::Index j = 0; j < B.rows(); ++j) {
      const float d = l1(A.row(i).data(), B.row(j).data(), bins);
      best = std::min(best, d);
      minB[static_cast<std::size_t>(j)] = std::min(minB[static_cast<std::size_t>(j)], d);
    }
    sumA += best;
  }
  double sumB = 0.0;
  for (float v : minB) sumB += v;
  return sumA + sumB;
}

}  // namespace partscope
