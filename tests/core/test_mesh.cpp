// Mesh model: cached quantities with analytic answers, topology reports, OpenMesh view,
// normalisation.
#include <QtTest>

#include "mesh/mesh.h"
#include "mesh/validation.h"
#include "test_meshes.h"
#include "util/errors.h"

using namespace partscope;

class TestMesh : public QObject {
  Q_OBJECT
 private slots:
  void cubeQuantities() {
    const Mesh m = test::unitCube();
    QCOMPARE(m.numFaces(), 12);
    QCOMPARE(m.numVertices(), 8);
    QVERIFY(std::abs(m.totalArea() - 6.0) < 1e-12);
    for (int f = 0; f < 12; ++f) {
      QVERIFY(std::abs(m.faceAreas()[f] - 0.5) < 1e-12);
      // Outward normals: normal points away from the cube centre.
      const Eigen::Vector3d c = m.faceCentroids().row(f).transpose() - Eigen::Vector3d(0.5, 0.5, 0.5);
      QVERIFY(c.dot(m.faceNormals().row(f).transpose()) > 0.0);
    }
    const FaceAdjacency& adj = m.adjacency();
    for (int f = 0; f < 12; ++f) QCOMPARE(adj.degree(f), 3);
    int right = 0, flat = 0;
    for (std::size_t e = 0; e < adj.neighbours.size(); ++e) {
      if (std::abs(adj.dihedral[e] - M_PI / 2) < 1e-9) ++right;
      if (std::abs(adj.dihedral[e]) < 1e-9) ++flat;
      QCOMPARE(adj.concave[e], std::uint8_t(0));  // a cube is convex everywhere
    }
    QCOMPARE(flat, 12);   // 6 diagonals, both directions
    QCOMPARE(right, 24);  // 12 cube edges, both directions
    QCOMPARE(m.numComponents(), 1);
    QVERIFY(m.boundaryLoops().empty());
    const MeshReport r = computeMeshReport(m);
    QVERIFY(r.closedManifold());
    QCOMPARE(r.degenerateFaces, 0);
  }

  void faceMaxDihedral() {
    // Cube: every face has a 90-degree edge (and a flat diagonal inside its square side).
    for (double d : faceMaxDihedralDegrees(test::unitCube())) QVERIFY(std::abs(d - 90.0) < 1e-9);
    // Plane: flat everywhere.
    for (double d : faceMaxDihedralDegrees(test::planeGrid(4))) QVERIFY(std::abs(d) < 1e-9);
    // One lone triangle: no neighbours, 0.
    Mesh::Vertices V(3, 3);
    V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
    Mesh::Faces F(1, 3);
    F << 0, 1, 2;
    QCOMPARE(faceMaxDihedralDegrees(Mesh(V, F)), std::vector<double>{0.0});
  }

  void planeBoundaryAndEdgeLengths() {
    const Mesh m = test::planeGrid(4);
    QCOMPARE(m.numFaces(), 32);
    QCOMPARE(static_cast<int>(m.boundaryLoops().size()), 1);
    QCOMPARE(static_cast<int>(m.boundaryLoops()[0].size()), 16);
    const MeshReport r = computeMeshReport(m);
    QCOMPARE(r.boundaryEdges, 16);
    QCOMPARE(r.boundaryLoops, 1);
    QCOMPARE(r.nonManifoldVertices, 0);
    const FaceAdjacency& adj = m.adjacency();
    for (std::size_t e = 0; e < adj.neighbours.size(); ++e) {
      const double len = adj.edgeLength[e];
      QVERIFY(std::abs(len - 0.25) < 1e-12 || std::abs(len - 0.25 * std::sqrt(2.0)) < 1e-12);
      QVERIFY(adj.dihedral[e] < 1e-12);
    }
  }

  void concaveEdgeDetected() {
    // Two triangles folded into a valley: normals +z-ish, folding up.
    Mesh::Vertices V(4, 3);
    V << 0, 0, 0, 1, 0, 0, 0.5, 1, 0.5, 0.5, -1, 0.5;
    Mesh::Faces F(2, 3);
    F << 0, 1, 2, 1, 0, 3;
    const Mesh m(V, F);
    const FaceAdjacency& adj = m.adjacency();
    QCOMPARE(adj.neighbours.size(), std::size_t(2));
    QCOMPARE(adj.concave[0], std::uint8_t(1));
    QVERIFY(adj.dihedral[0] > 0.5);
  }

  void nonManifoldAndDegenerateKept() {
    // Three triangles on one edge (non-manifold edge), one degenerate face, one duplicate face,
    // one unreferenced vertex, and a bow-tie vertex.
    Mesh::Vertices V(10, 3);
    V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1,  // 0..4: fan of three on edge 0-1
        5, 5, 5,                                        // 5: unreferenced
        2, 0, 0, 3, 1, 0, 3, -1, 0, 4, 0, 0;            // 6..9: bow-tie at 7? (see faces)
    Mesh::Faces F(7, 3);
    F << 0, 1, 2, 1, 0, 3, 0, 1, 4,  // non-manifold edge (0,1)
        0, 0, 2,                     // degenerate (repeated corner)
        0, 1, 2,                     // duplicate of face 0
        6, 7, 8, 7, 9, 6;            // two faces sharing only... edge 6-7: manifold pair
    const Mesh m(V, F);
    QCOMPARE(m.numFaces(), 7);
    const MeshReport r = computeMeshReport(m);
    QVERIFY(r.nonManifoldEdges >= 1);
    QCOMPARE(r.degenerateFaces, 1);
    QCOMPARE(r.duplicateFaces, 1);
    QCOMPARE(r.unreferencedVertices, 1);
    QCOMPARE(r.components, 2);
    // OpenMesh view keeps every face, in order.
    const TriMesh& om = m.openMesh();
    QCOMPARE(static_cast<int>(om.n_faces()), 7);
    for (int f = 0; f < 7; ++f) {
      int k = 0;
      for (auto v : om.fv_range(om.face_handle(f))) {
        const int orig = m.openMeshVertexToOriginal()[static_cast<std::size_t>(v.idx())];
        QVERIFY(orig == F(f, 0) || orig == F(f, 1) || orig == F(f, 2));
        ++k;
      }
      QCOMPARE(k, 3);
    }
  }

