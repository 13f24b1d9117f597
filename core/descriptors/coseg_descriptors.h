#pragma once
// Descriptors of unsupervised co-segmentation (thesis section 4.3).
//
// Face level (3 values per face, each in [0, 1]):
//   0: geodesic distance from the base of the upright shape, divided by its maximum;
//   1: angle between the face normal and the upright vector, divided by pi;
//   2: shape diameter function [Shapira et al. 2008], log-normalised (alpha = 4).
// Segment level: an area-weighted histogram of each face descriptor (h_i^d), the segment's area
// fraction a_i, and the linear/planar/spherical triple g_i of eq. 4.1-4.2 (PCA of the segment's
// vertices). Their dissimilarity is eq. 4.3.
//
// Upright orientation. The thesis uses Fu et al. 2008 (a learned upright classifier). Options:
// uprightFrame() below (up = the principal axis of largest area-weighted variance, signed so that
// the end carrying more surface area is the bottom), the stability estimate of geometry/upright.h,
// or the file's +y. Base = faces within baseFraction of the extent from the bottom; the geodesic
// distance from the base is geometry/upright.h's (it continues across separate components).
//
// The face descriptors are the expensive part (SDF ray casting); a DescriptorCache stores them per
// mesh content + options so re-running with another L takes seconds.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "geometry/shape_diameter.h"
#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

constexpr int kCosegFaceDescriptors = 3;

struct UprightFrame {
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();  // unit
  std::vector<int> baseFaces;                     // faces of the base (non-empty for a mesh with faces)
  std::string method;                             // which estimate produced it
};

enum class CosegUprightMethod {
  PrincipalAxis,  // uprightFrame() below: largest-variance axis, heavier end down
  Stability,      // geometry/upright.h estimateUpAxis: most statically stable of axis/PCA candidates
  FileY,          // the file's +y (PSB files do not share one up axis)
  Given,  // CosegUprightOptions::up, chosen by the caller (co-segmentation: set-consistent up, geometry/coalign.h)
};

struct CosegUprightOptions {
  CosegUprightMethod method = CosegUprightMethod::PrincipalAxis;  // how up is chosen
  double baseFraction =
      0.03;  // base = faces whose centroid is within this fraction of the up extent from the bottom; (0, 1)
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();  // the up of method Given (normalised on use); non-zero, finite
};

// The up direction of one shape by options.method (unit). Throws InvalidInput (no faces, a Given
// up that is zero or not finite).
Eigen::Vector3d cosegUpEstimate(const Mesh& mesh, const CosegUprightOptions& options);

// Principal-axis upright frame as described above. Pre: mesh with faces. Throws InvalidInput.
UprightFrame uprightFrame(const Mesh& mesh, const CosegUprightOptions& options = {});

// Which three face descriptors fill the columns (segment descriptors are the same for both).
//   Thesis:    0 = geodesic distance from the base, 1 = normal-vs-up angle, 2 = SDF (section 4.3).
//   Intrinsic: no orientation needed (the PSB meshes share no up axis):
//     0 = average geodesic distance (AGD) [Hilaga et al. 2001], mean distance to `agdSources`
//         farthest-point samples, min/max-normalised per shape;
//     1 = geodesic distance to the nearest AGD extremity (a sample whose AGD is a local maximum among
//         the samples within 2x the farthest-point covering radius and at least the median AGD of
//         the samples; cf. the feature points of Katz, Leifman & Tal 2005), divided by its maximum;
//     2 = SDF, as in the thesis set.
//   Distances are dual-graph Dijkstra (geometry/geodesics.h); they stay within a connected
//   component (farthest-point sampling seeds every component), so AGD is per component.
//   Mixed:     0 = geodesic distance from the base (thesis), 1 = AGD (intrinsic), 2 = SDF: keeps the
//              smooth orientation-dependent column and drops the per-face normal angle, the most
//              orientation-sensitive and noisiest one (chosen a priori, judged on the dev classes,
//              docs/RESULTS.md).
enum class CosegDescriptorSet { Thesis, Intrinsic, Mixed };

struct CosegFaceDescriptorOptions {
  CosegDescriptorSet set = CosegDescriptorSet::Thesis;  // which face descriptors (see above)
  ShapeDiameterOptions sdf;                             // rays per face, cone, seed of the SDF
  CosegUprightOptions upright;                          // up direction and base detection (Thesis set only)
  int agdSources = 64;  // farthest-point source faces of the AGD (Intrinsic and Mixed sets); >= 1
  // Column 1 of the Thesis set as the angle between the normal and the up AXIS, min(theta, pi - theta)
  // / (pi / 2), instead of the up vector (theta / pi): the top and bottom of a plate (opposite
  // normals) get the same value, and a flipped up sign does not change the column. false = thesis.
  bool normalAxisAngle = false;
  // Every field that changes the descriptors (cache keys of descriptors and segments).
  std::uint64_t hash() const;
};

