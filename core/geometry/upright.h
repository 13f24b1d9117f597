#pragma once
// Upright / base helpers for co-segmentation (thesis section 4.3): the labelled shapes stand
// upright (+y), and per-face features measured from the ground - height, geodesic distance from
// the base, angle of the normal to the up vector - separate legs from seats, stems from cups.
#include <Eigen/Core>
#include <vector>

#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

struct UprightOptions {
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();  // up direction (normalised on entry); non-zero, finite
  bool estimateUp = false;     // replace `up` by estimateUpAxis(mesh, up) (the given up is the prior)
  double baseFraction = 0.02;  // base = faces whose centroid is within this fraction of the height
                               // (extent along up) above the lowest vertex; [0, 1)
};

struct UprightResult {
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();  // the unit up vector used
  std::vector<int> baseFaces;                     // ascending face ids; never empty for a mesh with faces
  Eigen::VectorXd height;                         // per face, centroid height above the lowest vertex / height; [0, 1]
  Eigen::VectorXd baseDistance;                   // per face, geodesic distance from the base / its max; [0, 1]
  Eigen::VectorXd normalAngle;      // per face, angle between the normal and up, radians [0, pi]; NaN if degenerate
  double rawMaxBaseDistance = 0.0;  // the max that baseDistance was divided by, mesh units
};

// Base faces, heights, geodesic distance from the base and normal angles.
// Geodesics: faceGeodesicDistances (dual-graph Dijkstra) from the base faces. A connected
// component that holds no base face (a seat modelled apart from its legs) is not left at
// infinity: its lowest faces (the baseFraction rule within the component, at most 16 of them)
// start at min over already reached faces g of (distance of g + straight-line distance to g),
// processing components from the lowest up, so the field continues through the gap as if the
// parts touched.
// Pre: mesh with at least one face. Throws InvalidInput (no faces, bad options), Cancelled.
// Threading: serial; safe to call concurrently on a const mesh.
UprightResult computeUpright(const Mesh& mesh, const UprightOptions& options = {}, const RunControl& control = {});

struct UpAxisCandidate {
  Eigen::Vector3d up;    // unit
  double stability = 0;  // margin of the centre of mass inside the support polygon / height
};

// Estimates the up direction of a shape resting on the ground. Candidates: the six signed
// coordinate axes and the six signed principal axes of the area-weighted surface (PCA); for each,
// the static stability of the shape standing on it (in the spirit of Fu et al. 2008's stability
// feature): the signed distance of the projected area-weighted centroid to the boundary of the
// convex hull of the base vertices (within 2% of the height of the lowest point; negative when
// outside, 0 for a point or segment support), divided by the height along the candidate. The most
// stable candidate wins, except that the prior (nearest candidate to `prior`) is kept when its
// stability is within 10% of the best: symmetric shapes (a plate, a table standing on its top)
// are equally stable both ways and the data's convention decides.
// Limits (measured on one PSB shape per class): right for furniture-like shapes with a base
// (Chair, Table stand on their legs), but a cup is more stable upside down and shapes without a
// base (Human, Fish, Airplane) come out lying on their side. The PSB files do not share one up
// axis (Chair/Teddy +y, Table/Human +z), so callers should pass the up they know when they know it.
// Pre: mesh with positive area. Throws InvalidInput. Threading: pure function.
Eigen::Vector3d estimateUpAxis(const Mesh& mesh, const Eigen::Vector3d& prior = Eigen::Vector3d::UnitY(),
                               std::vector<UpAxisCandidate>* candidates = nullptr);

}  // namespace partscope
