// Tests of core/mesh/vertex_labels: the corner rules on single triangles with known Voronoi shares, the
// vertex labels of two halves of a grid (known by construction), the round trip on the example glasses'
// ground truth, and the files (plain ids and JSON) with their errors.
#include <QtTest>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/vertex_labels.h"
#include "test_meshes.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;

namespace {

Mesh triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  Mesh::Vertices V(3, 3);
  V.row(0) = a.transpose();
  V.row(1) = b.transpose();
  V.row(2) = c.transpose();
  Mesh::Faces F(1, 3);
  F << 0, 1, 2;
  return Mesh(V, F, {}, "triangle");
}
int faceLabel(const Mesh& m, std::vector<int> corners) { return faceLabelsFromVertexLabels(m, corners)[0]; }

}  // namespace

class TestVertexLabels : public QObject {
  Q_OBJECT
 private slots:
  void aFaceTakesTheLabelOfMostOfItsCorners() {
    // Right angle at corner 0, legs 4 and 1: mixed Voronoi shares 1, 0.5, 0.5 (of the area 2).
    const Mesh right = triangle({0, 0, 0}, {4, 0, 0}, {0, 1, 0});
    QCOMPARE(faceLabel(right, {5, 3, 7}), 5);
    QCOMPARE(faceLabel(right, {3, 5, 5}), 5);  // two corners agree: their label, whatever the shares
    QCOMPARE(faceLabel(right, {3, 5, 3}), 3);
    QCOMPARE(faceLabel(right, {-1, 2, 2}), 2);
    QCOMPARE(faceLabel(right, {-1, -1, 2}), kUnlabelled);  // unlabelled counts as a label
    QCOMPARE(faceLabel(right, {7, 3, 5}), 7);              // corner 0 has the largest share
    QCOMPARE(faceLabel(right, {-1, 3, 5}), kUnlabelled);
    // Obtuse at corner 2: it has half the triangle, the others a quarter each.
    const Mesh obtuse = triangle({0, 0, 0}, {4, 0, 0}, {2, 0.5, 0});
    QCOMPARE(faceLabel(obtuse, {1, 2, 9}), 9);
    QCOMPARE(faceLabel(obtuse, {9, 2, 1}), 1);
    // Equilateral: three equal shares, so the smaller id, a label before unlabelled.
    const Mesh equilateral = triangle({0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(3.0) / 2.0, 0});
    QCOMPARE(faceLabel(equilateral, {4, 2, 6}), 2);
    QCOMPARE(faceLabel(equilateral, {-1, 6, 4}), 4);
    // Degenerate (collinear corners): no shares at all, the same tie rule.
    const Mesh flat = triangle({0, 0, 0}, {1, 0, 0}, {2, 0, 0});
    QCOMPARE(faceLabel(flat, {8, -1, 3}), 3);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, faceLabelsFromVertexLabels(right, {1, 2}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, faceLabelsFromVertexLabels(right, {1, -2, 0}));
  }

