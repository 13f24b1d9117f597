// Co-segmentation pipeline (thesis chapter 4): segmentation helpers on synthetic meshes, bad input,
// determinism, and an accuracy threshold (eq. 4.12) on a small real subset with a fixed seed.
#include <Eigen/Geometry>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>

#include "eval/labeling_accuracy.h"
#include "mesh/export.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "methods/coseg/coseg.h"
#include "methods/coseg/coseg_output.h"
#include "util/atomic_file.h"
#include <QTemporaryDir>
#include <nlohmann/json.hpp>
#include "test_meshes.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;
namespace fs = std::filesystem;

namespace {
// Flat n x n grid of unit squares in the xy plane, two triangles each: face 2*(i*n+j) (+1).
Mesh grid(int n) {
  Mesh::Vertices V((n + 1) * (n + 1), 3);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) V.row(i * (n + 1) + j) << j, i, 0;
  Mesh::Faces F(2 * n * n, 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + 1, c = a + n + 2, d = a + n + 1;
      F.row(2 * (i * n + j)) << a, b, c;
      F.row(2 * (i * n + j) + 1) << a, c, d;
    }
  return Mesh(V, F, {}, "grid");
}
int cellOf(int face, int n, int* row, int* col) {
  const int q = face / 2;
  *row = q / n;
  *col = q % n;
  return q;
}
// One id per face of grid(n): idOf(row, col) of the face's cell.
std::vector<int> gridFaceIds(int n, const std::function<int(int, int)>& idOf) {
  std::vector<int> ids(2 * n * n);
  for (int f = 0; f < 2 * n * n; ++f) {
    int r, c;
    cellOf(f, n, &r, &c);
    ids[f] = idOf(r, c);
  }
  return ids;
}
}  // namespace

