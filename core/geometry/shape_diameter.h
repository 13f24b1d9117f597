#pragma once
// Shape diameter function per face [Shapira, Shamir, Cohen-Or 2008], as used in thesis sections
// 3.3 and 4.3: a cone of rays against the inward normal from each face centroid; ray lengths
// within one standard deviation of the median are kept and averaged with weights 1/angle.
#include <Eigen/Core>
#include <cstdint>

#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

struct ShapeDiameterOptions {
  double coneAngle = 2.0 * 3.14159265358979323846 / 3.0;  // full opening angle, radians; (0, pi)
  int raysPerFace = 30;                // >= 1
  bool rejectOutliers = true;          // drop rays further than 1 std-dev from the median length
  std::uint64_t seed = 1;              // ray directions are reproducible
};

struct ShapeDiameterResult {
  Eigen::VectorXd values;              // per face, mesh units; NaN where no ray hit
  Eigen::VectorXd normalized;          // per face in [0, 1]: log-normalised as in Shapira 2008 (alpha = 4)
  std::size_t facesWithoutHit = 0;
};

// Pre: triangle mesh with at least one face. Degenerate faces (zero normal) get the value of
// their neighbours' mean (NaN when isolated). Throws InvalidInput, Cancelled.
// Threading: parallel inside (TBB); safe to call from any thread on a const mesh.
ShapeDiameterResult computeShapeDiameter(const Mesh& mesh, const ShapeDiameterOptions& options = {},
                                         const RunControl& control = {});

}  // namespace partscope
