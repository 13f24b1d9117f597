#pragma once
// Label context (auto-context, Tu and Bai 2010) for the supervised labeling: a second-stage
// classifier sees, besides a face's descriptors, the first-stage label probabilities of the face
// and of its surroundings. Not in the thesis; off by default (SupervisedTrainOptions::labelContext,
// docs/RESULTS.md "Label context" for the protocol and the measurement).
//
// Context columns of a face for K labels: [p_1..p_K at the face, then p diffused to each radius
// of `radii`], K (1 + radii) columns. Diffusion: repeated area-weighted averaging of a face with
// its edge neighbours (the face counts with its own area), which keeps rows summing to 1 and
// never crosses between connected components. Iterations for a radius c sqrt(total area):
// ceil(1.7 c^2 F) (F faces). Reason: one step moves mass to a neighbour with probability about
// 3/4 at the centroid spacing d, d^2 ~ 0.77 A / F for near-equilateral triangles, so the mean
// squared spread after n steps is ~0.58 n A / F; setting it to (c sqrt(A))^2 gives n = 1.7 c^2 F.
// The radius therefore means the same on a coarse and a fine mesh of one shape. Capped at 3000
// steps (c = 0.15 on a 78K-face mesh).
#include <Eigen/Core>
#include <vector>

#include "mesh/mesh.h"

namespace partscope {

struct LabelContextOptions {
  std::vector<double> radii{0.05, 0.15};  // fractions of sqrt(total area); each > 0
  int folds = 3;                          // out-of-fold stage-1 probabilities on the training shapes; >= 2
};

// ceil(1.7 c^2 F), at least 1, at most 3000. Pre: c > 0, faces >= 0.
int contextDiffusionIterations(double radius, int faces);

// `iterations` steps of the area-weighted neighbour averaging (see above) of every column of
// values (faces x columns). Faces without neighbours keep their values. Deterministic and
// independent of thread count. Throws InvalidInput when values.rows() != mesh.numFaces().
Eigen::MatrixXd diffuseOverFaces(const Mesh& mesh, const Eigen::MatrixXd& values, int iterations);

// The context columns (faces x K (1 + radii)) for stage-1 probabilities P (faces x K).
// Throws InvalidInput (size mismatch, a radius <= 0).
Eigen::MatrixXd labelContextFeatures(const Mesh& mesh, const Eigen::MatrixXd& P, const LabelContextOptions& options);

}  // namespace partscope
