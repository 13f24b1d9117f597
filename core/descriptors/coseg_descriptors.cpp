#include "descriptors/coseg_descriptors.h"

#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "geometry/geodesics.h"
#include "geometry/upright.h"
#include "learning/emd.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/hash.h"

namespace partscope {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr std::uint32_t kCacheVersion = 5;  // 3: geometry/upright.h base distances; 4: descriptor set; 5: given up
constexpr char kSdfMagic[8] = {'P', 'S', 'C', 'O', 'S', 'D', 'F', '1'};
constexpr char kCacheMagic[8] = {'P', 'S', 'C', 'O', 'S', 'E', 'G', '1'};

// Fills non-finite entries of a per-face column with the mean of finite neighbours, sweeping until
// nothing changes; what remains (isolated) gets the median of the finite values (0.5 if none).
int fillNonFinite(const Mesh& mesh, Eigen::Ref<Eigen::VectorXd> v) {
  const FaceAdjacency& adj = mesh.adjacency();
  int filled = 0;
  std::vector<int> todo;
  for (int f = 0; f < mesh.numFaces(); ++f)
    if (!std::isfinite(v[f])) todo.push_back(f);
  filled = static_cast<int>(todo.size());
  while (!todo.empty()) {
    std::vector<int> next;
    std::vector<std::pair<int, double>> updates;
    for (int f : todo) {
      double s = 0.0;
      int c = 0;
      for (int k = adj.offsets[f]; k < adj.offsets[f + 1]; ++k)
        if (std::isfinite(v[adj.neighbours[k]])) {
          s += v[adj.neighbours[k]];
          ++c;
        }
      if (c)
        updates.emplace_back(f, s / c);
      else
        next.push_back(f);
    }
    if (updates.empty()) break;
    for (auto [f, x] : updates) v[f] = x;  // Jacobi-style: the result does not depend on order
    todo.swap(next);
  }
  if (!todo.empty()) {
    std::vector<double> finite;
    for (int f = 0; f < mesh.numFaces(); ++f)
      if (std::isfinite(v[f])) finite.push_back(v[f]);
    double med = 0.5;
    if (!finite.empty()) {
      std::nth_element(finite.begin(), finite.begin() + finite.size() / 2, finite.end());
      med = finite[finite.size() / 2];
    }
    for (int f : todo) v[f] = med;
  }
  return filled;
}
}  // namespace

Eigen::Vector3d cosegUpEstimate(const Mesh& mesh, const CosegUprightOptions& options) {
  switch (options.method) {
    case CosegUprightMethod::PrincipalAxis:
      return uprightFrame(mesh, options).up;
    case CosegUprightMethod::Stability:
      return estimateUpAxis(mesh, Eigen::Vector3d::UnitY());
    case CosegUprightMethod::FileY:
      return Eigen::Vector3d::UnitY();
    case CosegUprightMethod::Given:
      break;
  }
  if (!options.up.allFinite() || options.up.norm() < 1e-12)
    throw InvalidInput("coseg descriptors: the given up vector must be finite and non-zero");
  return options.up.normalized();
}

