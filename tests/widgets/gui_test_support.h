#pragma once
// Shared helpers of the GUI tests: a main() that sets VTK's surface format before QApplication,
// synthetic meshes with known geometry, and pixel statistics of screenshots.
#include <QApplication>
#include <QFile>
#include <QImage>
#include <QSettings>
#include <QtTest>
#include <cmath>
#include <map>
#include <vector>

#include "mesh/mesh.h"
#include "vtk_viewport.h"

#define PARTSCOPE_GUI_TEST_MAIN(TestClass)                      \
  int main(int argc, char** argv) {                             \
    partscope::widgets::VtkViewport::setDefaultSurfaceFormat(); \
    QApplication app(argc, argv);                               \
    TestClass tc;                                               \
    QTEST_SET_MAIN_SOURCE_PATH                                  \
    return QTest::qExec(&tc, argc, argv);                       \
  }

namespace partscope::test {

// Points QSettings (INI and native, user scope) and the XDG config/data folders of this process
// into dir, so GUI tests never read or write the user's PartScope settings. Call before the first
// window is created.
inline void isolateSettings(const QString& dir) {
  qputenv("XDG_CONFIG_HOME", QFile::encodeName(dir + "/xdg-config"));
  qputenv("XDG_DATA_HOME", QFile::encodeName(dir + "/xdg-data"));
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir);
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir);
}

// Unit sphere: an icosahedron subdivided `level` times, vertices projected to the sphere;
// outward normals. 20 * 4^level faces.
inline Mesh icosphere(int level) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> V = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> F = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& v : V) v.normalize();
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      V.push_back((V[a] + V[b]).normalized());
      return mid[key] = static_cast<int>(V.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& f : F) {
      const int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      next.push_back({f[0], a, c});
      next.push_back({f[1], b, a});
      next.push_back({f[2], c, b});
      next.push_back({a, b, c});
    }
    F.swap(next);
  }
  Mesh::Vertices Vm(static_cast<Eigen::Index>(V.size()), 3);
  Mesh::Faces Fm(static_cast<Eigen::Index>(F.size()), 3);
  for (std::size_t i = 0; i < V.size(); ++i) Vm.row(static_cast<Eigen::Index>(i)) = V[i].transpose();
  for (std::size_t i = 0; i < F.size(); ++i) Fm.row(static_cast<Eigen::Index>(i)) << F[i][0], F[i][1], F[i][2];
  return Mesh(std::move(Vm), std::move(Fm), {}, "icosphere");
}

// Surface of the cube [-1,1]^3 with each side an n x n grid (2 n^2 triangles per side, welded,
// outward). Side order: +z, -z, +x, -x, +y, -y; faces of side s are [s*2n^2, (s+1)*2n^2).
inline Mesh gridBox(int n) {
  std::map<std::array<int, 3>, int> index;
  std::vector<Eigen::Vector3d> V;
  std::vector<std::array<int, 3>> F;
  auto vid = [&](std::array<int, 3> p) {
    auto [it, inserted] = index.emplace(p, static_cast<int>(V.size()));
    if (inserted) V.emplace_back(2.0 * p[0] / n - 1.0, 2.0 * p[1] / n - 1.0, 2.0 * p[2] / n - 1.0);
    return it->second;
  };
  // normal axis, sign, u axis, v axis with u x v = outward normal
  const int sides[6][4] = {{2, 1, 0, 1}, {2, -1, 1, 0}, {0, 1, 1, 2}, {0, -1, 2, 1}, {1, 1, 2, 0}, {1, -1, 0, 2}};
  for (const auto& s : sides) {
    auto at = [&](int i, int j) {
      std::array<int, 3> p{0, 0, 0};
      p[s[0]] = s[1] > 0 ? n : 0;
      p[s[2]] = i;
      p[s[3]] = j;
      return vid(p);
    };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
        F.push_back({a, b, c});
        F.push_back({a, c, d});
      }
  }
  Mesh::Vertices Vm(static_cast<Eigen::Index>(V.size()), 3);
  Mesh::Faces Fm(static_cast<Eigen::Index>(F.size()), 3);
  for (std::size_t i = 0; i < V.size(); ++i) Vm.row(static_cast<Eigen::Index>(i)) = V[i].transpose();
  for (std::size_t i = 0; i < F.size(); ++i) Fm.row(static_cast<Eigen::Index>(i)) << F[i][0], F[i][1], F[i][2];
  return Mesh(std::move(Vm), std::move(Fm), {}, "gridbox");
}

// Two unit spheres centred at x = -1.5 and x = +1.5 (faces of the first come first).
inline Mesh twoSpheres(int level) {
  const Mesh s = icosphere(level);
  Mesh::Vertices V(2 * s.numVertices(), 3);
  Mesh::Faces F(2 * s.numFaces(), 3);
  V.topRows(s.numVertices()) = s.vertices();
  V.bottomRows(s.numVertices()) = s.vertices();
  V.topRows(s.numVertices()).col(0).array() -= 1.5;
  V.bottomRows(s.numVertices()).col(0).array() += 1.5;
  F.topRows(s.numFaces()) = s.faces();
  F.bottomRows(s.numFaces()) = s.faces().array() + s.numVertices();
  return Mesh(std::move(V), std::move(F), {}, "twospheres");
}

// Pixels whose colour is dominated by one channel: channel 0 = red, 1 = green, 2 = blue.
inline int countDominant(const QImage& img, int channel, int minValue = 60, int maxOther = 40) {
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QRgb p = img.pixel(x, y);
      const int c[3] = {qRed(p), qGreen(p), qBlue(p)};
      bool ok = c[channel] >= minValue;
      for (int k = 0; k < 3; ++k)
        if (k != channel && c[k] > maxOther) ok = false;
      if (ok) ++n;
    }
  return n;
}

// Number of distinct colours (a blank or cleared frame has one or two).
inline int distinctColours(const QImage& img) {
  std::map<QRgb, int> seen;
  for (int y = 0; y < img.height(); y += 2)
    for (int x = 0; x < img.width(); x += 2) seen[img.pixel(x, y)]++;
  return static_cast<int>(seen.size());
}

}  // namespace partscope::test
