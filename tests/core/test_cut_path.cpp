// Tests of core/mesh/cut_path: grids of unit cells (two triangles each, the diagonal from the lower-left corner),
// flat, folded into a valley (a concave crease of 90 degrees) or a ridge (convex), where the cheapest paths and
// the faces a cut separates are known by construction; the CGAL demo meshes with real defects for the contracts;
// bad input and cancellation.
#include <QtTest>

#include <cmath>
#include <random>

#include "label_test_support.h"
#include "mesh/cut_path.h"
#include "test_meshes.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;

namespace {

constexpr int kN = 8;
int vertexAt(int i, int j, int n = kN) { return j * (n + 1) + i; }
// Grid vertex (i, j) -> (i, j, fold * |i - n/2|): fold +1 is a valley along x = n/2, -1 a ridge, 0 flat.
Mesh foldedGrid(double fold, int n = kN) {
  const Mesh flat = test::planeGrid(n, n);
  Mesh::Vertices V = flat.vertices();
  for (Eigen::Index v = 0; v < V.rows(); ++v) V(v, 2) = fold * std::abs(V(v, 0) - n / 2.0);
  return Mesh(std::move(V), flat.faces(), {}, "folded");
}
double pathCost(const CutGraph& g, const std::vector<int>& path) {
  double c = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) c += g.edgeCost(path[i - 1], path[i]);
  return c;
}
bool isColumn(const Mesh& m, const std::vector<int>& path, double x) {
  for (int v : path)
    if (std::abs(m.vertex(v).x() - x) > 1e-12) return false;
  return true;
}
double areaOf(const Mesh& m, const std::vector<int>& faces) {
  double a = 0.0;
  for (int f : faces) a += m.faceAreas()[f];
  return a;
}

}  // namespace

class TestCutPath : public QObject {
  Q_OBJECT
 private slots:
  void flatPathsAreShortestAlongEdges() {
    const Mesh m = test::planeGrid(kN, kN);
    const CutGraph g(m);
    const auto row = g.path(vertexAt(0, 0), vertexAt(kN, 0));
    QCOMPARE(static_cast<int>(row.size()), kN + 1);  // straight along the bottom edges
    QCOMPARE(row.front(), vertexAt(0, 0));
    QCOMPARE(row.back(), vertexAt(kN, 0));
    QVERIFY(std::abs(pathCost(g, row) - kN) < 1e-12);
    const auto diagonal = g.path(vertexAt(0, 0), vertexAt(kN, kN));
    QCOMPARE(static_cast<int>(diagonal.size()), kN + 1);  // the cells' diagonals
    QVERIFY(std::abs(pathCost(g, diagonal) - kN * std::sqrt(2.0)) < 1e-9);
    QCOMPARE(g.path(5, 5), std::vector<int>{5});
    QVERIFY(std::isinf(g.edgeCost(vertexAt(0, 0), vertexAt(2, 0))));  // not an edge
    QCOMPARE(g.edgeCost(vertexAt(0, 0), vertexAt(1, 0)), 1.0);
  }

  void concaveCreasesAreCheaperAndConvexOnesAreNot() {
    const double k = 8.0, w = std::exp(-k * 0.5);  // a 90-degree crease: theta / pi = 1/2
    CutPathOptions o;
    o.concavity = k;
    const Mesh valley = foldedGrid(1.0), ridge = foldedGrid(-1.0);
    const CutGraph gv(valley, o), gr(ridge, o);
    const int c = kN / 2;
    QVERIFY(std::abs(gv.edgeCost(vertexAt(c, 2), vertexAt(c, 3)) - w) < 1e-12);    // along the valley's floor
    QVERIFY(std::abs(gr.edgeCost(vertexAt(c, 2), vertexAt(c, 3)) - 1.0) < 1e-12);  // along the ridge
    QVERIFY(std::abs(gv.edgeCost(vertexAt(1, 2), vertexAt(1, 3)) - 1.0) < 1e-12);  // on a flat wall
    // From one column off the floor to the same column at the far end: straight (cost kN) without the
    // concavity weight, and down to the floor, along it and back (2 sqrt(2) + kN w) with it.
    const int a = vertexAt(c - 1, 0), b = vertexAt(c - 1, kN);
    const auto snapped = gv.path(a, b);
    QVERIFY(std::abs(pathCost(gv, snapped) - (2 * std::sqrt(2.0) + kN * w)) < 1e-9);
    int onFloor = 0;
    for (int v : snapped) onFloor += std::abs(valley.vertex(v).x() - c) < 1e-12;
    QCOMPARE(onFloor, kN + 1);                       // every vertex of the floor
    QVERIFY(isColumn(ridge, gr.path(a, b), c - 1));  // the ridge does not attract the path
    const CutGraph straight(valley, CutPathOptions{0.0});
    QVERIFY(isColumn(valley, straight.path(a, b), c - 1));
  }