UprightFrame uprightFrame(const Mesh& mesh, const CosegUprightOptions& options) {
  const int F = mesh.numFaces();
  if (F == 0) throw InvalidInput("uprightFrame: mesh has no faces");
  if (!(options.baseFraction > 0.0 && options.baseFraction < 1.0))
    throw InvalidInput("uprightFrame: baseFraction in (0, 1)");
  const Eigen::VectorXd& a = mesh.faceAreas();
  const auto& C = mesh.faceCentroids();
  double A = a.sum();
  Eigen::VectorXd w = A > 0.0 ? Eigen::VectorXd(a / A) : Eigen::VectorXd::Constant(F, 1.0 / F);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int f = 0; f < F; ++f) mean += w[f] * C.row(f).transpose();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int f = 0; f < F; ++f) {
    const Eigen::Vector3d d = C.row(f).transpose() - mean;
    cov += w[f] * d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  Eigen::Vector3d up = es.eigenvectors().col(2);  // largest variance
  // Sign: the heavier end is the bottom. The area-weighted third moment along the axis is positive
  // when mass gathers at the low end with a tail towards the top.
  double m3 = 0.0;
  for (int f = 0; f < F; ++f) m3 += w[f] * std::pow((C.row(f).transpose() - mean).dot(up), 3);
  if (m3 < 0.0) up = -up;
  // Deterministic sign for symmetric shapes: largest component positive when m3 ~ 0.
  if (std::abs(m3) < 1e-15) {
    Eigen::Index i;
    up.cwiseAbs().maxCoeff(&i);
    if (up[i] < 0) up = -up;
  }
  UprightFrame fr;
  fr.up = up.normalized();
  fr.method = "fallback: principal axis, heavier end down";
  double lo = 1e300, hi = -1e300;
  for (int f = 0; f < F; ++f) {
    const double t = C.row(f).dot(fr.up);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  const double cut = lo + options.baseFraction * (hi - lo);
  for (int f = 0; f < F; ++f)
    if (C.row(f).dot(fr.up) <= cut) fr.baseFaces.push_back(f);
  return fr;
}

namespace {
// Columns 0 and 1 of the Intrinsic set (see the header). Farthest-point sampling on the dual graph:
// the first source is the face farthest (Euclidean) from the area-weighted centroid (deterministic),
// each next one the face farthest from all chosen so far (unreachable faces count as infinitely
// far, so every connected component gets a source). Each source's distance field is kept, so the
// AGD and the extremity test need no further Dijkstra runs.
void intrinsicColumns(const Mesh& mesh, int numSources, Eigen::Ref<Eigen::MatrixXd> out, const RunControl& control) {
  const int F = mesh.numFaces();
  const auto& C = mesh.faceCentroids();
  const Eigen::VectorXd& a = mesh.faceAreas();
  Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
  const double A = a.sum();
  for (int f = 0; f < F; ++f) mean += (A > 0.0 ? a[f] / A : 1.0 / F) * C.row(f);
  int first = 0;
  double best = -1.0;
  for (int f = 0; f < F; ++f)
    if (const double d = (C.row(f) - mean).squaredNorm(); d > best) best = d, first = f;
  const int S = std::min(numSources, F);
  std::vector<int> sources{first};
  std::vector<Eigen::VectorXd> fields;
  fields.push_back(faceGeodesicDistances(mesh, {first}, control));
  Eigen::VectorXd nearest = fields.back();
  double coverRadius = 0.0;  // distance of the last sample picked to the earlier ones (finite part)
  while (static_cast<int>(sources.size()) < S) {
    control.checkpoint(static_cast<int>(sources.size()), S, "average geodesic distance");
    int next = -1;
    double far = -1.0;
    for (int f = 0; f < F; ++f) {
      const double d = std::isfinite(nearest[f]) ? nearest[f] : std::numeric_limits<double>::max();
      if (d > far) far = d, next = f;
    }
    if (next < 0 || far <= 0.0) break;  // fewer distinct faces than sources
    if (far < std::numeric_limits<double>::max()) coverRadius = far;
    sources.push_back(next);
    fields.push_back(faceGeodesicDistances(mesh, {next}, control));
    nearest = nearest.cwiseMin(fields.back());
  }
  // AGD: mean finite distance to the sources (so per connected component).
  Eigen::VectorXd agd(F);
  tbb::parallel_for(0, F, [&](int f) {
    double s = 0.0;
    int c = 0;
    for (const auto& fld : fields)
      if (std::isfinite(fld[f])) s += fld[f], ++c;
    agd[f] = c ? s / c : std::numeric_limits<double>::quiet_NaN();
  });
  double lo = 1e300, hi = -1e300;
  for (int f = 0; f < F; ++f)
    if (std::isfinite(agd[f])) lo = std::min(lo, agd[f]), hi = std::max(hi, agd[f]);
  std::vector<double> sourceAgd;
  for (int s : sources) sourceAgd.push_back(agd[s]);
  std::vector<double> sorted = sourceAgd;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double medianAgd = sorted[sorted.size() / 2];
  // Extremities: samples whose AGD is maximal among the samples within 2 x the covering radius.
  const double radius = 2.0 * coverRadius;
  std::vector<int> extremities;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    if (!(sourceAgd[i] >= medianAgd)) continue;
    bool isMax = true;
    for (std::size_t j = 0; j < sources.size() && isMax; ++j)
      if (j != i && fields[i][sources[j]] <= radius && sourceAgd[j] > sourceAgd[i]) isMax = false;
    if (isMax) extremities.push_back(static_cast<int>(i));
  }
  Eigen::VectorXd prot = Eigen::VectorXd::Constant(F, std::numeric_limits<double>::infinity());
  for (int i : extremities) prot = prot.cwiseMin(fields[i]);
  double pmax = 0.0;
  for (int f = 0; f < F; ++f)
    if (std::isfinite(prot[f])) pmax = std::max(pmax, prot[f]);
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (int f = 0; f < F; ++f) {
    out(f, 0) = std::isfinite(agd[f]) ? (hi > lo ? (agd[f] - lo) / (hi - lo) : 0.5) : kNaN;
    out(f, 1) = std::isfinite(prot[f]) ? (pmax > 0.0 ? prot[f] / pmax : 0.0) : kNaN;
  }
}
}  // namespace

