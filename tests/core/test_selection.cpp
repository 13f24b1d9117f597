// Tests of core/mesh/selection: synthetic meshes with answers known by construction.
#include <QtTest>
#include <cmath>
#include <set>

#include "mesh/selection.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;

namespace {

// Axis-aligned cube [0,1]^3 offset by (dx,0,0), 12 outward-facing triangles; faces 2k, 2k+1 = side k.
void appendCube(std::vector<Eigen::Vector3d>& V, std::vector<Eigen::Vector3i>& F, double dx) {
  const int b = static_cast<int>(V.size());
  for (int i = 0; i < 8; ++i) V.emplace_back(dx + (i & 1), (i >> 1) & 1, (i >> 2) & 1);
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (auto& q : quads) {
    F.emplace_back(b + q[0], b + q[1], b + q[2]);
    F.emplace_back(b + q[0], b + q[2], b + q[3]);
  }
}

Mesh makeMesh(const std::vector<Eigen::Vector3d>& V, const std::vector<Eigen::Vector3i>& F) {
  Mesh::Vertices Vm(static_cast<Eigen::Index>(V.size()), 3);
  Mesh::Faces Fm(static_cast<Eigen::Index>(F.size()), 3);
  for (std::size_t i = 0; i < V.size(); ++i) Vm.row(static_cast<Eigen::Index>(i)) = V[i].transpose();
  for (std::size_t i = 0; i < F.size(); ++i) Fm.row(static_cast<Eigen::Index>(i)) = F[i].transpose();
  return Mesh(std::move(Vm), std::move(Fm));
}

Mesh cubes(int n) {
  std::vector<Eigen::Vector3d> V;
  std::vector<Eigen::Vector3i> F;
  for (int i = 0; i < n; ++i) appendCube(V, F, 3.0 * i);
  return makeMesh(V, F);
}

// n x n grid of unit squares in the z = 0 plane, 2 triangles per square (2 n^2 faces).
Mesh grid(int n) {
  std::vector<Eigen::Vector3d> V;
  std::vector<Eigen::Vector3i> F;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) V.emplace_back(x, y, 0.0);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int a = y * (n + 1) + x, b = a + 1, c = a + n + 1, d = c + 1;
      F.emplace_back(a, b, d);
      F.emplace_back(a, d, c);
    }
  return makeMesh(V, F);
}

}  // namespace