  // Two halves of a 10 x 10 grid of unit squares (columns 0-4 and 5-9): a vertex takes the label with more
  // area around it. On the line x = 5 an inner vertex has three faces on each side (a tie: the smaller id);
  // its bottom end has one face on the left and two on the right, its top end two on the left and one on
  // the right.
  void aVertexTakesTheLabelWithMostAreaAroundIt() {
    constexpr int n = 10;
    const Mesh grid = test::planeGrid(n, n);
    std::vector<int> faces(static_cast<std::size_t>(grid.numFaces()));
    for (int f = 0; f < grid.numFaces(); ++f) faces[f] = (f / 2) % n < n / 2 ? 0 : 1;
    const std::vector<int> v = vertexLabelsFromFaceLabels(grid, faces);
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const int expected = i < 5 ? 0 : i > 5 ? 1 : j == 0 ? 1 : 0;
        QCOMPARE(v[static_cast<std::size_t>(j * (n + 1) + i)], expected);
      }
    // Unlabelled faces count as a label of their own: the left half unlabelled leaves the line's inner
    // vertices to label 1 (a label wins a tie with unlabelled).
    for (int& l : faces)
      if (l == 0) l = kUnlabelled;
    const std::vector<int> u = vertexLabelsFromFaceLabels(grid, faces);
    QCOMPARE(u[static_cast<std::size_t>(5 * (n + 1) + 5)], 1);
    QCOMPARE(u[static_cast<std::size_t>(5 * (n + 1) + 2)], kUnlabelled);
    QCOMPARE(u[static_cast<std::size_t>(n * (n + 1) + 5)], kUnlabelled);  // top end: more unlabelled area
    QVERIFY_THROWS_EXCEPTION(InvalidInput, vertexLabelsFromFaceLabels(grid, std::vector<int>(3, 0)));
  }

  // Faces to vertices and back on real labels: a face whose corners have only faces of its own label around
  // them comes back unchanged; only faces at a part boundary can move.
  void theRoundTripKeepsEveryFaceAwayFromABoundary() {
    const std::filesystem::path dir = test::examples() / "glasses";
    for (const char* name : {"46", "52"}) {
      const Mesh mesh = readMesh(dir / (std::string(name) + ".off"));
      const Labeling truth = readLabels(dir / (std::string(name) + "_labels.txt"), mesh);
      const std::vector<int> back =
          faceLabelsFromVertexLabels(mesh, vertexLabelsFromFaceLabels(mesh, truth.faceLabels));
      // Vertices with another label among their faces.
      std::vector<char> mixed(static_cast<std::size_t>(mesh.numVertices()), 0);
      std::vector<int> first(static_cast<std::size_t>(mesh.numVertices()), -2);
      for (int f = 0; f < mesh.numFaces(); ++f)
        for (int k = 0; k < 3; ++k) {
          const int v = mesh.faces()(f, k);
          if (first[v] == -2) first[v] = truth.faceLabels[f];
          if (first[v] != truth.faceLabels[f]) mixed[v] = 1;
        }
      int changed = 0, interior = 0;
      for (int f = 0; f < mesh.numFaces(); ++f) {
        const bool atBoundary = mixed[mesh.faces()(f, 0)] || mixed[mesh.faces()(f, 1)] || mixed[mesh.faces()(f, 2)];
        if (!atBoundary) {
          ++interior;
          QCOMPARE(back[f], truth.faceLabels[f]);
        }
        changed += back[f] != truth.faceLabels[f];
      }
      QVERIFY(interior > mesh.numFaces() / 2);
      QVERIFY(changed < mesh.numFaces() - interior);
      qInfo("glasses/%s: %d of %d faces change in the round trip, all at part boundaries", name, changed,
            mesh.numFaces());
    }
  }

  void filesOfVertexLabels() {
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    const std::filesystem::path root(tmp.path().toStdString());
    const std::filesystem::path dir = test::examples() / "glasses";
    const Mesh mesh = readMesh(dir / "46.off");
    const Labeling truth = readLabels(dir / "46_labels.txt", mesh);
    const std::vector<int> expected =
        faceLabelsFromVertexLabels(mesh, vertexLabelsFromFaceLabels(mesh, truth.faceLabels));
    // Plain ids, one per vertex: read back per face, named by the ids.
    writeVertexLabels(root / "46_vertices.txt", mesh, truth);
    const Labeling plain = readVertexLabels(root / "46_vertices.txt", mesh);
    QCOMPARE(plain.faceLabels, expected);
    std::vector<std::string> idNames;
    for (int i = 0; i <= *std::max_element(expected.begin(), expected.end()); ++i) idNames.push_back(std::to_string(i));
    QCOMPARE(plain.names, idNames);
    // JSON keeps the names and colours, and readLabels reads it too (the file says it is per vertex).
    writeVertexLabels(root / "46_vertices.json", mesh, truth);
    for (const Labeling& l :
         {readVertexLabels(root / "46_vertices.json", mesh), readLabels(root / "46_vertices.json", mesh)}) {
      QCOMPARE(l.faceLabels, expected);
      QCOMPARE(l.names, truth.names);
      QCOMPARE(l.colours, truth.colours);
    }
    // PLY: the mesh with a per-vertex 'label' property (binary as written; ASCII ushort labels by hand, as
    // ScanNet's labels.ply has them); a float 'label' is not a label, and the file is still a mesh.
    writeVertexLabels(root / "46_vertices.ply", mesh, truth);
    QCOMPARE(readVertexLabels(root / "46_vertices.ply", mesh).faceLabels, expected);
    QCOMPARE(readMesh(root / "46_vertices.ply").numFaces(), mesh.numFaces());
    const Mesh square = test::planeGrid(1);  // 4 vertices, 2 faces
    std::ofstream(root / "square.ply") << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                                          "property float y\nproperty float z\nproperty ushort label\n"
                                          "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
                                          "0 0 0 3\n1 0 0 3\n1 1 0 5\n0 1 0 5\n3 0 1 2\n3 0 2 3\n";
    const Labeling sq = readVertexLabels(root / "square.ply", square);
    QCOMPARE(sq.faceLabels, (std::vector<int>{3, 5}));  // corners 3 3 5 and 3 5 5
    QCOMPARE(sq.names.size(), std::size_t(6));
    std::ofstream(root / "float.ply") << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                                         "property float y\nproperty float z\nproperty float label\n"
                                         "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
                                         "0 0 0 0.5\n1 0 0 3\n1 1 0 5\n0 1 0 5\n3 0 1 2\n3 0 2 3\n";
    QCOMPARE(readMesh(root / "float.ply").numVertices(), 4);
    std::ofstream(root / "huge.ply") << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                                        "property float y\nproperty float z\nproperty int label\n"
                                        "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
                                        "0 0 0 0\n1 0 0 2000000000\n1 1 0 5\n0 1 0 5\n3 0 1 2\n3 0 2 3\n";
    try {  // not two billion label names
      readVertexLabels(root / "huge.ply", square);
      QFAIL("read a label id of two billion");
    } catch (const IoError& e) {
      QVERIFY2(std::string(e.what()).find("implausibly large") != std::string::npos, e.what());
    }
    try {
      readVertexLabels(root / "float.ply", square);
      QFAIL("read a float property as labels");
    } catch (const IoError& e) {
      QVERIFY2(std::string(e.what()).find("no per-vertex integer 'label'") != std::string::npos, e.what());
    }
    QVERIFY_THROWS_EXCEPTION(IoError, readVertexLabels(root / "46_vertices.ply", square));  // 2394 vertices, not 4
    // Label names with their vertex lists (the SMPL body-part form), in the file's order: the last label of
    // the truth first, so the names come in the file's order, not sorted.
    const std::vector<int> perVertex = vertexLabelsFromFaceLabels(mesh, truth.faceLabels);
    std::string groups = "{";
    std::vector<int> order;
    for (int l = truth.numLabels() - 1; l >= 0; --l) order.push_back(l);
    std::vector<std::string> orderedNames;
    for (int l : order) {
      std::string list;
      for (std::size_t v = 0; v < perVertex.size(); ++v)
        if (perVertex[v] == l) list += (list.empty() ? "" : ",") + std::to_string(v);
      if (list.empty()) continue;  // a label no vertex has is not in such a file
      groups += (groups.size() > 1 ? ", \"" : "\"") + truth.names[static_cast<std::size_t>(l)] + "\": [" + list + "]";
      orderedNames.push_back(truth.names[static_cast<std::size_t>(l)]);
    }
    groups += "}";
    std::ofstream(root / "groups.json") << groups;
    const Labeling fromGroups = readVertexLabels(root / "groups.json", mesh);
    QCOMPARE(fromGroups.names, orderedNames);
    for (int f = 0; f < mesh.numFaces(); ++f) {
      const int e = expected[static_cast<std::size_t>(f)];
      QCOMPARE(fromGroups.names[static_cast<std::size_t>(fromGroups.faceLabels[f])],
               truth.names[static_cast<std::size_t>(e)]);
    }
    const auto refused = [&](const std::string& json, const std::string& says) {
      std::ofstream(root / "bad_groups.json") << json;
      try {
        readVertexLabels(root / "bad_groups.json", mesh);
        QFAIL(("read " + json).c_str());
      } catch (const IoError& e) {
        QVERIFY2(std::string(e.what()).find(says) != std::string::npos, e.what());
        QVERIFY2(std::string(e.what()).find("bad_groups.json") != std::string::npos, e.what());
      }
    };
    refused(R"({"a": [0, 1], "b": [1, 2]})", R"(vertex 1 is listed under "a" and "b")");
    refused(R"({"a": [0, )" + std::to_string(mesh.numVertices()) + "]}", "numbered from 0");
    refused(R"({"a": [0, -1]})", "lists vertex -1");
    refused(R"({"a": 3})", "is not a list");
    refused(R"({"a": [0, 1)", "invalid JSON");
    // A face label file read as vertex labels, and vertex ids read as face labels: the errors name the
    // file and the counts; the second says the file has one label per vertex.
    writeLabels(root / "46.seg", mesh, truth);
    try {
      readVertexLabels(root / "46.seg", mesh);
      QFAIL("read face labels as vertex labels");
    } catch (const IoError& e) {
      QVERIFY2(std::string(e.what()).find("46.seg") != std::string::npos, e.what());
      QVERIFY2(std::string(e.what()).find("vertices") != std::string::npos, e.what());
    }
    std::filesystem::copy_file(root / "46_vertices.txt", root / "46_vertices.seg");
    for (const char* name : {"46_vertices.seg", "46_vertices.txt"}) {  // .txt is read as _labels.txt
      try {
        readLabels(root / name, mesh);
        QFAIL("read vertex labels as face labels");
      } catch (const IoError& e) {
        QVERIFY2(std::string(e.what()).find("one label per vertex") != std::string::npos, e.what());
      }
    }
    try {  // a _labels.txt error without the hint when the file is not a list of vertex ids
      std::ofstream(root / "short.txt") << "0 1 1\n";
      readLabels(root / "short.txt", mesh);
      QFAIL("read a short list");
    } catch (const IoError& e) {
      QVERIFY2(std::string(e.what()).find("per vertex") == std::string::npos, e.what());
    }
    std::ofstream(root / "bad.txt") << "0 1 -2\n";
    QVERIFY_THROWS_EXCEPTION(IoError, readVertexLabels(root / "bad.txt", mesh));
    std::ofstream(root / "words.txt") << "head torso\n";
    QVERIFY_THROWS_EXCEPTION(IoError, readVertexLabels(root / "words.txt", mesh));
    // A JSON whose vertex ids name a label it does not have.
    std::string ids;
    for (int v = 0; v < mesh.numVertices(); ++v) ids += v + 1 < mesh.numVertices() ? "0," : "5";
    std::ofstream(root / "range.json")
        << R"({"format": "partscope-labels", "version": 1, "labels": [{"id": 0, "name": "a"}], "vertex_labels": [)"
        << ids << "]}";
    try {
      readVertexLabels(root / "range.json", mesh);
      QFAIL("read a label id the file does not have");
    } catch (const IoError& e) {
      QVERIFY2(std::string(e.what()).find("vertex " + std::to_string(mesh.numVertices() - 1) + " has label id 5") !=
                   std::string::npos,
               e.what());
    }
  }
};

QTEST_APPLESS_MAIN(TestVertexLabels)
#include "test_vertex_labels.moc"
