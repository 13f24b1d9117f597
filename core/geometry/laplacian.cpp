#include "geometry/laplacian.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "util/errors.h"

namespace partscope {

CotanLaplacian mollifiedCotanLaplacian(const Mesh& mesh, double mollifyFactor, const char* what,
                                       const RunControl& control) {
  const std::string who(what);
  if (mesh.numFaces() < 1) throw InvalidInput(who + ": the mesh has no faces");
  if (!(mollifyFactor >= 0.0) || !std::isfinite(mollifyFactor))
    throw InvalidInput(who + ": mollifyFactor must be >= 0");
  const int n = mesh.numVertices();
  const int m = mesh.numFaces();
  const Mesh::Vertices& V = mesh.vertices();
  const Mesh::Faces& F = mesh.faces();

  // Edge lengths per face: len(f, k) is the length of the edge opposite corner k.
  Eigen::Matrix<double, Eigen::Dynamic, 3> len(m, 3);
  double sum = 0.0;
  for (int f = 0; f < m; ++f)
    for (int k = 0; k < 3; ++k) {
      len(f, k) = (V.row(F(f, (k + 1) % 3)) - V.row(F(f, (k + 2) % 3))).norm();
      sum += len(f, k);
    }
  CotanLaplacian r;
  const double h = sum / (3.0 * m);
  r.meanEdgeLength = h;
  if (!(h > 0.0)) throw InvalidInput(who + ": every edge has zero length");
  // Add the smallest constant eps to every length so that each triangle satisfies the triangle inequality with
  // margin delta.
  const double delta = mollifyFactor * h;
  double eps = 0.0;
  for (int f = 0; f < m; ++f)
    for (int k = 0; k < 3; ++k) eps = std::max(eps, delta - len(f, (k + 1) % 3) - len(f, (k + 2) % 3) + len(f, k));
  len.array() += eps;

  // Cotangents from lengths (law of cosines, Heron's area): cot(angle k) = (b^2 + c^2 - a^2) / 4A.
  r.cot.resize(m, 3);
  r.intrinsicAreas.resize(m);
  for (int f = 0; f < m; ++f) {
    const double a = len(f, 0), b = len(f, 1), c = len(f, 2);
    const double p = 0.5 * (a + b + c);
    const double area = std::sqrt(std::max(0.0, p * (p - a) * (p - b) * (p - c)));
    r.intrinsicAreas[f] = area;
    for (int k = 0; k < 3; ++k) {
      const double x = len(f, k), y = len(f, (k + 1) % 3), z = len(f, (k + 2) % 3);
      r.cot(f, k) = area > 0.0 ? (y * y + z * z - x * x) / (4.0 * area) : 0.0;
    }
  }
  control.throwIfCancelled();

  std::vector<Eigen::Triplet<double>> lt;
  lt.reserve(static_cast<std::size_t>(m) * 12);
  r.mass = Eigen::VectorXd::Zero(n);
  for (int f = 0; f < m; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int i = F(f, (k + 1) % 3), j = F(f, (k + 2) % 3);  // the edge opposite corner k
      const double w = 0.5 * r.cot(f, k);
      if (i == j) continue;
      lt.emplace_back(i, j, -w);
      lt.emplace_back(j, i, -w);
      lt.emplace_back(i, i, w);
      lt.emplace_back(j, j, w);
      r.mass[F(f, k)] += r.intrinsicAreas[f] / 3.0;
    }
  }
  for (int v = 0; v < n; ++v)
    if (!(r.mass[v] > 0.0)) r.mass[v] = h * h;
  r.stiffness.resize(n, n);
  r.stiffness.setFromTriplets(lt.begin(), lt.end());
  return r;
}

}  // namespace partscope