namespace {
// The SDF column (log-normalised), computed or taken from `cached` (numFaces values).
Eigen::VectorXd sdfColumn(const Mesh& mesh, const CosegFaceDescriptorOptions& options, const RunControl& control,
                          const Eigen::VectorXd* cached) {
  if (cached) return *cached;
  return computeShapeDiameter(mesh, options.sdf, control).normalized;
}

CosegFaceDescriptors computeDescriptors(const Mesh& mesh, const CosegFaceDescriptorOptions& options,
                                        const RunControl& control, const Eigen::VectorXd* cachedSdf) {
  const int F = mesh.numFaces();
  if (F == 0) throw InvalidInput("coseg descriptors: mesh has no faces");
  if (options.agdSources < 1) throw InvalidInput("coseg descriptors: agdSources must be >= 1");
  CosegFaceDescriptors out;
  if (options.set == CosegDescriptorSet::Intrinsic) {
    out.values.resize(F, kCosegFaceDescriptors);
    intrinsicColumns(mesh, options.agdSources, out.values, control);
    control.throwIfCancelled();
    out.values.col(2) = sdfColumn(mesh, options, control, cachedSdf);
    for (int c = 0; c < kCosegFaceDescriptors; ++c) out.filledFaces += fillNonFinite(mesh, out.values.col(c));
    out.values = out.values.cwiseMax(0.0).cwiseMin(1.0);
    out.upright.method = "none (intrinsic descriptors)";
    return out;
  }
  UprightOptions uo;
  uo.up = cosegUpEstimate(mesh, options.upright);
  uo.baseFraction = options.upright.baseFraction;
  const UprightResult ur = computeUpright(mesh, uo, control);
  out.upright.up = ur.up;
  out.upright.baseFaces = ur.baseFaces;
  out.upright.method = options.upright.method == CosegUprightMethod::PrincipalAxis ? "principal axis, heavier end down"
                       : options.upright.method == CosegUprightMethod::Stability   ? "stability (geometry/upright.h)"
                       : options.upright.method == CosegUprightMethod::Given       ? "given (set-consistent)"
                                                                                   : "file +y";
  control.throwIfCancelled();
  out.values.resize(F, kCosegFaceDescriptors);
  // 0: geodesic distance from the base, / its max (continued across components).
  out.values.col(0) = ur.baseDistance;
  // 1: normal vs up angle / pi; degenerate faces (zero normal) are missing.
  const auto& N = mesh.faceNormals();
  for (int f = 0; f < F; ++f) {
    const Eigen::Vector3d n = N.row(f).transpose();
    const double theta = std::acos(std::clamp(n.dot(out.upright.up), -1.0, 1.0));
    out.values(f, 1) = n.squaredNorm() <= 0.5    ? std::numeric_limits<double>::quiet_NaN()
                       : options.normalAxisAngle ? std::min(theta, kPi - theta) / (0.5 * kPi)
                                                 : theta / kPi;
  }
  if (options.normalAxisAngle) out.upright.method += "; column 1 = angle to the up axis";
  if (options.set == CosegDescriptorSet::Mixed) {
    // 1: AGD in place of the normal angle (see the header).
    Eigen::MatrixXd intrinsic(F, 2);
    intrinsicColumns(mesh, options.agdSources, intrinsic, control);
    out.values.col(1) = intrinsic.col(0);
    out.upright.method += "; mixed set (column 1 = AGD)";
  }
  control.throwIfCancelled();
  // 2: SDF, log-normalised.
  out.values.col(2) = sdfColumn(mesh, options, control, cachedSdf);
  for (int c = 0; c < kCosegFaceDescriptors; ++c) out.filledFaces += fillNonFinite(mesh, out.values.col(c));
  out.values = out.values.cwiseMax(0.0).cwiseMin(1.0);
  return out;
}
}  // namespace

