#pragma once
// Per-face shape descriptors of thesis section 3.3 (after Kalogerakis et al. 2010), computed once
// per mesh and cached on disk keyed by mesh content + options.
//
// All blocks are scale invariant: the mesh is measured in units of sqrt(total area) (a mesh of
// unit area), so a uniformly scaled copy gives the same descriptors. Rows = faces, columns =
// the concatenation of the blocks below, in this order (sizes with the default options):
//
//  Pca        4 x |pcaRadii| (16): for each Euclidean radius r (units sqrt(area)), the area-weighted
//             covariance of the face centroids within r of the face centroid (nanoflann radius
//             search); with eigenvalues l1 >= l2 >= l3: l2/l1, l3/l1, l3/(l1+l2+l3) and
//             |n . e3| (face normal against the least-variance axis). Neighbourhoods of < 3
//             faces give (0, 0, 0, 1).
//  Curvature  6 x |curvatureRadii| (18): a quadric height field z = ax^2+bxy+cy^2+dx+ey fitted by
//             least squares to the mesh vertices within r of the face centroid, in the frame of the
//             area-weighted normal of the faces in that ball; principal curvatures k1 >= k2 of the
//             fit at the origin, reported dimensionless (times r): k1 r, k2 r, mean H r,
//             Gaussian K r^2, curvedness sqrt((k1^2+k2^2)/2) r, shape index
//             (2/pi) atan2(k1+k2, k1-k2) in [-1, 1] (+1 convex umbilic, 0 plane). A ball expected to
//             hold over 1000 vertices (meshes above ~50K vertices) is fitted to a seeded uniform
//             subset of ~1000 of them.
//  Sdf        3: shape diameter function (computeShapeDiameter, core/geometry): SDF/sqrt(area),
//             log(1 + 4 SDF/sqrt(area)), and the [0,1] log-normalised value. Faces without a hit
//             get the mesh's median.
//  Agd        3: average geodesic distance to |geodesicSamples| sample faces (farthest-point
//             sampled, seeded), each sample weighted by the area of its geodesic Voronoi cell:
//             agd/max, (agd-min)/(max-min), agd/sqrt(area). Unreachable samples are ignored.
//  Gsc        distanceBins x angleBins (5 x 6 = 30): geodesic shape context: the surface area
//             (the samples' Voronoi-cell areas, as a fraction of the total) binned by geodesic
//             distance from the face (bin edges at maxDistance * (1/16, 1/8, 1/4, 1/2, 1)), and
//             by the angle between the face normal and the normal of the sample face
//             ([0, pi] in equal bins).
//  Spin       spinAlphaBins x spinBetaBins (5 x 5 = 25), only with spinImages (off by default:
//             0 columns, and the 70 columns, their hash and their cache files are unchanged).
//             Spin image (Johnson & Hebert 1999; a Kalogerakis et al. 2010 feature that the
//             thesis's list in 3.3 does not name): for face f with centroid p and unit normal n, every face
//             centroid x within spinRadius of p (Euclidean ball) gives alpha = distance from x to
//             the line (p, n) = sqrt(|x-p|^2 - beta^2) in [0, R] and beta = n.(x - p) in [-R, R];
//             alpha in spinAlphaBins equal bins over [0, R], beta in spinBetaBins equal bins over
//             [-R, R] (with an odd count the middle bin is centred on the tangent plane), each
//             point weighted by its face area, row normalised to sum 1. Row-major: column
//             a * spinBetaBins + b. Large balls are subsampled like the Pca block (a fixed
//             permutation prefix sized for ~300 faces per ball, each keeping its own area).
//             An empty ball (or zero area) puts all mass in (alpha 0, middle beta). A degenerate
//             face (no normal) has beta = 0 for every neighbour.
//             Why 5 x 5 at R = 0.2 sqrt(area), fixed a priori (no tuning): 5 x 5 keeps the block
//             as small as one Gsc row and coarse enough to be filled by ~300 area samples; the
//             radius equals the largest Pca radius, i.e. the scale of a part (a leg, a wing
//             root) rather than of the local surface, which the curvature and Pca blocks already
//             cover; an odd beta count makes flat neighbourhoods land in one bin. Johnson &
//             Hebert's support angle is not used (our meshes have no clutter to reject).
//             Cache: the first five blocks are read from / written to the cache entry of the
//             same options with spinImages off, so switching spin images on reuses them.
// Geodesic distances come from faceGeodesicDistances (core/geometry/geodesics.h).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/shape_diameter.h"
#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