  void hasSurfaceNeedsFacesAndArea() {
    QVERIFY(test::unitCube().hasSurface());
    QVERIFY(!Mesh().hasSurface());  // no vertices, no faces
    Mesh::Vertices V(3, 3);
    V << 0, 0, 0, 1, 0, 0, 2, 0, 0;                     // collinear
    QVERIFY(!Mesh(V, Mesh::Faces(0, 3)).hasSurface());  // vertices only (a point cloud)
    Mesh::Faces F(1, 3);
    F << 0, 1, 2;
    QVERIFY(!Mesh(V, F).hasSurface());  // one face of zero area
    V.row(2) << 0, 1, 0;
    QVERIFY(Mesh(V, F).hasSurface());
  }

  void bowTieVertexIsNonManifold() {
    Mesh::Vertices V(5, 3);
    V << 0, 0, 0, 1, 1, 0, -1, 1, 0, 1, -1, 0, -1, -1, 0;
    Mesh::Faces F(2, 3);
    F << 0, 1, 2, 0, 4, 3;  // two triangles touching only at vertex 0
    const MeshReport r = computeMeshReport(Mesh(V, F));
    QCOMPARE(r.nonManifoldVertices, 1);
    QCOMPARE(r.components, 2);
  }

  void fromPolygonsFanTriangulates() {
    PolygonSoup s;
    for (int i = 0; i < 5; ++i) s.addVertex(std::cos(2 * M_PI * i / 5), std::sin(2 * M_PI * i / 5), 0);
    s.addVertex(0, 0, 1);
    for (std::uint32_t i : {0u, 1u, 2u, 3u, 4u}) s.polygonIndices.push_back(i);
    s.closePolygon();
    for (std::uint32_t i : {0u, 1u, 5u}) s.polygonIndices.push_back(i);
    s.closePolygon();
    const Mesh m = Mesh::fromPolygons(s);
    QCOMPARE(m.numFaces(), 4);
    QCOMPARE(m.numPolygons(), 2);
    QCOMPARE(m.faceToPolygon(), (std::vector<int>{0, 0, 0, 1}));
    QCOMPARE(m.faces()(2, 0), 0);
    QCOMPARE(m.faces()(2, 1), 3);
    QCOMPARE(m.faces()(2, 2), 4);
  }

  void badInputThrows() {
    Mesh::Vertices V(3, 3);
    V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
    Mesh::Faces F(1, 3);
    F << 0, 1, 3;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, Mesh(V, F));
    V(1, 1) = std::numeric_limits<double>::quiet_NaN();
    F << 0, 1, 2;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, Mesh(V, F));
    PolygonSoup s;
    s.addVertex(0, 0, 0);
    s.addVertex(1, 0, 0);
    s.polygonIndices = {0, 1};
    s.closePolygon();
    QVERIFY_THROWS_EXCEPTION(InvalidInput, Mesh::fromPolygons(s));
  }

  void normalisation() {
    const Mesh cube = test::unitCube();
    NormalizeOptions o;
    o.scale = ScaleMode::UnitArea;
    const NormalizeResult r = normalizeMesh(cube, o);
    QVERIFY(std::abs(r.mesh.totalArea() - 1.0) < 1e-12);
    const Eigen::Vector3d c = (r.mesh.faceCentroids().transpose() * r.mesh.faceAreas()) / r.mesh.totalArea();
    QVERIFY(c.norm() < 1e-12);
    o.scale = ScaleMode::UnitDiagonal;
    QVERIFY(std::abs(normalizeMesh(cube, o).mesh.boundingDiagonal() - 1.0) < 1e-12);
    // Up axis z becomes +y: a plane in z = 0 (normal +z) gets normal +y.
    NormalizeOptions up;
    up.upAxis = 2;
    up.scale = ScaleMode::None;
    const Mesh plane = normalizeMesh(test::planeGrid(2), up).mesh;
    QVERIFY((plane.faceNormals().row(0).transpose() - Eigen::Vector3d(0, 1, 0)).norm() < 1e-12);
    up.flipUp = true;
    const Mesh flipped = normalizeMesh(test::planeGrid(2), up).mesh;
    QVERIFY((flipped.faceNormals().row(0).transpose() - Eigen::Vector3d(0, -1, 0)).norm() < 1e-12);
    // The transform maps input points to output points.
    const Eigen::Vector4d p(1, 0, 0, 1);
    const Eigen::Vector3d q = (r.transform * p).head<3>();
    QVERIFY((q - r.mesh.vertex(1)).norm() < 1e-12);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, normalizeMesh(Mesh(), o));
  }

  void contentHashDependsOnGeometry() {
    const Mesh a = test::unitCube();
    Mesh::Vertices V = a.vertices();
    V(0, 0) += 1e-9;
    const Mesh b(V, a.faces());
    QVERIFY(a.contentHash() != b.contentHash());
    QCOMPARE(a.contentHash(), test::unitCube().contentHash());
  }
};

QTEST_APPLESS_MAIN(TestMesh)
#include "test_mesh.moc"