CosegFaceDescriptors computeCosegFaceDescriptors(const Mesh& mesh, const CosegFaceDescriptorOptions& options,
                                                 const RunControl& control) {
  return computeDescriptors(mesh, options, control, nullptr);
}

Eigen::Vector3d linearPlanarSpherical(const Eigen::MatrixXd& P) {
  if (P.rows() < 2) return Eigen::Vector3d::Zero();
  const Eigen::RowVectorXd mean = P.colwise().mean();
  const Eigen::MatrixXd X = P.rowwise() - mean;
  const Eigen::Matrix3d cov = (X.transpose() * X) / static_cast<double>(P.rows());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Eigen::Vector3d ev = es.eigenvalues().cwiseMax(0.0);  // ascending
  const double l1 = ev[2], l2 = ev[1], l3 = ev[0], s = l1 + l2 + l3;
  if (!(s > 0.0)) return Eigen::Vector3d::Zero();
  return Eigen::Vector3d((l1 - l2) / s, 2.0 * (l2 - l3) / s, 3.0 * l3 / s);
}

CosegSegmentDescriptor computeCosegSegmentDescriptor(const Mesh& mesh, const Eigen::MatrixXd& D,
                                                     const std::vector<int>& faces, int bins) {
  if (faces.empty()) throw InvalidInput("segment descriptor: empty segment");
  if (bins < 1) throw InvalidInput("segment descriptor: bins must be >= 1");
  if (D.rows() != mesh.numFaces() || D.cols() != kCosegFaceDescriptors)
    throw InvalidInput("segment descriptor: face descriptors do not fit the mesh");
  CosegSegmentDescriptor s;
  for (auto& h : s.histograms) h = Eigen::VectorXd::Zero(bins);
  const Eigen::VectorXd& a = mesh.faceAreas();
  double area = 0.0;
  std::vector<char> seen(mesh.numVertices(), 0);
  std::vector<int> verts;
  for (int f : faces) {
    if (f < 0 || f >= mesh.numFaces()) throw InvalidInput("segment descriptor: face id out of range");
    // Zero-area faces still count a little so that a segment of degenerate faces has a histogram.
    const double w = std::max(a[f], 1e-300);
    area += a[f];
    for (int d = 0; d < kCosegFaceDescriptors; ++d) {
      const int b = std::clamp(static_cast<int>(D(f, d) * bins), 0, bins - 1);
      s.histograms[d][b] += w;
    }
    for (int i = 0; i < 3; ++i) {
      const int v = mesh.faces()(f, i);
      if (!seen[v]) {
        seen[v] = 1;
        verts.push_back(v);
      }
    }
  }
  for (auto& h : s.histograms) h /= h.sum();
  s.areaFraction = mesh.totalArea() > 0.0 ? area / mesh.totalArea() : 0.0;
  Eigen::MatrixXd P(verts.size(), 3);
  for (std::size_t i = 0; i < verts.size(); ++i) P.row(i) = mesh.vertices().row(verts[i]);
  s.geometry = linearPlanarSpherical(P);
  return s;
}

std::array<double, kCosegDissimilarityTerms> cosegSegmentDissimilarityTerms(const CosegSegmentDescriptor& a,
                                                                            const CosegSegmentDescriptor& b) {
  std::array<double, kCosegDissimilarityTerms> t{};
  for (int d = 0; d < kCosegFaceDescriptors; ++d)
    t[d] = earthMoversDistance1D(a.histograms[d], b.histograms[d], 1.0 / a.histograms[d].size());
  t[kCosegFaceDescriptors] = std::abs(a.areaFraction - b.areaFraction);
  t[kCosegFaceDescriptors + 1] = (a.geometry - b.geometry).norm();
  return t;
}