struct CosegFaceDescriptors {
  Eigen::MatrixXd values;  // numFaces x 3, columns as in the header comment, each in [0, 1], finite
  UprightFrame upright;    // the frame used
  int filledFaces =
      0;  // faces whose value was missing (no SDF hit, degenerate, unreachable) and filled from neighbours
  bool fromCache = false;  // loaded from a DescriptorCache
};

// Pre: mesh with faces. Non-finite values (SDF without hit, faces of other components that the
// base cannot reach) are filled with the mean of their neighbours, else the median of the column.
// Throws InvalidInput, SolverError, Cancelled. Threading: parallel inside (SDF).
CosegFaceDescriptors computeCosegFaceDescriptors(const Mesh& mesh, const CosegFaceDescriptorOptions& options = {},
                                                 const RunControl& control = {});

struct CosegSegmentDescriptor {
  std::array<Eigen::VectorXd, kCosegFaceDescriptors> histograms;  // per face descriptor, area-weighted, sum 1
  double areaFraction = 0.0;                                      // a_i: segment area / shape area
  Eigen::Vector3d geometry = Eigen::Vector3d::Zero();             // g_i = (gamma_l, gamma_p, gamma_s), eq. 4.1-4.2
};

// Linear/planar/spherical triple of eq. 4.1-4.2 for a point set (rows). Zeros for < 2 points.
Eigen::Vector3d linearPlanarSpherical(const Eigen::MatrixXd& points);

// Descriptor of the segment made of `faces`. Pre: faces non-empty, ids valid; faceDescriptors
// numFaces x 3 in [0, 1]; bins >= 1. Throws InvalidInput.
CosegSegmentDescriptor computeCosegSegmentDescriptor(const Mesh& mesh, const Eigen::MatrixXd& faceDescriptors,
                                                     const std::vector<int>& faces, int bins);

// eq. 4.3: sqrt(sum_d EMD^2(h_i^d, h_j^d) + |a_i - a_j|^2 + ||g_i - g_j||^2), histogram bins over
// [0, 1] (EMD in descriptor units).
double cosegSegmentDissimilarity(const CosegSegmentDescriptor& a, const CosegSegmentDescriptor& b);

// The five terms of eq. 4.3 before squaring and summing: EMD of each face-descriptor histogram,
// |a_i - a_j| and ||g_i - g_j||. cosegSegmentDissimilarity = the norm of this vector.
constexpr int kCosegDissimilarityTerms = kCosegFaceDescriptors + 2;
std::array<double, kCosegDissimilarityTerms> cosegSegmentDissimilarityTerms(const CosegSegmentDescriptor& a,
                                                                            const CosegSegmentDescriptor& b);

// Face-descriptor cache: one file per (mesh content hash, options, format version) in a folder.
// Writes are atomic; a corrupt or mismatching file is ignored (and overwritten by the next store).
class CosegDescriptorCache {
 public:
  explicit CosegDescriptorCache(std::filesystem::path folder) : m_folder(std::move(folder)) {}
  const std::filesystem::path& folder() const { return m_folder; }
  std::filesystem::path pathFor(const Mesh& mesh, const CosegFaceDescriptorOptions& options) const;
  std::optional<CosegFaceDescriptors> load(const Mesh& mesh, const CosegFaceDescriptorOptions& options) const;
  // Throws IoError when the folder cannot be created or written.
  void store(const Mesh& mesh, const CosegFaceDescriptorOptions& options, const CosegFaceDescriptors& d) const;

  // The default folder: $XDG_CACHE_HOME/partscope, else $HOME/.cache/partscope, else ./.partscope-cache.
  static std::filesystem::path defaultFolder();

 private:
  std::filesystem::path m_folder;
};

// Loads from the cache when present, else computes and stores. cache may be null. The SDF column is
// also cached on its own (key: mesh + SDF options), so a new up direction (a set-dependent Given up)
// recomputes only the cheap orientation columns, not the ray casting.
CosegFaceDescriptors cachedCosegFaceDescriptors(const Mesh& mesh, const CosegFaceDescriptorOptions& options,
                                                const CosegDescriptorCache* cache, const RunControl& control = {});

}  // namespace partscope
