#include "geometry/view_direction.h"

#include <algorithm>

namespace partscope {

AxisView homeAxisView(const Mesh& mesh) {
  Eigen::Vector3d seen = Eigen::Vector3d::Zero();
  const Eigen::VectorXd& areas = mesh.faceAreas();
  const Mesh::Vertices& normals = mesh.faceNormals();
  for (Eigen::Index f = 0; f < areas.size(); ++f) seen += areas[f] * normals.row(f).transpose().cwiseAbs();
  const double side = std::max(seen.x(), seen.y());
  if (!(side > 0.0) || seen.z() >= kEdgeOnFraction * side) return axisView(AxisSide::Front);
  return axisView(seen.x() >= seen.y() ? AxisSide::Right : AxisSide::Top);
}

AxisView axisView(AxisSide side) {
  AxisView v;  // Front
  switch (side) {
    case AxisSide::Front:
      break;
    case AxisSide::Back:
      v.direction = {0.0, 0.0, 1.0};
      break;
    case AxisSide::Right:
      v.axis = 0;
      v.direction = {-1.0, 0.0, 0.0};
      break;
    case AxisSide::Left:
      v.axis = 0;
      v.direction = {1.0, 0.0, 0.0};
      break;
    case AxisSide::Top:
      v.axis = 1;
      v.direction = {0.0, -1.0, 0.0};
      v.up = {0.0, 0.0, -1.0};
      break;
    case AxisSide::Bottom:
      v.axis = 1;
      v.direction = {0.0, 1.0, 0.0};
      v.up = {0.0, 0.0, 1.0};
      break;
  }
  return v;
}

}  // namespace partscope