class TestSelection : public QObject {
  Q_OBJECT
 private slots:
  void fillStopsAtSharpEdges() {
    const Mesh m = cubes(1);
    // The two triangles of one side share a flat edge; every other edge is a 90 degree fold.
    for (int side = 0; side < 6; ++side) {
      const auto r = angleBoundedFill(m, 2 * side + 1, {});
      QCOMPARE(r, (std::vector<int>{2 * side, 2 * side + 1}));
    }
    AngleFillOptions wide;
    wide.maxDihedral = 100.0 * M_PI / 180.0;
    QCOMPARE(static_cast<int>(angleBoundedFill(m, 0, {}, wide).size()), 12);
    wide.maxDihedral = 89.0 * M_PI / 180.0;
    QCOMPARE(static_cast<int>(angleBoundedFill(m, 0, {}, wide).size()), 2);
  }
  void fillStopsAtOtherLabels() {
    const Mesh m = grid(10);
    // Left half label 0, right half label 1 (column of the square decides).
    std::vector<int> labels(static_cast<std::size_t>(m.numFaces()));
    for (int f = 0; f < m.numFaces(); ++f) labels[f] = (f / 2) % 10 < 4 ? 0 : 1;
    const auto r = angleBoundedFill(m, 0, labels);
    QCOMPARE(static_cast<int>(r.size()), 2 * 4 * 10);
    for (int f : r) QCOMPARE(labels[f], 0);
    AngleFillOptions through;
    through.stopAtLabels = false;
    QCOMPARE(static_cast<int>(angleBoundedFill(m, 0, labels, through).size()), m.numFaces());
    through.maxFaces = 7;
    QCOMPARE(static_cast<int>(angleBoundedFill(m, 0, labels, through).size()), 7);
  }
  void fillIsIterativeOnLargeRegions() {
    const Mesh m = grid(200);  // 80K faces in one flat region: a recursive fill would overflow
    QCOMPARE(static_cast<int>(angleBoundedFill(m, 12345, {}).size()), m.numFaces());
  }
  void components() {
    const Mesh m = cubes(3);
    const auto r = connectedComponentFaces(m, 13);
    QCOMPARE(static_cast<int>(r.size()), 12);
    QCOMPARE(r.front(), 12);
    QCOMPARE(r.back(), 23);
    std::vector<int> labels(36, 0);
    labels[14] = labels[15] = 5;
    QCOMPARE(connectedComponentFaces(m, 14, labels, true), (std::vector<int>{14, 15}));
    QCOMPARE(static_cast<int>(connectedComponentFaces(m, 12, labels, true).size()), 10);
  }
  void geodesicDiskOnPlane() {
    const Mesh m = grid(30);
    const int seed = 2 * (15 * 30 + 15);
    const double r = 6.0;
    const auto disk = geodesicDisk(m, seed, r);
    const std::set<int> in(disk.begin(), disk.end());
    const Eigen::Vector3d c = m.faceCentroids().row(seed).transpose();
    for (int f = 0; f < m.numFaces(); ++f) {
      const double d = (m.faceCentroids().row(f).transpose() - c).norm();
      // Dual-graph distances are never shorter than Euclidean ones on a plane ...
      if (d > r + 1e-9) QVERIFY2(!in.count(f), "face beyond the Euclidean radius selected");
      // ... and on this triangulated grid exceed them by at most ~1.66x (measured: the
      // zig-zag through triangle centroids; the nearest missed face is at 3.6 for r = 6).
      if (d < r / 1.7) QVERIFY2(in.count(f), "face well inside the radius missed");
    }
    QCOMPARE(geodesicDisk(m, seed, 0.0), std::vector<int>{seed});
  }
  void screenRegions() {
    const Mesh m = grid(10);  // x, y in [0, 10]
    // Orthographic map of [0,10]^2 onto a 100x100 viewport: pixel = 10 * world, y flipped.
    Eigen::Matrix4d P = Eigen::Matrix4d::Identity();
    P(0, 0) = P(1, 1) = 0.2;
    P(0, 3) = P(1, 3) = -1.0;
    ScreenRegion rect;
    rect.kind = ScreenRegion::Kind::Rectangle;
    rect.corner0 = {0, 0};
    rect.corner1 = {30, 20};  // top-left: world x in [0,3], y in [8,10]
    const auto r = facesInScreenRegion(m, P, 100, 100, rect);
    QCOMPARE(static_cast<int>(r.size()), 2 * 3 * 2);
    for (int f : r) {
      QVERIFY(m.faceCentroids()(f, 0) < 3.0);
      QVERIFY(m.faceCentroids()(f, 1) > 8.0);
    }
    ScreenRegion lasso;
    lasso.kind = ScreenRegion::Kind::Polygon;
    lasso.polygon = {{0, 100}, {100, 100}, {0, 0}};  // lower-left triangle of the viewport
    const auto l = facesInScreenRegion(m, P, 100, 100, lasso);
    for (int f : l) QVERIFY(m.faceCentroids()(f, 0) < m.faceCentroids()(f, 1) * -1 + 10.0 + 1e-9);
    QVERIFY(l.size() > 80 && l.size() < 120);
    // The grid's normals point to +z: an eye below the plane sees only back faces.
    ScreenRegion all;
    all.kind = ScreenRegion::Kind::Disk;
    all.centre = {50, 50};
    all.radius = 1000;
    QCOMPARE(static_cast<int>(facesInScreenRegion(m, P, 100, 100, all, true, {5, 5, 10}).size()), 200);
    QVERIFY(facesInScreenRegion(m, P, 100, 100, all, true, {5, 5, -10}).empty());
  }
  void badInput() {
    const Mesh m = cubes(1);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, angleBoundedFill(m, 12, {}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, angleBoundedFill(m, -1, {}));
    std::vector<int> wrong(5, 0);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, angleBoundedFill(m, 0, wrong));
    AngleFillOptions o;
    o.maxDihedral = 4.0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, angleBoundedFill(m, 0, {}, o));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, geodesicDisk(m, 0, -1.0));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, facesInScreenRegion(m, Eigen::Matrix4d::Identity(), 0, 10, {}));
  }
};

QTEST_APPLESS_MAIN(TestSelection)
#include "test_selection.moc"