// Spin is last so that the column layout of the other blocks is the same with or without it.
enum class DescriptorBlock { Pca = 0, Curvature, Sdf, Agd, Gsc, Spin };
constexpr int kNumDescriptorBlocks = 6;
const char* descriptorBlockName(DescriptorBlock block);

struct FaceDescriptorOptions {
  std::vector<double> pcaRadii{0.02, 0.05, 0.1, 0.2};    // Euclidean, units sqrt(total area); > 0
  std::vector<double> curvatureRadii{0.01, 0.03, 0.08};  // Euclidean, units sqrt(total area); > 0
  int sdfRays = 30;                                      // rays per face for the SDF; >= 1
  int geodesicSamples = 96;                              // sample faces for AGD and GSC; >= 8
  int gscDistanceBins = 5;                               // >= 1
  int gscAngleBins = 6;                                  // >= 1
  std::uint64_t seed = 1;                                // first sample face and SDF rays
  bool spinImages = false;                               // append the Spin block (see above)
  double spinRadius = 0.2;                               // spin-image support, units sqrt(total area); > 0
  int spinAlphaBins = 5;                                 // radial bins over [0, spinRadius]; >= 1
  int spinBetaBins = 5;                                  // height bins over [-spinRadius, spinRadius]; >= 1
  std::filesystem::path cacheDir;                        // empty = no disk cache

  // Of every field except cacheDir; the spin fields enter only when spinImages is on, so the
  // default hash (and every existing cache file) is unchanged.
  std::uint64_t hash() const;
};

struct FaceDescriptors {
  Eigen::MatrixXd values;                              // numFaces x dims, finite
  std::array<int, kNumDescriptorBlocks> blockBegin{};  // first column of each block
  std::array<int, kNumDescriptorBlocks> blockSize{};   // columns of each block (0 = block off)
  bool fromCache = false;                              // loaded rather than computed
  std::array<double, kNumDescriptorBlocks> seconds{};  // compute time per block (0 when cached)

  int dims() const { return static_cast<int>(values.cols()); }
  // Columns of one block (a view into values).
  auto block(DescriptorBlock b) const { return values.middleCols(blockBegin[int(b)], blockSize[int(b)]); }
};

// Column layout for the given options (sizes as documented above; a block that is off has size 0
// and begins at the end of the previous one).
void descriptorLayout(const FaceDescriptorOptions& options, std::array<int, kNumDescriptorBlocks>& begin,
                      std::array<int, kNumDescriptorBlocks>& size);

// Computes all blocks for every face, or loads them from options.cacheDir when a file for this
// mesh content + options exists. The cache file (<cacheDir>/<hash>.psdesc, binary with magic,
// version, key and sizes) is written atomically; a corrupt or foreign cache file is ignored and
// recomputed.
// Pre: mesh with at least one face and positive area. Throws InvalidInput (options, empty
// mesh), IoError (cache folder not writable), Cancelled.
// Threading: parallel inside (TBB); deterministic for a seed and independent of thread count.
FaceDescriptors computeFaceDescriptors(const Mesh& mesh, const FaceDescriptorOptions& options = {},
                                       const RunControl& control = {});

// The individual blocks, in mesh units scaled by 1/sqrt(total area) (exposed for tests).
Eigen::MatrixXd computePcaBlock(const Mesh& mesh, const std::vector<double>& radii, const RunControl& control = {});
Eigen::MatrixXd computeCurvatureBlock(const Mesh& mesh, const std::vector<double>& radii,
                                      const RunControl& control = {});
// Spin images (block Spin above), F x alphaBins * betaBins, rows sum to 1. Rotation and
// translation invariant (only distances and the face normal enter), scale invariant (unit area).
// Pre: radius > 0, bins >= 1 (else InvalidInput). Threading: parallel, deterministic.
Eigen::MatrixXd computeSpinImageBlock(const Mesh& mesh, double radius, int alphaBins, int betaBins,
                                      const RunControl& control = {});
// Both geodesic blocks share the sample distances. Outputs agd (F x 3) and gsc (F x bins).
void computeGeodesicBlocks(const Mesh& mesh, const FaceDescriptorOptions& options, Eigen::MatrixXd& agd,
                           Eigen::MatrixXd& gsc, const RunControl& control = {});

}  // namespace partscope
