#pragma once
// The direction a viewer first looks at a mesh from ("home view"). By default the file's front:
// looking down -z with +y up, the convention of most mesh files (and of PSB). A mesh seen from there
// almost edge-on (a flat patch in the xz plane, a rod along z seen end-on) would show nothing, so
// then the coordinate axis that sees most of the surface is used instead.
#include <Eigen/Core>
#include <vector>

#include "mesh/mesh.h"

namespace partscope {

struct AxisView {
  Eigen::Vector3d direction{0.0, 0.0, -1.0};  // view direction (camera -> focal point), unit, along an axis
  Eigen::Vector3d up{0.0, 1.0, 0.0};          // view up, unit, perpendicular to direction
  int axis = 2;                               // the axis looked along: 0 x, 1 y, 2 z
};

// Surface seen along axis k: P_k = sum over faces of area_f |n_f[k]| (the area of the surface
// projected on the plane perpendicular to k, counting both sides). The z view is kept unless
// P_z < kEdgeOnFraction * max(P_x, P_y); then the axis with the largest P is looked along from its
// positive side (x: up +y; y: up -z, so +x stays to the right). A mesh without area keeps z.
// Threading: pure.
constexpr double kEdgeOnFraction = 0.1;
AxisView homeAxisView(const Mesh& mesh);

// The six views along the file's axes, as a CAD tool names them (View > Look from). Front is the
// file's front, homeAxisView's default (down -z, +y up); Back looks down +z; Right looks down -x (the
// camera on +x) and Left down +x, both with +y up; Top looks down -y with -z up and Bottom down +y
// with +z up, so +x stays to the right in both, as in homeAxisView's y view.
enum class AxisSide { Front, Back, Right, Left, Top, Bottom };
AxisView axisView(AxisSide side);

// A close view of some faces from the side they face (View > Go to the next small piece): looking
// against their area-weighted mean normal; view up the file axis most perpendicular to that (y, then z,
// then x on a tie), made perpendicular; the box to fit is centred on their area-weighted centroid and
// holds them, at least minExtent x the mesh's bounding diagonal wide on each axis, so their
// surroundings show too. Faces whose normals cancel (or have no area) are looked at along the front
// view. Pre: faces are ids of the mesh, not empty. Throws InvalidInput. Threading: pure.
struct FacesView {
  Eigen::Vector3d direction{0.0, 0.0, -1.0};  // camera -> focal point, unit
  Eigen::Vector3d up{0.0, 1.0, 0.0};          // unit, perpendicular to direction
  Eigen::Vector3d boxMin, boxMax;             // what the camera fits
};
FacesView facesView(const Mesh& mesh, const std::vector<int>& faces, double minExtent = 0.05);

}  // namespace partscope