  void closedLoopCutsOutTheRegionInside() {
    const Mesh m = test::planeGrid(kN, kN);
    const CutGraph g(m);
    const std::vector<int> corners = {vertexAt(2, 2), vertexAt(6, 2), vertexAt(6, 6), vertexAt(2, 6)};
    const auto loop = cutPathThrough(g, corners, true);
    QCOMPARE(loop.front(), loop.back());
    QCOMPARE(static_cast<int>(loop.size()), 17);  // 16 unit edges around the 4 x 4 square
    for (std::size_t i = 1; i < loop.size(); ++i) QVERIFY(std::isfinite(g.edgeCost(loop[i - 1], loop[i])));
    const auto inside = facesInsideCut(m, loop, 2 * (3 * kN + 3));  // a face of cell (3, 3)
    QCOMPARE(static_cast<int>(inside.size()), 32);
    QVERIFY(std::abs(areaOf(m, inside) - 16.0) < 1e-9);
    for (int f : inside) {
      const auto c = m.faceCentroids().row(f);
      QVERIFY(c.x() > 2 && c.x() < 6 && c.y() > 2 && c.y() < 6);
    }
    const auto outside = facesInsideCut(m, loop, 0);
    QCOMPARE(static_cast<int>(outside.size()), 2 * kN * kN - 32);
    // The same loop clicked from another corner and the other way round cuts the same faces.
    const std::vector<int> reversed = {corners[2], corners[1], corners[0], corners[3]};
    QCOMPARE(facesInsideCut(m, cutPathThrough(g, reversed, true), 2 * (3 * kN + 3)), inside);
    // Open, the same clicks leave a gap: no region is separated.
    QCOMPARE(static_cast<int>(facesInsideCut(m, cutPathThrough(g, corners, false), 0).size()), 2 * kN * kN);
  }

  void openPathAcrossALabelSplitsIt() {
    const Mesh m = test::planeGrid(kN, kN);
    std::vector<int> labels(static_cast<std::size_t>(2 * kN * kN), 1);  // rows 0-3 label 0, rows 4-7 label 1
    for (int j = 0; j < kN / 2; ++j)
      for (int i = 0; i < kN; ++i) test::setGridCell(labels, kN, i, j, 0);
    const CutGraph g(m);
    const std::vector<int> clicks = {vertexAt(3, 0), vertexAt(3, 4)};  // from the mesh's edge to the label boundary
    const auto path = cutPathThrough(g, clicks, false);
    QVERIFY(isColumn(m, path, 3.0));
    const auto left = facesInsideCut(m, path, 0, labels);  // cell (0, 0)
    QCOMPARE(static_cast<int>(left.size()), 2 * 3 * 4);    // columns 0-2 of rows 0-3
    for (int f : left) QVERIFY(labels[static_cast<std::size_t>(f)] == 0 && m.faceCentroids()(f, 0) < 3.0);
    const auto right = facesInsideCut(m, path, 2 * 7, labels);  // cell (7, 0)
    QCOMPARE(static_cast<int>(right.size()), 2 * 5 * 4);
    // Without the labels the path does not separate: every face.
    QCOMPARE(static_cast<int>(facesInsideCut(m, path, 0).size()), 2 * kN * kN);
  }

  void pathsOnMeshesWithRealDefects() {
    PARTSCOPE_REQUIRE_CGAL_MESHES();
    std::mt19937 rng(7);
    int meshes = 0, paths = 0;
    test::forEachReadableMesh(test::cgalMeshes(), 60000, [&](const std::string& name, const Mesh& m) {
      if (m.numVertices() < 3) return;
      ++meshes;
      const CutGraph g(m);
      std::uniform_int_distribution<int> pick(0, m.numVertices() - 1);
      for (int t = 0; t < 3; ++t) {
        const int a = pick(rng), b = pick(rng);
        const auto p = g.path(a, b);
        if (p.empty()) continue;  // another component
        ++paths;
        QVERIFY2(p.front() == a && p.back() == b, name.c_str());
        for (std::size_t i = 1; i < p.size(); ++i) QVERIFY2(std::isfinite(g.edgeCost(p[i - 1], p[i])), name.c_str());
        // Dijkstra's path from b to a costs the same (the graph is undirected).
        QVERIFY2(std::abs(pathCost(g, p) - pathCost(g, g.path(b, a))) <= 1e-9 * (1.0 + pathCost(g, p)), name.c_str());
        QVERIFY2(!facesInsideCut(m, p, 0).empty(), name.c_str());
      }
    });
    QVERIFY(meshes > 100);
    QVERIFY(paths > 200);
  }

  void badInputAndCancel() {
    const Mesh m = test::planeGrid(kN, kN);
    const CutGraph g(m);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, CutGraph(m, CutPathOptions{-1.0}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, CutGraph(m, CutPathOptions{std::nan("")}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, g.path(-1, 0));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, g.path(0, m.numVertices()));
    const std::vector<int> one = {3, 3}, two = {3, 7, 3};
    QVERIFY_THROWS_EXCEPTION(InvalidInput, cutPathThrough(g, one, false));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, cutPathThrough(g, two, true));  // 3, 7 and back is not a loop
    QCOMPARE(cutPathThrough(g, two, false).front(), 3);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, facesInsideCut(m, {}, -1));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, facesInsideCut(m, std::vector<int>{0, 1000}, 0));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, facesInsideCut(m, {}, 0, std::vector<int>(3, 0)));
    // Two triangles apart: a path between them names both vertices.
    Mesh::Vertices V(6, 3);
    V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 0, 0, 6, 0, 0, 5, 1, 0;
    Mesh::Faces F(2, 3);
    F << 0, 1, 2, 3, 4, 5;
    const Mesh apart(V, F);
    const CutGraph ga(apart);
    QVERIFY(ga.path(0, 4).empty());
    try {
      cutPathThrough(ga, std::vector<int>{0, 4}, false);
      QFAIL("expected InvalidInput");
    } catch (const InvalidInput& e) {
      QVERIFY(QString(e.what()).contains("0 and 4"));
    }
    // Cancel: a path across a large grid checks the token.
    const Mesh big = test::planeGrid(400, 400);
    const CutGraph gb(big);
    auto token = std::make_shared<CancelToken>();
    token->cancel();
    QVERIFY_THROWS_EXCEPTION(Cancelled, gb.path(0, big.numVertices() - 1, RunControl({}, token)));
    QCOMPARE(static_cast<int>(gb.path(0, big.numVertices() - 1).size()), 401);
  }
};

QTEST_APPLESS_MAIN(TestCutPath)
#include "test_cut_path.moc"
