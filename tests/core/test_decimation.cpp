// Vertex-clustering LOD (core/mesh/decimation.h): face budget, source-face map, geometry kept.
#include <QtTest>
#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "mesh/decimation.h"
#include "mesh/mesh_io.h"
#include "test_meshes.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;

namespace {
// n x n grid of unit squares in the xy plane (two triangles each).
Mesh grid(int n) { return partscope::test::planeGrid(n, n); }
}  // namespace

class TestDecimation : public QObject {
  Q_OBJECT
 private slots:
  void gridBudgetAndSourceFaces() {
    const Mesh m = grid(200);  // 80,000 faces, area 40,000
    const ClusterDecimation d = decimateByVertexClustering(m, 5000);
    const int nf = d.mesh.numFaces();
    QVERIFY2(nf > 5000 / 1.6 && nf < 5000 * 1.6, qPrintable(QString::number(nf)));
    QCOMPARE(d.sourceFace.size(), static_cast<std::size_t>(nf));
    const double cell = 200.0 / d.gridResolution;
    for (int f = 0; f < nf; ++f) {
      const int s = d.sourceFace[static_cast<std::size_t>(f)];
      QVERIFY(s >= 0 && s < m.numFaces());
      // The proxy face lies where its source face was (within two cells).
      QVERIFY((d.mesh.faceCentroids().row(f) - m.faceCentroids().row(s)).norm() < 2.0 * std::sqrt(3.0) * cell);
    }
    // A plane stays a plane and keeps most of its area (the border cells shrink it a little).
    QVERIFY(std::abs(d.mesh.vertices().col(2).maxCoeff()) < 1e-12);
    const double area = d.mesh.faceAreas().sum();
    QVERIFY2(area > 0.9 * 40000 && area <= 40000 * (1 + 1e-9), qPrintable(QString::number(area)));
    // No face appears twice (same vertex triple).
    std::set<std::array<int, 3>> seen;
    for (int f = 0; f < nf; ++f) {
      std::array<int, 3> t = {d.mesh.faces()(f, 0), d.mesh.faces()(f, 1), d.mesh.faces()(f, 2)};
      std::sort(t.begin(), t.end());
      QVERIFY(seen.insert(t).second);
    }
    // Orientation kept: all normals still +z.
    for (int f = 0; f < nf; ++f) QVERIFY(d.mesh.faceNormals()(f, 2) > 0.99);
  }

  void smallMeshIsReturnedAsIs() {
    const Mesh m = grid(10);  // 200 faces
    const ClusterDecimation d = decimateByVertexClustering(m, 1000);
    QCOMPARE(d.mesh.numFaces(), 200);
    for (int f = 0; f < 200; ++f) QCOMPARE(d.sourceFace[static_cast<std::size_t>(f)], f);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, decimateByVertexClustering(m, 3));
  }

  void realMeshKeepsItsShape() {
    const Mesh m = readMesh(partscope::test::examples() / "octopus" / "125.off");
    const int target = m.numFaces() / 4;
    const ClusterDecimation d = decimateByVertexClustering(m, target);
    QVERIFY(d.mesh.numFaces() > target / 1.6 && d.mesh.numFaces() < target * 1.6);
    // Same bounding box (to a cell) and similar area.
    const Eigen::RowVector3d a = m.vertices().colwise().maxCoeff() - m.vertices().colwise().minCoeff();
    const Eigen::RowVector3d b = d.mesh.vertices().colwise().maxCoeff() - d.mesh.vertices().colwise().minCoeff();
    QVERIFY((a - b).cwiseAbs().maxCoeff() < 2.0 * a.maxCoeff() / d.gridResolution);
    const double ratio = d.mesh.faceAreas().sum() / m.faceAreas().sum();
    QVERIFY2(ratio > 0.8 && ratio < 1.1, qPrintable(QString::number(ratio)));
  }
};

QTEST_APPLESS_MAIN(TestDecimation)
#include "test_decimation.moc"