class TestCosegPipeline : public QObject {
  Q_OBJECT
 private slots:
  void splitByConnectivitySeparatesPieces() {
    // Label 0 on the left and right columns, 1 in the middle: label 0 becomes two segments.
    const int n = 6;
    const Mesh m = grid(n);
    const std::vector<int> lab = gridFaceIds(n, [](int, int c) { return (c < 2 || c >= 4) ? 0 : 1; });
    const std::vector<int> s = splitByConnectivity(m, lab);
    QCOMPARE(*std::max_element(s.begin(), s.end()), 2);
    QVERIFY(s[0] != s[2 * 5 + 0]);  // cell (0,0) vs (0,5): different pieces of label 0
    QVERIFY_THROWS_EXCEPTION(InvalidInput, splitByConnectivity(m, {0, 1}));
  }
  void mergeSmallSegmentsUsesLongestBoundary() {
    // Three vertical bands of widths 1, 4, 5 on a 10 x 10 grid; a single-cell island inside band 2.
    const int n = 10;
    const Mesh m = grid(n);
    const std::vector<int> seg =
        gridFaceIds(n, [](int r, int c) { return (r == 5 && c == 7) ? 3 : (c < 1 ? 0 : (c < 5 ? 1 : 2)); });
    // Band 0 has 10% of the area; threshold 5%: only the island (1%) merges, into band 2.
    std::vector<int> out = mergeSmallSegments(m, seg, 0.05, 100);
    QCOMPARE(*std::max_element(out.begin(), out.end()), 2);
    const int island = 2 * (5 * n + 7);
    QCOMPARE(out[island], out[2 * (5 * n + 8)]);
    // Threshold 15%: band 0 merges into band 1 (its only neighbour).
    out = mergeSmallSegments(m, seg, 0.15, 100);
    QCOMPARE(*std::max_element(out.begin(), out.end()), 1);
    QCOMPARE(out[0], out[2 * 2]);
    // At most 2 segments even with no area threshold: the two smallest go.
    out = mergeSmallSegments(m, seg, 0.0, 2);
    QCOMPARE(*std::max_element(out.begin(), out.end()), 1);
  }
  void mergeOppositeSidesJoinsThePlatesTwoSides() {
    // A 1 x 1 x 0.1 slab: top (z = 0.1), bottom and the four sides as three segments. The inward
    // ray of every top face ends on the bottom and vice versa, so the two merge; a side's ray
    // ends on the opposite side, i.e. its own segment, so the sides stay apart.
    Mesh cube = partscope::test::unitCube();
    Mesh::Vertices V = cube.vertices();
    V.col(2) *= 0.1;
    const Mesh slab(V, cube.faces(), {}, "slab");
    const std::vector<int> seg{1, 1, 0, 0, 2, 2, 2, 2, 2, 2, 2, 2};  // faces 0-1 bottom, 2-3 top
    const std::vector<int> out = mergeOppositeSides(slab, seg, 0.5);
    QCOMPARE(out[0], out[2]);
    QVERIFY(out[4] != out[0]);
    QCOMPARE(*std::max_element(out.begin(), out.end()), 1);
    // Mutual majority: on the cube, the top's rays all end on "the rest" (segment 1), but only the
    // bottom fifth of the rest looks back at the top, so nothing merges at 0.5; at 0.19 it does.
    const std::vector<int> topVsRest{1, 1, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1};
    QCOMPARE(mergeOppositeSides(cube, topVsRest, 0.5), (std::vector<int>{0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0}));
    const std::vector<int> all = mergeOppositeSides(cube, topVsRest, 0.19);
    QCOMPARE(*std::max_element(all.begin(), all.end()), 0);
    // An open grid has no inner side to hit: no merge, ids renumbered by first face only.
    const Mesh g = grid(3);
    std::vector<int> halves(g.numFaces());
    for (int f = 0; f < g.numFaces(); ++f) halves[f] = f < g.numFaces() / 2 ? 1 : 0;
    const std::vector<int> same = mergeOppositeSides(g, halves, 0.5);
    QCOMPARE(same.front(), 0);
    QCOMPARE(same.back(), 1);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, mergeOppositeSides(cube, {0, 1}, 0.5));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, mergeOppositeSides(cube, seg, 0.0));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, mergeOppositeSides(cube, std::vector<int>(12, -1), 0.5));
    CosegOptions bad;
    bad.oppositeSideShare = 1.5;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, cosegPerObjectSegmentation(cube, Eigen::MatrixXd::Zero(12, 3), bad));
  }
  void mergeClustersAcrossSmoothBordersKeepsTheCreases() {
    // A 6 x 6 grid of [0, 3] x [0, 1] in three column bands (clusters 0, 1, 2), folded up along x = 1 (a valley:
    // concave seen from the +z normals) and down along x = 2 (a ridge: convex), both by the same angle. The
    // valley is a part boundary, the ridge is not: 3 -> 2 merges clusters 1 and 2, although the pair (0, 1) has
    // the lower ids and the same dihedral angle.
    Mesh g = partscope::test::gridMesh(6, 6, 3.0, 1.0);
    Mesh::Vertices V = g.vertices();
    for (Eigen::Index v = 0; v < V.rows(); ++v) {
      const double x = V(v, 0);
      V(v, 2) = x <= 1.0 ? 1.0 - x : (x <= 2.0 ? 0.0 : 2.0 - x);  // up to the left of x = 1, down right of x = 2
    }
    const Mesh folded(V, g.faces(), {}, "folded");
    const std::vector<int> bands = partscope::test::gridColumnLabels(6, [](int i) { return i / 2; });
    const Eigen::MatrixXd centroids = Eigen::MatrixXd::Zero(3, 2);
    const Eigen::VectorXd weights = Eigen::VectorXd::Ones(3);
    QCOMPARE(mergeClustersAcrossSmoothBorders({&folded}, {&bands}, 3, 2, centroids, weights),
             (std::vector<int>{0, 1, 1}));
    QCOMPARE(mergeClustersAcrossSmoothBorders({&folded}, {&bands}, 3, 3, centroids, weights),
             (std::vector<int>{0, 1, 2}));
    QCOMPARE(mergeClustersAcrossSmoothBorders({&folded}, {&bands}, 3, 1, centroids, weights),
             (std::vector<int>{0, 0, 0}));
    // Flat: both borders equally smooth, the lower pair of ids merges first.
    const Mesh flat = partscope::test::gridMesh(6, 6, 3.0, 1.0);
    QCOMPARE(mergeClustersAcrossSmoothBorders({&flat}, {&bands}, 3, 2, centroids, weights),
             (std::vector<int>{0, 0, 1}));
    // Clusters that never meet (one per shape) merge by their centroids: 0 and 2 are nearest.
    const std::vector<int> zero(flat.numFaces(), 0), one(flat.numFaces(), 1), two(flat.numFaces(), 2);
    Eigen::MatrixXd apart(3, 2);
    apart << 0.0, 0.0, 10.0, 0.0, 1.0, 0.0;
    QCOMPARE(mergeClustersAcrossSmoothBorders({&flat, &flat, &flat}, {&zero, &one, &two}, 3, 2, apart, weights),
             (std::vector<int>{0, 1, 0}));
    // A border under the share of the smaller cluster's border does not count. Flat grid, left half cluster 0,
    // right half 1, with the corner cell (3, 0) cluster 2: its border is one cell edge with 0 and two with 1, and
    // 0 and 1 share five edges of the six of 0's border. At share 0.1 every pair may merge and the tie goes to
    // (0, 1); at share 1 none may (no cluster meets only one other), and the nearest centroids (1, 2) merge.
    std::vector<int> corner = partscope::test::gridColumnLabels(6, [](int i) { return i < 3 ? 0 : 1; });
    partscope::test::setGridCell(corner, 6, 3, 0, 2);
    Eigen::MatrixXd near(3, 2);
    near << 0.0, 0.0, 5.0, 0.0, 5.5, 0.0;
    const Mesh square = partscope::test::planeGrid(6);
    QCOMPARE(mergeClustersAcrossSmoothBorders({&square}, {&corner}, 3, 2, near, weights, 0.1),
             (std::vector<int>{0, 0, 1}));
    QCOMPARE(mergeClustersAcrossSmoothBorders({&square}, {&corner}, 3, 2, near, weights, 1.0),
             (std::vector<int>{0, 1, 1}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, mergeClustersAcrossSmoothBorders({&square}, {&corner}, 3, 0, near, weights));
    QVERIFY_THROWS_EXCEPTION(InvalidInput,
                             mergeClustersAcrossSmoothBorders({&square}, {&corner}, 3, 2, near, weights, 0.0));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, mergeClustersAcrossSmoothBorders({&square}, {&bands}, 3, 2,
                                                                            Eigen::MatrixXd::Zero(2, 2), weights));
    const std::vector<int> shortLabels(5, 0);
    QVERIFY_THROWS_EXCEPTION(InvalidInput,
                             mergeClustersAcrossSmoothBorders({&square}, {&shortLabels}, 3, 2, near, weights));
  }
  void segmentContextAveragesTheNeighboursByBoundary() {
    // 4 x 4 grid: band 0 = column 0, band 1 = columns 1-2, column 3 split into rows 0-1 (segment 2)
    // and rows 2-3 (segment 3). Segment 1 borders 0 over 4 unit edges and 2 and 3 over 2 each.
    const int n = 4;
    const Mesh m = grid(n);
    const std::vector<int> seg = gridFaceIds(n, [](int r, int c) { return c < 1 ? 0 : (c < 3 ? 1 : (r < 2 ? 2 : 3)); });
    const auto borders = segmentBorders(m, seg, 4);
    QCOMPARE(borders[1].at(0), 4.0);
    QCOMPARE(borders[1].at(2), 2.0);
    QCOMPARE(borders[2].at(3), 1.0);
    QVERIFY(borders[0].count(2) == 0);
    // Segment s has all its mass in bin s of each of the three 4-bin histograms (descriptor d adds d
    // to the bin, modulo 4, so the descriptors differ).
    std::vector<CosegSegmentDescriptor> desc(4);
    for (int s = 0; s < 4; ++s)
      for (int d = 0; d < kCosegFaceDescriptors; ++d) {
        desc[s].histograms[d] = Eigen::VectorXd::Zero(4);
        desc[s].histograms[d][(s + d) % 4] = 1.0;
      }
    const auto ctx = segmentContextHistograms(m, seg, desc);
    QCOMPARE(static_cast<int>(ctx.size()), 4);
    for (int d = 0; d < kCosegFaceDescriptors; ++d) {
      // Segment 1: weights 4, 2, 2 of 8 on segments 0, 2, 3.
      Eigen::VectorXd want = Eigen::VectorXd::Zero(4);
      want[(0 + d) % 4] += 0.5;
      want[(2 + d) % 4] += 0.25;
      want[(3 + d) % 4] += 0.25;
      QVERIFY((ctx[1][d] - want).norm() < 1e-12);
      // Segment 0 touches only segment 1; segment 2 touches 1 (length 2) and 3 (length 1).
      QVERIFY((ctx[0][d] - desc[1].histograms[d]).norm() < 1e-12);
      want = (2.0 * desc[1].histograms[d] + desc[3].histograms[d]) / 3.0;
      QVERIFY((ctx[2][d] - want).norm() < 1e-12);
    }
    // One segment, no neighbour: its own histograms.
    const std::vector<int> one(m.numFaces(), 0);
    const auto alone = segmentContextHistograms(m, one, {desc[2]});
    for (int d = 0; d < kCosegFaceDescriptors; ++d) QCOMPARE(alone[0][d], desc[2].histograms[d]);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, segmentContextHistograms(m, seg, {desc[0], desc[1]}));  // id 3 unknown
    QVERIFY_THROWS_EXCEPTION(InvalidInput, segmentBorders(m, {0, 1}, 2));
  }
  void badInputIsReportedNotFatal() {
    const Mesh empty;
    const Mesh m = grid(4);
    std::vector<CosegInputShape> in{{"missing", nullptr, "cannot read x.off"}, {"empty", &empty, ""}, {"flat", &m, ""}};
    CosegOptions o;
    o.numLabels = 3;
    o.descriptors.sdf.raysPerFace = 4;
    const CosegResult r = cosegment(in, o);
    QVERIFY(!r.shapes[0].used);
    QVERIFY(r.shapes[0].status.find("cannot read x.off") != std::string::npos);
    QVERIFY(!r.shapes[1].used);
    QVERIFY(r.shapes[2].used);
    QVERIFY(!r.shapes[2].warnings.empty());  // an open grid: boundary loop warning
    QCOMPARE(r.shapes[2].refinedLabels.size(), std::size_t(m.numFaces()));
    QVERIFY(r.numLabels <= 3);
    // Nothing usable at all: InvalidInput.
    std::vector<CosegInputShape> none{{"missing", nullptr, "x"}};
    QVERIFY_THROWS_EXCEPTION(InvalidInput, cosegment(none, o));
    // The map term on the same set: the run completes; too few samples for ZoomOut is refused.
    o.mapAffinity = true;
    QVERIFY(cosegment(in, o).shapes[2].used);
    o.mapSamples = 59;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, cosegment(in, o));
    o.mapSamples = 1000;
    o.numLabels = 0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, cosegment(in, o));
  }
  void cancelAndTooFewSegments() {
    const Mesh m = grid(4);
    std::vector<CosegInputShape> in{{"flat", &m, ""}};
    CosegOptions o;
    o.numLabels = 50;  // far more than the segments of one small grid
    o.descriptors.sdf.raysPerFace = 4;
    const CosegResult r = cosegment(in, o);
    QVERIFY(r.numLabels < 50);
    QCOMPARE(r.numLabels, r.numSegments);
    QVERIFY(!r.notes.empty());  // "L reduced" is reported
    auto token = std::make_shared<CancelToken>();
    token->cancel();
    const RunControl cancelled([](double, std::string_view) {}, token);
    QVERIFY_THROWS_EXCEPTION(Cancelled, cosegment(in, o, cancelled));
  }
  // The ensemble's alignment and vote by hand (candidate ER3).
  void ensembleAlignmentAndVoteAnalytic() {
    // Shape 1: areas 1, 1, 2; shape 2: four faces of area 1. Each shape's weights sum to 1, so
    // O(run 2 -> ref 0) = 0.25 + 0.25, O(0 -> 1) = 0.25, O(1 -> 2) = 0.5 + 0.5, O(0 -> 0) = 0.25.
    // Best: 1 -> 2, 2 -> 0, 0 -> 1 (total 1.75; 0 -> 0 instead would give 1.25), agreement 1.75 / 2.
    const std::vector<int> run1{2, 0, 1}, ref1{0, 1, 2}, run2{1, 1, 2, 0}, ref2{2, 2, 0, 0};
    Eigen::VectorXd a1(3), a2(4);
    a1 << 1, 1, 2;
    a2 << 1, 1, 1, 1;
    const LabelIdMap m = alignLabelIds({&run1, &run2}, {&ref1, &ref2}, {&a1, &a2}, 3);
    QCOMPARE(m.toReference, (std::vector<int>{1, 2, 0}));
    QCOMPARE(m.agreement, 0.875);
    // A run that is the reference with its ids permuted agrees everywhere.
    const std::vector<int> permuted{1, 2, 0};  // ref1 under 0 -> 1, 1 -> 2, 2 -> 0
    const LabelIdMap same = alignLabelIds({&permuted}, {&ref1}, {&a1}, 3);
    QCOMPARE(same.toReference, (std::vector<int>{2, 0, 1}));
    QCOMPARE(same.agreement, 1.0);

    // Vote of three runs, identity maps: two agree -> theirs (face 0), all differ -> the reference's (1),
    // the reference outvoted (2), unlabelled in the reference but labelled by two others (3).
    const std::vector<int> r0{0, 1, 0, -1}, r1{1, 2, 2, 2}, r2{1, 0, 2, 2};
    const std::vector<int> id{0, 1, 2};
    QCOMPARE(voteLabels({&r0, &r1, &r2}, {{}, id, id}, 3), (std::vector<int>{1, 1, 2, 2}));
    // The same runs with run 1 in other ids: its map brings them back, so the vote is the same.
    const std::vector<int> r1Other{2, 0, 0, 0};  // ids 1 -> 2, 2 -> 0 of r1 written under the map below
    QCOMPARE(voteLabels({&r0, &r1Other, &r2}, {{}, {2, 0, 1}, id}, 3), (std::vector<int>{1, 1, 2, 2}));
    // Five runs, 2 : 2 between two labels the reference does not give: the smaller id.
    const std::vector<int> v0{0}, v1{1}, v2{1}, v3{2}, v4{2};
    QCOMPARE(voteLabels({&v0, &v1, &v2, &v3, &v4}, {{}, id, id, id, id}, 3), (std::vector<int>{1}));
    // A face nobody labels stays the reference's (-1).
    const std::vector<int> none{-1};
    QCOMPARE(voteLabels({&none, &none}, {{}, id}, 3), (std::vector<int>{-1}));
    // Medoid: run 0 is the outlier (half its area agrees with either other run), runs 1 and 2 are one
    // labeling in permuted ids: 1 and 2 tie at 0.5 + 1, so the lower index wins.
    const std::vector<int> m0{0, 1, 0, 1}, m1{0, 0, 1, 1}, m2{1, 1, 0, 0};
    Eigen::VectorXd a4(4);
    a4 << 1, 1, 1, 1;
    std::vector<double> mean;
    QCOMPARE(medoidLabeling({{&m0}, {&m1}, {&m2}}, {&a4}, 2, &mean), std::size_t(1));
    QCOMPARE(mean, (std::vector<double>{0.5, 0.75, 0.75}));
    QCOMPARE(medoidLabeling({{&m1}, {&m0}, {&m2}}, {&a4}, 2), std::size_t(0));
    QCOMPARE(medoidLabeling({{&m0}, {&m2}, {&m1}}, {&a4}, 2), std::size_t(1));
    QCOMPARE(medoidLabeling({{&m0}}, {&a4}, 2, &mean), std::size_t(0));
    QCOMPARE(mean, (std::vector<double>{1.0}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, medoidLabeling({}, {&a4}, 2));
    // Bad input.
    QVERIFY_THROWS_EXCEPTION(InvalidInput, voteLabels({&r0, &v1}, {{}, id}, 3));  // face counts differ
    QVERIFY_THROWS_EXCEPTION(InvalidInput, voteLabels({&r0, &r1}, {{}}, 3));      // a map missing
    QVERIFY_THROWS_EXCEPTION(InvalidInput, voteLabels({&r0, &r1}, {{}, {0, 1}}, 3));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, alignLabelIds({&run1}, {&ref2}, {&a1}, 3));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, alignLabelIds({&run1}, {&ref1}, {&a1, &a2}, 3));
  }

  void realSubsetAccuracyAndDeterminism() {
    PARTSCOPE_REQUIRE_SHARED_DATA();
    // Five octopuses (L = 2: body, leg), the smallest of the class, fixed seed, no cache.
    const fs::path dir = partscope::test::sharedData() / "labeledDb" / "Octopus";
    std::vector<Mesh> meshes;
    std::vector<Labeling> truth;
    for (const char* id : {"125", "124", "121", "129", "128"}) {
      meshes.push_back(readMesh(dir / (std::string(id) + ".off")));
      truth.push_back(readLabels(dir / (std::string(id) + "_labels.txt"), meshes.back()));
    }
    std::vector<CosegInputShape> in;
    for (std::size_t i = 0; i < meshes.size(); ++i) in.push_back({std::to_string(i), &meshes[i], ""});
    CosegOptions o;
    o.numLabels = 2;
    o.descriptors.sdf.raysPerFace = 16;
    const CosegResult r = cosegment(in, o);
    std::vector<LabeledShapeView> vi, vr;
    // Truth ids differ per file (each file names its own labels): map by name to body = 0, leg = 1.
    std::vector<std::vector<int>> t(meshes.size());
    for (std::size_t i = 0; i < meshes.size(); ++i) {
      QVERIFY(r.shapes[i].used);
      for (int l : truth[i].faceLabels) t[i].push_back(l < 0 ? -1 : (truth[i].names[l] == "leg" ? 1 : 0));
      vi.push_back({&meshes[i].faceAreas(), &r.shapes[i].initialLabels, &t[i]});
      vr.push_back({&meshes[i].faceAreas(), &r.shapes[i].refinedLabels, &t[i]});
    }
    const double initial = setLabelingAccuracy(vi, r.numLabels, 2).mean;
    const double refined = setLabelingAccuracy(vr, r.numLabels, 2).mean;
    qInfo("octopus subset: initial %.1f%%, refined %.1f%%", 100 * initial, 100 * refined);
    // Measured 98.4% (initial 92.1%); one label everywhere would score the leg area fraction only.
    QVERIFY2(refined >= 0.90, qPrintable(QString::number(refined)));
    QVERIFY(refined >= initial - 0.02);
    // Same result serially (thread-count independence) and on a second run.
    o.parallel = false;
    const CosegResult s = cosegment(in, o);
    for (std::size_t i = 0; i < meshes.size(); ++i) {
      QCOMPARE(s.shapes[i].initialLabels, r.shapes[i].initialLabels);
      QCOMPARE(s.shapes[i].refinedLabels, r.shapes[i].refinedLabels);
    }
    QCOMPARE(s.sigma, r.sigma);
    for (double m : r.dissimilarityTermMedians) QVERIFY(m > 0.0 && m < 2.0);  // EMDs/differences of [0, 1] values
    QVERIFY(std::isfinite(r.modelLogLikelihood));

    // The two non-thesis variants (docs/RESULTS.md): refitting the models to the refined labels
    // (refineRounds), and eq. 4.3 with every term divided by its set median. Both must still
    // label the easy octopus subset, and stay deterministic across thread counts.
    // Variant 2: the self-trained data term (4 folds of shapes; cheap descriptor options and a
    // cache folder, so the serial run reads the 70-column descriptors back).
    QTemporaryDir selfCache;
    QVERIFY(selfCache.isValid());
    // Variant 3: self-tuning spectral clustering (candidate SC). Variant 4: the coverage prior (CV).
    // Variant 5: the 70 supervised columns for the eq. 4.3 histograms (candidate RS, stage 3 only).
    // Variant 6: the consensus over bags of shapes (candidate BG). Variant 7: the segment context (CTX).
    // Variant 8: the cross-shape match graph (SY). Variant 9: label synchronisation after stage 3 (DS).
    // Variant 10: the ensemble over three seeds (ER3). Variant 11: its medoid mode (EM3). Both are
    // checked against the single runs with seeds 1 (r), 2 and 3, computed once.
    // Variant 12: three Gaussian components per cluster in stage 4 (GM3).
    // Variant 13: the co-aligned face positions in stages 3-5 (POS).
    // Variant 14: stage 5 over whole stage-2 segments (SEG).
    // Variant 15: the 70 supervised columns beside the thesis's histograms in eq. 4.3 (RSB).
    // Variant 16: subspace clustering of the segment feature vectors (LRR).
    // Variant 17: class models over the face descriptors and 3 principal components of the 70 columns (RG).
    // Variant 18: twice L clusters merged across borders that are not creases (CM).
    // Variant 20: functional maps between the shapes in the segment affinity (FMA).
    // Variant 21: the class models translated toward each shape's own faces in stage 5 (SA).
    std::vector<CosegResult> seedRuns;
    auto singleRuns = [&]() -> const std::vector<CosegResult>& {
      if (seedRuns.empty()) {
        seedRuns.push_back(r);
        for (std::uint64_t seed : {2u, 3u}) {
          CosegOptions single = o;
          single.seed = seed;
          seedRuns.push_back(cosegment(in, single));
        }
      }
      return seedRuns;
    };
    for (int variant = 0; variant < 22; ++variant) {
      CosegOptions v = o;
      v.parallel = true;
      if (variant == 0) v.refineRounds = 3;
      if (variant == 1) v.balanceDissimilarityTerms = true;
      if (variant == 2) {
        v.dataTerm = CosegOptions::DataTerm::SelfTrained;
        v.selfTrainDescriptors.sdfRays = 8;
        v.selfTrainDescriptors.geodesicSamples = 16;
        v.selfTrainDescriptors.cacheDir = selfCache.path().toStdString();
        v.selfTrainBoost.rounds = 40;
      }
      if (variant == 3) v.clustering = CosegOptions::Clustering::Spectral;
      if (variant == 4) v.minClusterCoverage = 0.5;
      if (variant == 5 || variant == 15 || variant == 17) {
        if (variant == 5) v.segmentFeatures = CosegOptions::SegmentFeatures::Supervised;
        if (variant == 15) v.segmentFeatures = CosegOptions::SegmentFeatures::Both;
        if (variant == 17) v.richModelDimensions = 3;
        v.selfTrainDescriptors.sdfRays = 8;
        v.selfTrainDescriptors.geodesicSamples = 16;
        v.selfTrainDescriptors.cacheDir = selfCache.path().toStdString();
      }
      if (variant == 6) v.baggingRounds = 10;
      if (variant == 7) v.segmentContext = true;
      if (variant == 8) v.clustering = CosegOptions::Clustering::Matches;
      if (variant == 9) v.synchronizeLabels = true;
      if (variant == 10 || variant == 11) v.ensembleRuns = 3;
      if (variant == 11) v.ensembleMode = CosegOptions::EnsembleMode::Medoid;
      if (variant == 12) v.gaussian.components = 3;
      if (variant == 13) v.positionFeatures = true;
      if (variant == 14) v.refineUnit = CosegOptions::RefineUnit::Segments;
      if (variant == 16) v.clustering = CosegOptions::Clustering::Subspace;
      if (variant == 18) v.overclusterFactor = 2;
      if (variant == 19) v.convexAngleScale = 0.2;
      if (variant == 20) v.mapAffinity = true;
      if (variant == 21) v.shapeAdaptedModels = true;
      const CosegResult a = cosegment(in, v);
      v.parallel = false;
      const CosegResult b = cosegment(in, v);
      std::vector<LabeledShapeView> va;
      for (std::size_t i = 0; i < meshes.size(); ++i) {
        QCOMPARE(a.shapes[i].refinedLabels, b.shapes[i].refinedLabels);
        va.push_back({&meshes[i].faceAreas(), &a.shapes[i].refinedLabels, &t[i]});
      }
      const double acc = setLabelingAccuracy(va, a.numLabels, 2).mean;
      qInfo("variant %d: refined %.1f%%", variant, 100 * acc);
      // CM (18) is the exception: on these five octopuses it merges the bodies with legs (56.4% measured before its
      // dev look, docs/RESULTS.md "Merging clusters across borders that are not creases"); it is checked for its
      // determinism and its note only. So is FMA (20): it scores 50.5% on these five octopuses (measured while
      // its dev look ran, docs/RESULTS.md "Functional maps in the segment affinity"); it is checked for its
      // determinism and its report.
      if (variant != 18 && variant != 20) QVERIFY2(acc >= 0.90, qPrintable(QString::number(acc)));
      if (variant == 0 || variant == 2 || variant == 12 || variant == 14 || variant == 17 || variant == 19 ||
          variant == 21) {
        // Rounds, the data term, the mixtures, the rich models, CX and SA change stages 4-5 only: the initial
        // clustering is untouched.
        for (std::size_t i = 0; i < meshes.size(); ++i) QCOMPARE(a.shapes[i].initialLabels, r.shapes[i].initialLabels);
      }
      if (variant == 2) {
        // Its own timed stages; no fold fell back to the Gaussians; the labels differ from the
        // Gaussian refinement on some face (else the term would not be in use).
        auto hasStage = [&](const char* name) {
          return std::any_of(a.timings.begin(), a.timings.end(),
                             [&](const CosegStageTime& t) { return t.stage == name; });
        };
        QVERIFY(hasStage("self-training descriptors") && hasStage("self-training classifiers"));
        for (const std::string& n : a.notes) QVERIFY2(n.find("self-trained") == std::string::npos, n.c_str());
        bool differs = false;
        for (std::size_t i = 0; i < meshes.size(); ++i)
          differs |= a.shapes[i].refinedLabels != r.shapes[i].refinedLabels;
        QVERIFY(differs);
      } else if (variant == 21) {
        // The set's models, priors and fit are the default's; one mean share per class, in [0, 1], and none without
        // the option.
        QCOMPARE(a.clusterPriors, r.clusterPriors);
        QCOMPARE(a.modelLogLikelihood, r.modelLogLikelihood);
        QCOMPARE(static_cast<int>(a.shapeAdaptation.size()), a.numLabels);
        for (double x : a.shapeAdaptation) QVERIFY2(x >= 0.0 && x <= 1.0, qPrintable(QString::number(x)));
        QVERIFY(r.shapeAdaptation.empty());
        // The translated models are in use: the refined labels differ from the default's on some face.
        bool differs = false;
        for (std::size_t i = 0; i < meshes.size(); ++i)
          differs |= a.shapes[i].refinedLabels != r.shapes[i].refinedLabels;
        QVERIFY(differs);
        qInfo("shape adaptation: %.3f %.3f", a.shapeAdaptation[0], a.shapeAdaptation[1]);
      } else if (variant == 19) {
        // CX changes eq. 4.11 only: the labels differ from the thesis's refinement on some face.
        bool differs = false;
        for (std::size_t i = 0; i < meshes.size(); ++i)
          differs |= a.shapes[i].refinedLabels != r.shapes[i].refinedLabels;
        QVERIFY(differs);
      } else if (variant == 1) {
        QCOMPARE(a.dissimilarityTermMedians, r.dissimilarityTermMedians);  // medians do not depend on the weights
      } else if (variant == 12) {
        // Three components per cluster fit the same initial clusters better than one Gaussian.
        QVERIFY2(a.modelLogLikelihood > r.modelLogLikelihood + 1e-6,
                 qPrintable(QString("%1 vs %2").arg(a.modelLogLikelihood).arg(r.modelLogLikelihood)));
      } else if (variant == 5) {
        // The three histogram terms became one (term 0); area and geometry terms are the default's.
        QVERIFY(a.dissimilarityTermMedians[0] > 0.0);
        QCOMPARE(a.dissimilarityTermMedians[1], 0.0);
        QCOMPARE(a.dissimilarityTermMedians[2], 0.0);
        QCOMPARE(a.dissimilarityTermMedians[3], r.dissimilarityTermMedians[3]);
        QCOMPARE(a.dissimilarityTermMedians[4], r.dissimilarityTermMedians[4]);
        for (std::size_t i = 0; i < meshes.size(); ++i) QCOMPARE(a.shapes[i].segments, r.shapes[i].segments);
      } else if (variant == 15) {
        // The thesis's five terms are kept (their medians are the default's) and the rich block adds
        // to them (sigma, chosen from the dissimilarities, grows); the segments are the default's.
        QCOMPARE(a.dissimilarityTermMedians, r.dissimilarityTermMedians);
        QVERIFY2(a.sigma > r.sigma, qPrintable(QString("%1 vs %2").arg(a.sigma).arg(r.sigma)));
        for (std::size_t i = 0; i < meshes.size(); ++i) QCOMPARE(a.shapes[i].segments, r.shapes[i].segments);
      } else if (variant == 14) {
        // Every segment ends with one label, and whole segments moved: the refined labels differ from
        // the initial ones on some shape, and from the face-wise refinement.
        bool moved = false, differs = false;
        for (std::size_t i = 0; i < meshes.size(); ++i) {
          const std::vector<int>& seg = a.shapes[i].segments;
          std::vector<int> labelOf(static_cast<std::size_t>(a.shapes[i].numSegments), -1);
          for (std::size_t f = 0; f < seg.size(); ++f) {
            int& l = labelOf[static_cast<std::size_t>(seg[f])];
            if (l < 0) l = a.shapes[i].refinedLabels[f];
            QCOMPARE(a.shapes[i].refinedLabels[f], l);
          }
          moved |= a.shapes[i].refinedLabels != a.shapes[i].initialLabels;
          differs |= a.shapes[i].refinedLabels != r.shapes[i].refinedLabels;
        }
        QVERIFY(moved && differs);
      } else if (variant == 13) {
        // The positions add three terms to eq. 4.3 (sigma grows) and three columns to the Gaussians;
        // the segments of stage 2 and the medians of the five thesis terms are the default's.
        QVERIFY2(a.sigma > r.sigma, qPrintable(QString("%1 vs %2").arg(a.sigma).arg(r.sigma)));
        QCOMPARE(a.dissimilarityTermMedians, r.dissimilarityTermMedians);
        for (std::size_t i = 0; i < meshes.size(); ++i) QCOMPARE(a.shapes[i].segments, r.shapes[i].segments);
        QVERIFY(a.coalignReference >= 0 && r.coalignReference < 0);
        QVERIFY(std::any_of(a.timings.begin(), a.timings.end(),
                            [](const CosegStageTime& t) { return t.stage == "position features (co-alignment)"; }));
        QVERIFY(a.modelLogLikelihood != r.modelLogLikelihood);  // six columns, not three
      } else if (variant == 7) {
        // The context adds a term to eq. 4.3 (so sigma, chosen from the dissimilarities, grows); the
        // segments and the medians of the five eq. 4.3 terms are the default's.
        QVERIFY2(a.sigma > r.sigma, qPrintable(QString("%1 vs %2").arg(a.sigma).arg(r.sigma)));
        QCOMPARE(a.dissimilarityTermMedians, r.dissimilarityTermMedians);
        for (std::size_t i = 0; i < meshes.size(); ++i) QCOMPARE(a.shapes[i].segments, r.shapes[i].segments);
      } else if (variant == 20) {
        // Stages 1-2 and the dissimilarities (so sigma) are the default's; the maps of all 20 ordered pairs were
        // computed in their own stage, none left out, and their term was added (scale > 0) and changed the
        // diffusion map.
        QCOMPARE(a.sigma, r.sigma);
        for (std::size_t i = 0; i < meshes.size(); ++i) QCOMPARE(a.shapes[i].segments, r.shapes[i].segments);
        QVERIFY(std::any_of(a.timings.begin(), a.timings.end(),
                            [](const CosegStageTime& t) { return t.stage == "functional maps"; }));
        QVERIFY(a.mapFailures.empty());
        QVERIFY2(a.mapAffinityScale > 0.0 && a.mapCoverage > 0.0 && a.mapCoverage <= 1.0,
                 qPrintable(QString("scale %1, coverage %2").arg(a.mapAffinityScale).arg(a.mapCoverage)));
        QCOMPARE(r.mapAffinityScale, 0.0);
        QVERIFY(!a.eigenvalues.isApprox(r.eigenvalues));
        qInfo("maps: scale %.3f, mean coverage %.3f", a.mapAffinityScale, a.mapCoverage);
        // With a cache folder the point maps are stored once for the set and read back by the next run (another L
        // would reuse them: they do not depend on it), with the same labels; a damaged file is recomputed.
        QTemporaryDir mapCache;
        QVERIFY(mapCache.isValid());
        CosegOptions cached = v;
        cached.cacheFolder = mapCache.path().toStdString();
        const CosegResult first = cosegment(in, cached);
        const CosegResult again = cosegment(in, cached);
        QVERIFY(!a.mapsFromCache && !first.mapsFromCache && again.mapsFromCache);
        std::vector<fs::path> mapFiles;
        for (const auto& e : fs::directory_iterator(cached.cacheFolder))
          if (e.path().filename().string().rfind("coseg-maps-", 0) == 0) mapFiles.push_back(e.path());
        QCOMPARE(mapFiles.size(), std::size_t(1));
        fs::resize_file(mapFiles[0], fs::file_size(mapFiles[0]) - 3);
        const CosegResult damaged = cosegment(in, cached);
        QVERIFY(!damaged.mapsFromCache);
        for (const CosegResult* c : {&first, &again, &damaged}) {
          QCOMPARE(c->mapCoverage, a.mapCoverage);
          for (std::size_t i = 0; i < meshes.size(); ++i)
            QCOMPARE(c->shapes[i].refinedLabels, a.shapes[i].refinedLabels);
        }
      } else if (variant == 16) {
        // Stages 1-2 and the dissimilarities (so sigma and the diffusion map) are the default's; only the
        // grouping changes, and the note gives the rank (L) and the share of the energy it keeps.
        QCOMPARE(a.sigma, r.sigma);
        QCOMPARE(a.dissimilarityTermMedians, r.dissimilarityTermMedians);
        for (std::size_t i = 0; i < meshes.size(); ++i) QCOMPARE(a.shapes[i].segments, r.shapes[i].segments);
        const auto note = std::find_if(a.notes.begin(), a.notes.end(), [](const std::string& s) {
          return s.rfind("stage 3 (subspace): rank 2 of ", 0) == 0;
        });
        QVERIFY(note != a.notes.end());
        qInfo("%s", note->c_str());
      } else if (variant == 17) {
        // Stages 1-3 are the default's; the models see six columns, so their fit differs, and the note gives
        // the share of the variance of the standardised columns that the three components keep.
        QCOMPARE(a.sigma, r.sigma);
        QVERIFY(a.modelLogLikelihood != r.modelLogLikelihood);
        const auto note = std::find_if(a.notes.begin(), a.notes.end(), [](const std::string& s) {
          return s.rfind("stages 4-5 (rich class models): 3 principal components of 70 supervised columns, ", 0) == 0;
        });
        QVERIFY(note != a.notes.end());
        qInfo("%s", note->c_str());
        QVERIFY(std::any_of(a.timings.begin(), a.timings.end(),
                            [](const CosegStageTime& t) { return t.stage == "rich class models"; }));
      } else if (variant == 9) {
        // The permutations only raise the agreement along the matches; the default leaves it unreported.
        QVERIFY(a.syncSweeps >= 1);
        QVERIFY(a.syncAgreementAfter >= a.syncAgreementBefore && a.syncAgreementAfter <= 1.0);
        QCOMPARE(r.syncSweeps, 0);
        QCOMPARE(a.segmentCluster.size(), r.segmentCluster.size());
      } else if (variant == 11) {
        // The medoid recomputed here: the single run (seeds 1, 2, 3) with the largest sum of agreements
        // with the other two (ties: the lower seed) is returned whole, labels and segments.
        const std::vector<CosegResult>& runs = singleRuns();
        std::vector<const Eigen::VectorXd*> areas;
        for (const Mesh& m : meshes) areas.push_back(&m.faceAreas());
        auto refinedOf = [&](const CosegResult& x) {
          std::vector<const std::vector<int>*> l;
          for (const CosegShapeResult& sr : x.shapes) l.push_back(&sr.refinedLabels);
          return l;
        };
        std::vector<double> sum(3, 0.0);
        for (int p = 0; p < 3; ++p)
          for (int q = 0; q < 3; ++q)
            if (p != q) sum[p] += alignLabelIds(refinedOf(runs[p]), refinedOf(runs[q]), areas, r.numLabels).agreement;
        const int best = static_cast<int>(std::max_element(sum.begin(), sum.end()) - sum.begin());
        QCOMPARE(a.ensembleSeed, static_cast<std::uint64_t>(best + 1));
        QCOMPARE(static_cast<int>(a.ensembleAgreement.size()), 3);
        for (int p = 0; p < 3; ++p) QVERIFY(std::abs(a.ensembleAgreement[p] - sum[p] / 2) < 1e-9);
        for (std::size_t i = 0; i < meshes.size(); ++i) {
          QCOMPARE(a.shapes[i].refinedLabels, runs[best].shapes[i].refinedLabels);
          QCOMPARE(a.shapes[i].initialLabels, runs[best].shapes[i].initialLabels);
          QCOMPARE(a.shapes[i].segments, runs[best].shapes[i].segments);
        }
        QCOMPARE(a.sigma, runs[best].sigma);
        QVERIFY(std::any_of(a.notes.begin(), a.notes.end(),
                            [](const std::string& n) { return n.find("(medoid)") != std::string::npos; }));
      } else if (variant == 10) {
        // The vote recomputed here from the three single runs (seeds 1, 2, 3): each other run's ids
        // mapped to run 1's by the largest overlap (area / shape area, refined labels), then per face
        // the label two runs agree on, else run 1's. Run 1 is r (same options, one run).
        const std::vector<CosegResult>& runs = singleRuns();
        QCOMPARE(static_cast<int>(a.ensembleAgreement.size()), 2);
        bool anyDisagreement = false;
        std::vector<std::vector<int>> map(3);
        for (int k = 1; k < 3; ++k) {
          QCOMPARE(runs[k].numLabels, r.numLabels);
          Eigen::MatrixXd overlap = Eigen::MatrixXd::Zero(r.numLabels, r.numLabels);
          for (std::size_t i = 0; i < meshes.size(); ++i)
            for (int f = 0; f < meshes[i].numFaces(); ++f)
              overlap(runs[k].shapes[i].refinedLabels[f], r.shapes[i].refinedLabels[f]) +=
                  meshes[i].faceAreas()[f] / meshes[i].totalArea();
          map[k] = hungarianMaximize(overlap).rowToColumn;
          const double agreement = hungarianMaximize(overlap).total / static_cast<double>(meshes.size());
          QVERIFY2(std::abs(a.ensembleAgreement[k - 1] - agreement) < 1e-9, qPrintable(QString::number(agreement)));
          QVERIFY(agreement > 0.5 && agreement <= 1.0 + 1e-12);
          anyDisagreement |= agreement < 1.0 - 1e-9;
        }
        QVERIFY2(anyDisagreement, "the three seeds gave the same labels: the vote would not be tested");
        for (std::size_t i = 0; i < meshes.size(); ++i)
          for (int f = 0; f < meshes[i].numFaces(); ++f) {
            const auto vote = [&](auto member) {
              const int l0 = (runs[0].shapes[i].*member)[f], l1 = map[1][(runs[1].shapes[i].*member)[f]],
                        l2 = map[2][(runs[2].shapes[i].*member)[f]];
              return l1 == l2 ? l1 : l0;  // two agree (l0 == l1 or l0 == l2 gives l0 too), else run 1's
            };
            QCOMPARE(a.shapes[i].refinedLabels[f], vote(&CosegShapeResult::refinedLabels));
            QCOMPARE(a.shapes[i].initialLabels[f], vote(&CosegShapeResult::initialLabels));
          }
        QCOMPARE(a.shapes[0].segments, r.shapes[0].segments);  // the reference run's segments
      } else if (variant == 18) {
        QVERIFY(std::find(a.notes.begin(), a.notes.end(),
                          "stage 3: 4 clusters merged to 2 across borders that are not creases") != a.notes.end());
        QCOMPARE(a.numLabels, 2);
        for (std::size_t i = 0; i < meshes.size(); ++i) QCOMPARE(a.shapes[i].segments, r.shapes[i].segments);
      } else if (variant == 6) {
        QVERIFY(
            std::find(a.notes.begin(), a.notes.end(),
                      "stage 3: consensus of 10 of 10 bags of the shapes (average linkage on 1 - co-association)") !=
            a.notes.end());
        // Bags of every shape are the default's grouping each time: a 0/1 co-association whose average
        // linkage gives back exactly the default's clusters.
        v.parallel = true;
        v.baggingFraction = 1.0;
        const CosegResult full = cosegment(in, v);
        for (std::size_t i = 0; i < meshes.size(); ++i)
          QCOMPARE(full.shapes[i].initialLabels, r.shapes[i].initialLabels);
      }
    }
    // Out-of-range options of the variants: InvalidInput before any work.
    const std::vector<std::function<void(CosegOptions&)>> badOptions{
        [](CosegOptions& b) { b.refineRounds = 0; },
        [](CosegOptions& b) { b.selfTrainFolds = 1; },
        [](CosegOptions& b) { b.selfTrainFacesPerShape = 5; },
        [](CosegOptions& b) { b.spectralScalingNeighbour = 0; },
        [](CosegOptions& b) { b.minClusterCoverage = 1.5; },
        [](CosegOptions& b) { b.baggingRounds = -1; },
        [](CosegOptions& b) { b.baggingFraction = 0.0; },
        [](CosegOptions& b) { b.ensembleRuns = 0; },
        [](CosegOptions& b) { b.richModelDimensions = -1; },
        [](CosegOptions& b) { b.richModelDimensions = 71; },  // the supervised descriptors have 70 columns
        [](CosegOptions& b) { b.overclusterFactor = 0; },
        [](CosegOptions& b) { b.overclusterBorderShare = 0.0; },
        [](CosegOptions& b) { b.convexAngleScale = 0.0; },
        [](CosegOptions& b) { b.convexAngleScale = 1.5; },
        [](CosegOptions& b) {
          b.overclusterFactor = 2;
          b.clustering = CosegOptions::Clustering::Ward;
        },
        [](CosegOptions& b) {
          b.baggingRounds = 5;
          b.clustering = CosegOptions::Clustering::KMeans;
        }};
    for (const auto& makeBad : badOptions) {
      CosegOptions bad = o;
      makeBad(bad);
      QVERIFY_THROWS_EXCEPTION(InvalidInput, cosegment(in, bad));
    }
  }
  void guidedByOneLabelledShape() {
    PARTSCOPE_REQUIRE_SHARED_DATA();
    // Five octopuses; the first is the example (its truth as body = 0, leg = 1, with a third,
    // unused label id 2). The others are labelled by propagation, scored with the names known.
    const fs::path dir = partscope::test::sharedData() / "labeledDb" / "Octopus";
    std::vector<Mesh> meshes;
    std::vector<std::vector<int>> t;
    for (const char* id : {"125", "124", "121", "129", "128"}) {
      meshes.push_back(readMesh(dir / (std::string(id) + ".off")));
      const Labeling truth = readLabels(dir / (std::string(id) + "_labels.txt"), meshes.back());
      t.emplace_back();
      for (int l : truth.faceLabels) t.back().push_back(l < 0 ? -1 : (truth.names[l] == "leg" ? 1 : 0));
    }
    std::vector<CosegInputShape> in;
    for (std::size_t i = 0; i < meshes.size(); ++i) in.push_back({std::to_string(i), &meshes[i], ""});
    in[0].exampleLabels = &t[0];
    const std::vector<int> wrongSize(3, 0);
    in[1].exampleLabels = &wrongSize;  // does not fit: ignored with a warning, shape 1 is labelled like the others
    CosegOptions o;
    o.numLabels = 3;
    o.descriptors.sdf.raysPerFace = 16;
    const CosegResult r = cosegment(in, o);
    QVERIFY(r.guided);
    QCOMPARE(r.numLabels, 3);
    QVERIFY(r.shapes[0].example);
    QVERIFY(!r.shapes[1].example);
    QVERIFY(!r.shapes[1].warnings.empty() && r.shapes[1].warnings.back().find("example labels ignored") == 0);
    QCOMPARE(r.shapes[0].refinedLabels, t[0]);  // the example keeps its labels
    const std::vector<int> identity{0, 1, 2};
    for (std::size_t i = 1; i < meshes.size(); ++i) {
      const double acc = labelingAccuracy(meshes[i].faceAreas(), r.shapes[i].refinedLabels, t[i], identity);
      qInfo("guided octopus %zu: %.1f%%", i, 100 * acc);
      // One label everywhere scores the body or the leg area fraction only; the names must carry over.
      QVERIFY2(acc >= 0.85, qPrintable(QString::number(acc)));
      for (int l : r.shapes[i].refinedLabels) QVERIFY(l == 0 || l == 1);  // no shape has label 2
    }
    // Nearest-example guidance labels the set too, and both are the same serially.
    CosegOptions n = o;
    n.guidance = CosegOptions::Guidance::Nearest;
    const CosegResult a = cosegment(in, n);
    n.parallel = false;
    const CosegResult b = cosegment(in, n);
    for (std::size_t i = 0; i < meshes.size(); ++i) QCOMPARE(a.shapes[i].refinedLabels, b.shapes[i].refinedLabels);
    // An example that marks every face unlabelled is not an example: the run is unsupervised.
    const std::vector<int> none(static_cast<std::size_t>(meshes[0].numFaces()), -1);
    in[0].exampleLabels = &none;
    in[1].exampleLabels = nullptr;
    QVERIFY(!cosegment(in, o).guided);
  }
  // writeCosegOutput: a used shape gets .seg/.json/_initial.seg, a shape whose labels do not fit
  // its mesh is reported in report.json and the others are still written, a skipped shape writes
  // nothing; report.json carries the run-level fields and `extra`; a size mismatch throws.
  void outputFilesAndReport() {
    namespace fs = std::filesystem;
    const Mesh cube = test::unitCube();
    const int F = cube.numFaces();
    CosegResult r;
    r.numLabels = 2;
    r.numSegments = 3;
    auto used = [F](const char* name, int faces) {
      CosegShapeResult s;
      s.name = name;
      s.used = true;
      s.status = "ok";
      s.initialLabels.assign(static_cast<std::size_t>(F), 0);
      s.refinedLabels.assign(static_cast<std::size_t>(faces), 0);
      s.refinedLabels[0] = 1;
      return s;
    };
    const CosegShapeResult a = used("a", F);
    const CosegShapeResult b = used("b", F - 1);  // does not fit the cube
    CosegShapeResult c;
    c.name = "c";
    c.status = "skipped: cannot read c.off";
    r.shapes = {a, b, c};
    CosegOptions o;
    o.numLabels = 2;
    QTemporaryDir tmp;
    const fs::path out = fs::path(tmp.path().toStdString()) / "sub" / "out";
    QVERIFY_THROWS_EXCEPTION(InvalidInput, writeCosegOutput(out, {&cube}, r, o));
    QVERIFY(!fs::exists(out));
    const CosegOutputResult w = writeCosegOutput(out, {&cube, &cube, nullptr}, r, o, {{"folder", "x"}});
    QCOMPARE(w.written, 1);
    QCOMPARE(w.shapes[0].files.size(), std::size_t(3));
    const Labeling back = readLabels(out / "a.seg", cube);
    QCOMPARE(back.faceLabels, a.refinedLabels);
    QCOMPARE(readLabels(out / "a_initial.seg", cube).faceLabels, a.initialLabels);
    QCOMPARE(readLabels(out / "a.json", cube).names,
             (std::vector<std::string>{"part0", "part1"}));  // .seg has no names
    QVERIFY(w.shapes[1].status.rfind("labels not written", 0) == 0);
    QVERIFY(!fs::exists(out / "b.seg") && !fs::exists(out / "c.seg"));
    const auto report = nlohmann::json::parse(readFileToString(w.report));
    QCOMPARE(report["folder"].get<std::string>(), std::string("x"));
    QCOMPARE(report["labels"].get<int>(), 2);
    QCOMPARE(report["shapes"].size(), std::size_t(3));
    QCOMPARE(report["shapes"][0]["files"].size(), std::size_t(2));
    QVERIFY(report["shapes"][1]["status"].get<std::string>().rfind("labels not written", 0) == 0);
    QCOMPARE(report["shapes"][2]["used"].get<bool>(), false);
    // No temporary file is left behind.
    for (const auto& e : fs::directory_iterator(out))
      QVERIFY2(e.path().extension() != ".tmp" && e.path().filename().string().find(".tmp") == std::string::npos,
               e.path().string().c_str());
  }

  void coalignedOrientationIsConsistent() {
    PARTSCOPE_REQUIRE_SHARED_DATA();
    // Three octopuses plus a rotated copy of the first: with the set co-aligned, the copy must get
    // the first one's up, rotated (each shape's own principal-axis guess need not agree).
    const fs::path dir = partscope::test::sharedData() / "labeledDb" / "Octopus";
    std::vector<Mesh> meshes;
    for (const char* id : {"125", "124", "121"}) meshes.push_back(readMesh(dir / (std::string(id) + ".off")));
    const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -1, 0.5).normalized()).toRotationMatrix();
    Mesh::Vertices V = meshes[0].vertices();
    for (Eigen::Index i = 0; i < V.rows(); ++i) V.row(i) = (R * V.row(i).transpose()).transpose();
    meshes.emplace_back(V, meshes[0].faces());
    std::vector<CosegInputShape> in;
    for (std::size_t i = 0; i < meshes.size(); ++i) in.push_back({std::to_string(i), &meshes[i], ""});
    CosegOptions o;
    o.numLabels = 2;
    o.descriptors.sdf.raysPerFace = 8;
    o.coalignSet = true;
    const CosegResult r = cosegment(in, o);
    QVERIFY(r.coalignReference >= 0 && r.coalignReference < 4);
    for (const auto& sh : r.shapes) {
      QVERIFY(sh.used);
      QVERIFY(std::abs(sh.up.norm() - 1.0) < 1e-9);
    }
    const double err = (r.shapes[3].up - R * r.shapes[0].up).norm();
    QVERIFY2(err < 0.1, qPrintable(QString::number(err)));
    QVERIFY(r.shapes[3].coalignResidual < 0.1 || r.coalignReference == 3);
    // Serial run: same ups and labels.
    o.parallel = false;
    const CosegResult s = cosegment(in, o);
    for (std::size_t i = 0; i < meshes.size(); ++i) {
      QCOMPARE(s.shapes[i].up, r.shapes[i].up);
      QCOMPARE(s.shapes[i].refinedLabels, r.shapes[i].refinedLabels);
    }
    // Snapped: every up is a signed coordinate axis.
    o.snapUpToFileAxes = true;
    const CosegResult t = cosegment(in, o);
    for (const auto& sh : t.shapes) QCOMPARE(sh.up.cwiseAbs().maxCoeff(), 1.0);
  }
};

QTEST_APPLESS_MAIN(TestCosegPipeline)
#include "test_coseg_pipeline.moc"