double cosegSegmentDissimilarity(const CosegSegmentDescriptor& a, const CosegSegmentDescriptor& b) {
  double s = 0.0;
  for (double t : cosegSegmentDissimilarityTerms(a, b)) s += t * t;
  return std::sqrt(s);
}

// ---- cache ----

std::filesystem::path CosegDescriptorCache::defaultFolder() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::filesystem::path(x) / "partscope";
  if (const char* h = std::getenv("HOME"); h && *h) return std::filesystem::path(h) / ".cache" / "partscope";
  return ".partscope-cache";
}

namespace {
std::uint64_t cacheKey(const Mesh& mesh, const CosegFaceDescriptorOptions& o) {
  Hasher h;
  h.text("coseg-face-descriptors").value(kCacheVersion).value(mesh.contentHash()).value(mesh.numFaces());
  h.value(o.hash());
  return h.digest();
}

std::uint64_t sdfKey(const Mesh& mesh, const CosegFaceDescriptorOptions& o) {
  Hasher h;
  h.text("coseg-sdf").value(std::uint32_t{1}).value(mesh.contentHash()).value(mesh.numFaces());
  h.value(o.sdf.coneAngle).value(o.sdf.raysPerFace).value(o.sdf.rejectOutliers).value(o.sdf.seed);
  return h.digest();
}

std::filesystem::path sdfPath(const std::filesystem::path& folder, std::uint64_t key) {
  char name[64];
  std::snprintf(name, sizeof name, "coseg-sdf-%016llx.bin", static_cast<unsigned long long>(key));
  return folder / name;
}

// Layout: magic[8], key u64, F i32, values f64[F]. nullopt when absent, corrupt or foreign.
std::optional<Eigen::VectorXd> loadSdf(const std::filesystem::path& folder, const Mesh& mesh,
                                       const CosegFaceDescriptorOptions& o) {
  const std::uint64_t key = sdfKey(mesh, o);
  const std::optional<std::string> file = readFileIfPresent(sdfPath(folder, key));
  if (!file) return std::nullopt;
  const std::string& data = *file;
  const std::int32_t F = mesh.numFaces();
  if (data.size() != 8 + 8 + 4 + 8 * static_cast<std::size_t>(F) || std::memcmp(data.data(), kSdfMagic, 8) != 0)
    return std::nullopt;
  std::uint64_t k = 0;
  std::int32_t f = 0;
  std::memcpy(&k, data.data() + 8, 8);
  std::memcpy(&f, data.data() + 16, 4);
  if (k != key || f != F) return std::nullopt;
  Eigen::VectorXd v(F);
  std::memcpy(v.data(), data.data() + 20, 8 * static_cast<std::size_t>(F));
  return v;
}

void storeSdf(const std::filesystem::path& folder, const Mesh& mesh, const CosegFaceDescriptorOptions& o,
              const Eigen::VectorXd& v) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw IoError(folder.string(), "cannot create cache folder: " + ec.message());
  const std::uint64_t key = sdfKey(mesh, o);
  const std::int32_t F = mesh.numFaces();
  writeFileAtomically(
      sdfPath(folder, key),
      [&](std::ostream& os) {
        os.write(kSdfMagic, 8);
        os.write(reinterpret_cast<const char*>(&key), 8);
        os.write(reinterpret_cast<const char*>(&F), 4);
        os.write(reinterpret_cast<const char*>(v.data()), 8 * static_cast<std::streamsize>(F));
      },
      true);
}
}  // namespace

std::uint64_t CosegFaceDescriptorOptions::hash() const {
  Hasher h;
  h.value(sdf.coneAngle).value(sdf.raysPerFace).value(sdf.rejectOutliers).value(sdf.seed);
  h.value(upright.baseFraction).value(static_cast<int>(upright.method));
  if (upright.method == CosegUprightMethod::Given) h.value(upright.up[0]).value(upright.up[1]).value(upright.up[2]);
  h.value(static_cast<int>(set)).value(agdSources);
  if (normalAxisAngle) h.text("normal-axis-angle");  // only when on: the default keeps its cache keys
  return h.digest();
}

std::filesystem::path CosegDescriptorCache::pathFor(const Mesh& mesh, const CosegFaceDescriptorOptions& options) const {
  char name[64];
  std::snprintf(name, sizeof name, "coseg-%016llx.bin", static_cast<unsigned long long>(cacheKey(mesh, options)));
  return m_folder / name;
}

