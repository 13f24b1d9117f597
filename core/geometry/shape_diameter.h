#pragma once
// Shape diameter function per face [Shapira, Shamir, Cohen-Or 2008], as used in thesis sections
// 3.3 and 4.3: a cone of rays against the inward normal from each face centroid; ray lengths
// within one standard deviation of the median are kept and averaged with weights 1/angle.
//
// What the raw value measures: for a ray at angle theta to the cone axis the length is the chord
// through the part, so the SDF of a sphere of radius r is 2r * E_w[cos theta] and that of a slab of
// thickness t is t * E_w[1 / cos theta] (E_w: the robust weighted mean over the cone). With the
// default 120-degree cone this is ~0.78 * 2r for a sphere and ~1.19 * t for a slab; a narrow cone
// tends to the exact diameter / thickness. The methods use the log-normalised value, where only
// relative thickness matters.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

class RayCaster;

struct ShapeDiameterOptions {
  double coneAngle = 2.0 * 3.14159265358979323846 / 3.0;  // full opening angle, radians; (0, pi)
  int raysPerFace = 30;                                   // >= 1 (and <= 4096)
  bool rejectOutliers = true;                             // drop rays further than 1 std-dev from the median length
  std::uint64_t seed = 1;                                 // ray directions are reproducible
};

struct ShapeDiameterResult {
  Eigen::VectorXd values;           // per face, mesh units; NaN where no ray hit
  Eigen::VectorXd normalized;       // per face in [0, 1]: log-normalised as in Shapira 2008 (alpha = 4); NaN as values
  std::size_t facesWithoutHit = 0;  // non-degenerate faces where no ray hit an inner side (value NaN)
  std::size_t degenerateFaces = 0;  // faces with a zero normal (value = mean of valid neighbours)
};

// One ray of the cone, in the face's local frame: direction = cos(theta) * axis +
// sin(theta) * (cos(phi + psi_f) * u + sin(phi + psi_f) * v), axis = inward normal, psi_f a
// per-face rotation drawn from (seed, face id).
struct ShapeDiameterConeRay {
  double theta = 0.0;   // angle to the cone axis, radians in (0, coneAngle / 2]
  double phi = 0.0;     // azimuth before the per-face rotation, radians
  double weight = 1.0;  // 1 / theta (Shapira 2008)
};

// The fixed ray pattern of the cone: Vogel's golden-angle spiral on the unit disk with radius
// R_i = (i + 1/2) / N (denser near the axis, CGAL's default "biased" sampler), mapped onto the cone
// by tan(theta_i) = R_i * tan(coneAngle / 2). The half-step offset keeps theta > 0, so the
// Shapira weight 1/theta stays finite.
// Throws InvalidInput for bad options. Threading: pure function.
std::vector<ShapeDiameterConeRay> shapeDiameterCone(const ShapeDiameterOptions& options = {});

// SDF per face. For each face centroid, cast the cone of rays around the inward normal (the
// face's own triangle is skipped); a ray counts only when it hits the inner side of a face (hit
// normal . ray direction > 0), otherwise it escaped through a hole or hit a wrongly oriented or
// self-intersecting part and is dropped, as in Shapira 2008 and CGAL. Kept lengths are filtered
// (|l - median| <= std-dev, all kept if that leaves none) and averaged with weights 1/theta.
// Faces where no ray counts get NaN. Degenerate faces (zero normal) get the mean of their
// neighbours' values, propagated over chains of degenerate faces (NaN when isolated).
// normalized = log((sdf - min) / (max - min) * 4 + 1) / log(5) over the finite values (Shapira's
// eq. for alpha = 4; 0 when all values are equal; NaN where values is NaN).
// Results depend only on the mesh and options, never on the thread count.
// Pre: triangle mesh with at least one face (normals outward, i.e. counter-clockwise faces).
// Throws InvalidInput (no faces, bad options), SolverError (Embree), Cancelled.
// Threading: parallel inside (TBB); safe to call from any thread on a const mesh.
ShapeDiameterResult computeShapeDiameter(const Mesh& mesh, const ShapeDiameterOptions& options = {},
                                         const RunControl& control = {});

// The same with a prebuilt caster for `mesh` (reuse one Embree scene across option sets, or pass
// a brute-force caster in tests). Pre: caster built from `mesh`; throws InvalidInput when its face
// count differs.
ShapeDiameterResult computeShapeDiameter(const Mesh& mesh, const RayCaster& caster,
                                         const ShapeDiameterOptions& options = {}, const RunControl& control = {});

}  // namespace partscope
