#pragma once
// Synthetic meshes with analytic answers, shared by the core tests.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mesh/mesh.h"

namespace partscope::test {

// Icosphere of radius r about centre: the icosahedron subdivided `levels` times (20 * 4^levels faces),
// vertices on the sphere, faces counter-clockwise seen from outside (outward normals).
inline Mesh icosphere(int levels, double r = 1.0, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : v) p.normalize();
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> g;
    for (const auto& tri : f) {
      const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
      g.push_back({tri[0], a, c});
      g.push_back({tri[1], b, a});
      g.push_back({tri[2], c, b});
      g.push_back({a, b, c});
    }
    f.swap(g);
  }
  Mesh::Vertices V(static_cast<Eigen::Index>(v.size()), 3);
  for (std::size_t i = 0; i < v.size(); ++i) V.row(static_cast<Eigen::Index>(i)) = (centre + r * v[i]).transpose();
  Mesh::Faces F(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t i = 0; i < f.size(); ++i) F.row(static_cast<Eigen::Index>(i)) << f[i][0], f[i][1], f[i][2];
  return Mesh(std::move(V), std::move(F), {}, "icosphere");
}

// m with every vertex p moved to R p + t (a rigid motion for a rotation R; R = s I scales); faces and name kept.
inline Mesh movedMesh(const Mesh& m, const Eigen::Matrix3d& R, const Eigen::Vector3d& t = Eigen::Vector3d::Zero()) {
  Mesh::Vertices V = m.vertices();
  for (Eigen::Index i = 0; i < V.rows(); ++i) V.row(i) = (R * V.row(i).transpose() + t).transpose();
  return Mesh(std::move(V), m.faces(), {}, m.name());
}

// a and b as one mesh: a's vertices and faces first, then b's (its vertex ids shifted by a's vertex count).
inline Mesh joinedMeshes(const Mesh& a, const Mesh& b, std::string name = "") {
  Mesh::Vertices V(a.numVertices() + b.numVertices(), 3);
  V << a.vertices(), b.vertices();
  Mesh::Faces F(a.numFaces() + b.numFaces(), 3);
  F << a.faces(), (b.faces().array() + a.numVertices()).matrix();
  return Mesh(std::move(V), std::move(F), {}, std::move(name));
}

// Unit cube [0,1]^3, 12 outward-oriented triangles, 8 vertices.
inline Mesh unitCube() {
  Mesh::Vertices V(8, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1;
  Mesh::Faces F(12, 3);
  F << 0, 2, 1, 0, 3, 2,  // z = 0 (normal -z)
      4, 5, 6, 4, 6, 7,   // z = 1
      0, 1, 5, 0, 5, 4,   // y = 0
      3, 7, 6, 3, 6, 2,   // y = 1
      0, 4, 7, 0, 7, 3,   // x = 0
      1, 2, 6, 1, 6, 5;   // x = 1
  return Mesh(V, F, {}, "cube");
}

// An n x n grid of unit squares in the z = 0 plane, 2 n^2 triangles (open, one boundary loop).
// A flat rectangle [0, lengthX] x [0, lengthY] of nx x ny squares, two triangles each (diagonal
// from the lower-left corner).
inline Mesh gridMesh(int nx, int ny, double lengthX, double lengthY, std::string name = "grid") {
  Mesh::Vertices V((nx + 1) * (ny + 1), 3);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) V.row(j * (nx + 1) + i) << lengthX * i / nx, lengthY * j / ny, 0.0;
  Mesh::Faces F(2 * nx * ny, 3);
  int f = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
      F.row(f++) << a, b, c;
      F.row(f++) << a, c, d;
    }
  return Mesh(V, F, {}, std::move(name));
}

inline Mesh planeGrid(int n, double size = 1.0) { return gridMesh(n, n, size, size, "plane"); }

// Labels cell (column i, row j) of gridMesh(n, ...): its faces 2c (lower right) and 2c + 1 (upper left), c = j n + i.
inline void setGridCell(std::vector<int>& faceLabels, int n, int i, int j, int label) {
  faceLabels[static_cast<std::size_t>(2 * (j * n + i))] = label;
  faceLabels[static_cast<std::size_t>(2 * (j * n + i) + 1)] = label;
}

// Per face of gridMesh(n, n, ...): labelOfColumn(i) for the cell's column i (every row alike).
template <class F>
std::vector<int> gridColumnLabels(int n, F labelOfColumn) {
  std::vector<int> labels(static_cast<std::size_t>(2 * n * n));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) setGridCell(labels, n, i, j, labelOfColumn(i));
  return labels;
}

// UV sphere of radius r (closed, manifold).
inline Mesh uvSphere(double r, int stacks = 24, int slices = 48) {
  const int n = 2 + (stacks - 1) * slices;
  Mesh::Vertices V(n, 3);
  V.row(0) << 0, r, 0;
  V.row(n - 1) << 0, -r, 0;
  for (int s = 1; s < stacks; ++s)
    for (int k = 0; k < slices; ++k) {
      const double th = M_PI * s / stacks, ph = 2 * M_PI * k / slices;
      V.row(1 + (s - 1) * slices + k) << r * std::sin(th) * std::cos(ph), r * std::cos(th),
          r * std::sin(th) * std::sin(ph);
    }
  std::vector<std::array<int, 3>> tris;
  auto id = [&](int s, int k) { return 1 + (s - 1) * slices + ((k % slices) + slices) % slices; };
  for (int k = 0; k < slices; ++k) tris.push_back({0, id(1, k + 1), id(1, k)});
  for (int s = 1; s < stacks - 1; ++s)
    for (int k = 0; k < slices; ++k) {
      tris.push_back({id(s, k), id(s, k + 1), id(s + 1, k + 1)});
      tris.push_back({id(s, k), id(s + 1, k + 1), id(s + 1, k)});
    }
  for (int k = 0; k < slices; ++k) tris.push_back({n - 1, id(stacks - 1, k), id(stacks - 1, k + 1)});
  Mesh::Faces F(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t i = 0; i < tris.size(); ++i)
    F.row(static_cast<Eigen::Index>(i)) << tris[i][0], tris[i][1], tris[i][2];
  return Mesh(V, F, {}, "sphere");
}

}  // namespace partscope::test