std::optional<CosegFaceDescriptors> CosegDescriptorCache::load(const Mesh& mesh,
                                                               const CosegFaceDescriptorOptions& options) const {
  const std::optional<std::string> file = readFileIfPresent(pathFor(mesh, options));
  if (!file) return std::nullopt;
  const std::string& data = *file;
  // Layout: magic[8], key u64, F i32, dims i32, up 3 f64, nBase i32, base i32[nBase], values f64[F*dims] (row-major),
  // filled i32.
  std::size_t pos = 0;
  auto take = [&](void* dst, std::size_t n) {
    if (pos + n > data.size()) return false;
    std::memcpy(dst, data.data() + pos, n);
    pos += n;
    return true;
  };
  char magic[8];
  std::uint64_t key = 0;
  std::int32_t F = 0, dims = 0, nBase = 0, filled = 0;
  CosegFaceDescriptors d;
  if (!take(magic, 8) || std::memcmp(magic, kCacheMagic, 8) != 0) return std::nullopt;
  if (!take(&key, 8) || key != cacheKey(mesh, options)) return std::nullopt;
  if (!take(&F, 4) || !take(&dims, 4) || F != mesh.numFaces() || dims != kCosegFaceDescriptors) return std::nullopt;
  if (!take(d.upright.up.data(), 24) || !take(&nBase, 4) || nBase < 0 || nBase > F) return std::nullopt;
  d.upright.baseFaces.resize(nBase);
  if (!take(d.upright.baseFaces.data(), 4 * static_cast<std::size_t>(nBase))) return std::nullopt;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> v(F, dims);
  if (!take(v.data(), 8 * static_cast<std::size_t>(F) * dims) || !take(&filled, 4) || pos != data.size())
    return std::nullopt;
  if (!v.allFinite()) return std::nullopt;
  d.values = v;
  d.filledFaces = filled;
  d.upright.method = "cached";
  d.fromCache = true;
  return d;
}

void CosegDescriptorCache::store(const Mesh& mesh, const CosegFaceDescriptorOptions& options,
                                 const CosegFaceDescriptors& d) const {
  std::error_code ec;
  std::filesystem::create_directories(m_folder, ec);
  if (ec) throw IoError(m_folder.string(), "cannot create cache folder: " + ec.message());
  const std::uint64_t key = cacheKey(mesh, options);
  const std::int32_t F = mesh.numFaces(), dims = kCosegFaceDescriptors,
                     nBase = static_cast<std::int32_t>(d.upright.baseFaces.size()), filled = d.filledFaces;
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> v = d.values;
  writeFileAtomically(
      pathFor(mesh, options),
      [&](std::ostream& os) {
        os.write(kCacheMagic, 8);
        os.write(reinterpret_cast<const char*>(&key), 8);
        os.write(reinterpret_cast<const char*>(&F), 4);
        os.write(reinterpret_cast<const char*>(&dims), 4);
        os.write(reinterpret_cast<const char*>(d.upright.up.data()), 24);
        os.write(reinterpret_cast<const char*>(&nBase), 4);
        os.write(reinterpret_cast<const char*>(d.upright.baseFaces.data()), 4 * static_cast<std::streamsize>(nBase));
        os.write(reinterpret_cast<const char*>(v.data()), 8 * static_cast<std::streamsize>(F) * dims);
        os.write(reinterpret_cast<const char*>(&filled), 4);
      },
      true);
}

CosegFaceDescriptors cachedCosegFaceDescriptors(const Mesh& mesh, const CosegFaceDescriptorOptions& options,
                                                const CosegDescriptorCache* cache, const RunControl& control) {
  if (!cache) return computeCosegFaceDescriptors(mesh, options, control);
  if (auto d = cache->load(mesh, options)) return *d;
  std::optional<Eigen::VectorXd> sdf = loadSdf(cache->folder(), mesh, options);
  if (!sdf) {
    sdf = sdfColumn(mesh, options, control, nullptr);
    storeSdf(cache->folder(), mesh, options, *sdf);
  }
  CosegFaceDescriptors d = computeDescriptors(mesh, options, control, &*sdf);
  cache->store(mesh, options, d);
  return d;
}

}  // namespace partscope
