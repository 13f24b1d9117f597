#include "geometry/view_direction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "util/errors.h"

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

FacesView facesView(const Mesh& mesh, const std::vector<int>& faces, double minExtent) {
  if (faces.empty()) throw InvalidInput("facesView: no faces");
  FacesView v;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero(), weighted = Eigen::Vector3d::Zero();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  double area = 0.0;
  for (int f : faces) {
    if (f < 0 || f >= mesh.numFaces()) throw InvalidInput("facesView: face " + std::to_string(f) + " does not exist");
    const double a = mesh.faceAreas()[f];
    normal += a * mesh.faceNormals().row(f).transpose();
    weighted += a * mesh.faceCentroids().row(f).transpose();
    area += a;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = mesh.vertex(mesh.faces()(f, k));
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  // Centred on the area-weighted centroid, so the view's centre lands on the faces (a single triangle's
  // bounding-box centre can lie off it).
  const Eigen::Vector3d centre = area > 0.0 ? Eigen::Vector3d(weighted / area) : Eigen::Vector3d(0.5 * (lo + hi));
  const Eigen::Vector3d half = (hi - centre)
                                   .cwiseMax(centre - lo)
                                   .cwiseMax(Eigen::Vector3d::Constant(0.5 * minExtent * mesh.boundingDiagonal()));
  v.boxMin = centre - half;
  v.boxMax = centre + half;
  if (normal.norm() > 1e-9 * area) {
    v.direction = -normal.normalized();
    int axis = 1;  // y, then z, then x: the first with the smallest |direction[k]|
    for (int k : {2, 0})
      if (std::abs(v.direction[k]) < std::abs(v.direction[axis])) axis = k;
    const Eigen::Vector3d up = Eigen::Vector3d::Unit(axis);
    v.up = (up - up.dot(v.direction) * v.direction).normalized();
  }
  return v;
}

}  // namespace partscope
