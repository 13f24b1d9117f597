#pragma once
// Rigid co-alignment of a set of shapes of one family, for a consistent up direction.
//
// Why: two of the three co-segmentation face descriptors of thesis section 4.3 (geodesic distance
// from the base, angle between the normal and up) need every shape of the set in the same
// orientation. The thesis assumes upright input (or Fu et al. 2008); the PSB files of
// ../shared/data do not share one up axis, not even within a class. What co-segmentation needs is
// consistency across the set more than a true "up": a shape whose up is wrong in the same way as
// its neighbours' still gets comparable descriptors.
//
// Method (chosen a priori; standard practice for rough rigid alignment, e.g. PCA + axis-flip search
// as in Kazhdan's and Chaouch & Verroust-Blondet's shape-retrieval normalisations, then ICP):
//   1. Each shape: `samples` points on the surface (area-weighted, seeded), centred on the
//      area-weighted centroid and scaled to unit RMS radius; its principal axes E_i (right-handed).
//   2. In the principal frame the remaining ambiguity is an axis permutation with signs: the 24
//      rotations (and, with allowReflections, the 24 reflections) of the cube's symmetry group.
//      The cost of a pair is the smallest symmetric mean nearest-neighbour (Chamfer) distance over
//      those 48 candidates (nanoflann kd-trees).
//   3. Reference = the medoid of the set under that cost (the shape closest to all others).
//   4. Every shape is aligned to the reference: the best candidate, then `icpIterations` rounds of
//      point-to-point ICP (rotation only, orthogonal Procrustes keeping the candidate's
//      determinant), which fixes principal axes that are unstable when two variances are close.
// The set's up is then chosen once, in the reference frame, by a vote (see coalignedUpVectors).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

struct CoalignOptions {
  int samples = 1024;            // surface samples per shape for the final alignment; >= 16
  int medoidSamples = 256;       // samples per shape for the all-pairs medoid search (cheaper); >= 16
  int icpIterations = 10;        // ICP rounds after the discrete choice; >= 0
  bool allowReflections = true;  // also try the 24 improper candidates (mirror-image shapes)
  std::uint64_t seed = 1;        // sampling seed
  bool parallel = true;          // pairs and shapes in parallel (TBB); results do not depend on it
};

struct CoalignResult {
  int reference = 0;                      // index of the medoid shape
  std::vector<Eigen::Matrix3d> rotation;  // R_i: orthogonal; maps a direction of shape i to the reference frame
  std::vector<double> residual;  // symmetric Chamfer distance to the reference after alignment (unit RMS radius)
  Eigen::MatrixXd pairCost;      // S x S discrete-candidate Chamfer costs of step 2 (symmetric, 0 diagonal)
};

// Aligns every mesh to the medoid of the set. Directions map as v_ref = R_i v_i, v_i = R_i^T v_ref.
// Pre: at least one mesh, each with positive area. Throws InvalidInput (empty set, null or
// zero-area mesh, bad options), Cancelled. Deterministic for a seed, independent of threads.
// Threading: parallel inside when options.parallel.
CoalignResult coalignShapes(const std::vector<const Mesh*>& meshes, const CoalignOptions& options = {},
                            const RunControl& control = {});

// Set-consistent up vectors: every shape's own estimate u_i (e.g. its principal axis, heavier end
// down) is mapped into the reference frame (v_i = R_i u_i); the set's up is the mode of the v_i:
// the v_k with the most v_j within 45 degrees (ties: larger summed cosine, then lower index),
// averaged over those supporters. A mean of all v_i would be a meaningless diagonal when the
// estimates point along different axes. Each shape gets up_i = R_i^T up_ref.
// Pre: ownUp.size() == alignment.rotation.size(), non-zero vectors. Throws InvalidInput on a size mismatch.
std::vector<Eigen::Vector3d> coalignedUpVectors(const CoalignResult& alignment,
                                                const std::vector<Eigen::Vector3d>& ownUp);

// Face positions in the co-aligned frame: p_f = R_i (c_f - m_i) / r_i, where c_f is the centroid of
// face f of shape i, m_i the area-weighted mean of the shape's face centroids and r_i their
// area-weighted RMS distance from m_i, so every shape is centred and of unit RMS radius, as the
// alignment's samples are. One F_i x 3 matrix per mesh, in the order of alignment.rotation; a face
// of zero area still gets its position. Pre: meshes.size() == alignment.rotation.size(), each mesh
// with positive area. Throws InvalidInput (size mismatch, null mesh, no area).
std::vector<Eigen::MatrixXd> coalignedFacePositions(const std::vector<const Mesh*>& meshes,
                                                    const CoalignResult& alignment);

// The 48 signed permutation matrices: the 24 rotations of the cube first, then (withReflections) its 24
// reflections. The candidates left once two shapes' principal axes are matched. Threading: pure.
std::vector<Eigen::Matrix3d> cubeSymmetries(bool withReflections);
// Right-handed principal axes of a centred point set (one point per row), columns by decreasing variance.
// Threading: pure.
Eigen::Matrix3d principalAxes(const Mesh::Vertices& points);

// The area-weighted mean of the mesh's face centroids (faces of negative area count 0); *totalArea, when given,
// gets the area. Throws InvalidInput naming `what` (no positive area). Threading: pure.
Eigen::Vector3d areaCentroid(const Mesh& mesh, const char* what, double* totalArea = nullptr);

// The orthogonal matrix Q with det Q = determinant (+1: a rotation, -1: a reflection, possibly turned) nearest to
// the cross-covariance M = sum (x - mean x)(y - mean y)^T, i.e. minimising sum |Q (x - mean x) - (y - mean y)|^2
// (orthogonal Procrustes by SVD). Threading: pure.
Eigen::Matrix3d orthogonalProcrustes(const Eigen::Matrix3d& M, double determinant);
// The fit of orthogonalProcrustes to the pairs (x[k], y[k]) with use[k] != 0: y ~ rotation x + shift. `used` is the
// number of pairs; with fewer than 3 the fit is the identity. Sums in index order (the same for any thread count).
struct OrthogonalFit {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  int used = 0;
};
OrthogonalFit fitOrthogonal(const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3d>& y,
                            const std::vector<char>& use, double determinant);

// The frame coalignedFacePositions normalises a mesh by: the area-weighted mean of its face centroids and their
// area-weighted RMS distance from it. Throws InvalidInput (no positive area, no extent). Threading: pure.
struct ShapeNormalisation {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 1.0;  // > 0
};
ShapeNormalisation shapeNormalisation(const Mesh& mesh);

// The signed coordinate axis nearest to v (largest |component|; ties: lowest index). Modelled data
// such as the PSB is axis-aligned even where files disagree on WHICH axis is up.
Eigen::Vector3d snapToAxis(const Eigen::Vector3d& v);

}  // namespace partscope
