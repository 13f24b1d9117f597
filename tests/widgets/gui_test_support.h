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
#include "test_meshes.h"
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

// Two icospheres in one mesh (radius r0 at c0, then radius r1 at c1; the faces of the first come first).
inline Mesh spherePair(int level, double r0, const Eigen::Vector3d& c0, double r1, const Eigen::Vector3d& c1,
                       const std::string& name) {
  return joinedMeshes(icosphere(level, r0, c0), icosphere(level, r1, c1), name);
}

// Two unit spheres centred at x = -1.5 and x = +1.5 (faces of the first come first).
inline Mesh twoSpheres(int level) {
  return spherePair(level, 1.0, {-1.5, 0.0, 0.0}, 1.0, {1.5, 0.0, 0.0}, "twospheres");
}

// A unit sphere (faces first) around a sphere of radius 0.5, both centred at the origin.
inline Mesh nestedSpheres(int level) { return spherePair(level, 1.0, {0, 0, 0}, 0.5, {0, 0, 0}, "nested"); }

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
