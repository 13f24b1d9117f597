// Tests of core/mesh/point_labels: points spread uniformly by area (inside their faces, in the proportions of
// the areas, the same for a seed), labels from points on a grid where the nearest points are known by
// construction (the vote, the distance limit, points in another frame), the round trip on the example glasses,
// and the files (PLY with names, ShapeNet part's text forms) with their errors.
#include <QtTest>

#include <Eigen/Geometry>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/point_labels.h"
#include "test_meshes.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;

namespace {

// A 10 x 10 grid of unit squares; face f is in square f / 2 (column (f / 2) % 10, row (f / 2) / 10).
constexpr int kN = 10;
int column(int f) { return (f / 2) % kN; }

Labeling halves(const Mesh& grid, int splitColumn) {
  Labeling l;
  l.names = {"left", "right"};
  l.colours = {defaultLabelColour(0), defaultLabelColour(1)};
  for (int f = 0; f < grid.numFaces(); ++f) l.faceLabels.push_back(column(f) < splitColumn ? 0 : 1);
  return l;
}

// Four points per unit square, at its quarter points, labelled by the half the square is in.
LabelledPoints quarterPoints(int columns = kN) {
  LabelledPoints p;
  p.names = {"left", "right"};
  p.points.resize(4 * columns * kN, 3);
  int i = 0;
  for (int j = 0; j < kN; ++j)
    for (int c = 0; c < columns; ++c)
      for (double dy : {0.25, 0.75})
        for (double dx : {0.25, 0.75}) {
          p.points.row(i++) << c + dx, j + dy, 0.0;
          p.labels.push_back(c < kN / 2 ? 0 : 1);
        }
  return p;
}

bool inside(const Mesh& m, int f, const Eigen::RowVector3d& p) {
  const Eigen::RowVector3d a = m.vertices().row(m.faces()(f, 0)), b = m.vertices().row(m.faces()(f, 1)),
                           c = m.vertices().row(m.faces()(f, 2));
  const double area = (b - a).cross(c - a).norm();
  const double sum = (b - p).cross(c - p).norm() + (c - p).cross(a - p).norm() + (a - p).cross(b - p).norm();
  return std::abs(sum - area) < 1e-9 * std::max(1.0, area);
}

std::string message(const std::exception& e) { return e.what(); }

}  // namespace

class TestPointLabels : public QObject {
  Q_OBJECT
 private slots:
  void pointsAreSpreadByArea() {
    const Mesh grid = test::planeGrid(kN, kN);
    const Labeling l = halves(grid, 2);  // "left" has 20% of the area
    PointSampleOptions o;
    o.count = 20000;
    const LabelledPoints p = samplePoints(grid, l, o);
    QCOMPARE(p.numPoints(), 20000);
    QCOMPARE(p.names, l.names);
    int left = 0;
    for (int i = 0; i < p.numPoints(); ++i) {
      const int f = p.faces[static_cast<std::size_t>(i)];
      QVERIFY(inside(grid, f, p.points.row(i)));
      QCOMPARE(p.labels[static_cast<std::size_t>(i)], l.faceLabels[static_cast<std::size_t>(f)]);
      QVERIFY((p.normals.row(i) - grid.faceNormals().row(f)).norm() < 1e-12);
      left += p.labels[static_cast<std::size_t>(i)] == 0;
    }
    // Binomial: sd = sqrt(0.2 * 0.8 / 20000) = 0.0028; 5 sd.
    QVERIFY2(std::abs(left / 20000.0 - 0.2) < 0.014, qPrintable(QString::number(left)));
    // Uniform over one triangle: the mean of its points is its centroid (sd per coordinate ~ 0.24 / sqrt(n)).
    const Mesh one = test::gridMesh(1, 1, 3.0, 1.0);  // two triangles of area 1.5
    Labeling whole = Labeling::unlabelled(one.numFaces());
    const LabelledPoints q = samplePoints(one, whole, o);
    Eigen::RowVector3d mean[2] = {Eigen::RowVector3d::Zero(), Eigen::RowVector3d::Zero()};
    int count[2] = {0, 0};
    for (int i = 0; i < q.numPoints(); ++i) {
      const int f = q.faces[static_cast<std::size_t>(i)];
      QVERIFY(inside(one, f, q.points.row(i)));
      mean[f] += q.points.row(i);
      ++count[f];
      QCOMPARE(q.labels[static_cast<std::size_t>(i)], kUnlabelled);
    }
    for (int f = 0; f < 2; ++f)
      QVERIFY2((mean[f] / count[f] - one.faceCentroids().row(f)).norm() < 0.03, qPrintable(QString("face %1").arg(f)));
    // The same points for a seed, others for another.
    QCOMPARE(samplePoints(grid, l, o).points, p.points);
    o.seed = 2;
    QVERIFY(samplePoints(grid, l, o).points != p.points);
    // Labelled faces only.
    Labeling part = l;
    for (int f = 0; f < grid.numFaces(); ++f)
      if (column(f) >= 5) part.faceLabels[static_cast<std::size_t>(f)] = kUnlabelled;
    o.labelledOnly = true;
    o.count = 500;
    const LabelledPoints onlyLabelled = samplePoints(grid, part, o);
    for (int i = 0; i < onlyLabelled.numPoints(); ++i) {
      QVERIFY(onlyLabelled.labels[static_cast<std::size_t>(i)] != kUnlabelled);
      QVERIFY(onlyLabelled.points(i, 0) <= 5.0);
    }
    QVERIFY_THROWS_EXCEPTION(InvalidInput, samplePoints(grid, Labeling::unlabelled(grid.numFaces()), o));
    o.labelledOnly = false;
    o.count = 0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, samplePoints(grid, l, o));
    o.count = 10;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, samplePoints(grid, Labeling::unlabelled(3), o));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, sampleSurface(grid, std::vector<double>(grid.numFaces(), 0.0), 5, 1));
    std::vector<double> negative(static_cast<std::size_t>(grid.numFaces()), 1.0);
    negative[3] = -1.0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, sampleSurface(grid, negative, 5, 1));
  }

  // Quarter points: each triangle's centroid is 0.118 from one point of its square and 0.425 from two more;
  // every other point is at least 0.589 away. So with k = 3 each face sees three points of its own square.
  void facesTakeTheLabelOfTheirNearestPoints() {
    const Mesh grid = test::planeGrid(kN, kN);
    LabelledPoints p = quarterPoints();
    const Labeling truth = halves(grid, kN / 2);
    PointTransferOptions o;
    o.neighbours = 3;
    PointTransferReport r;
    const Labeling three = faceLabelsFromPoints(grid, p, o, &r);
    QCOMPARE(three.faceLabels, truth.faceLabels);
    QCOMPARE(three.names, p.names);
    QCOMPARE(r.farFaces, 0);
    // The nearest point of every centroid is 0.118 away; the spacing is sqrt(100 / 400) = 0.5.
    QVERIFY(std::abs(r.medianDistance - std::sqrt(2.0) / 12.0 / 0.5) < 1e-9);
    // One stray point: the face it is nearest to follows it with k = 1, and is outvoted with k = 3.
    const int face = 2 * (2 * kN + 2);
    int stray = 0;
    for (int i = 1; i < p.numPoints(); ++i)
      if ((p.points.row(i) - grid.faceCentroids().row(face)).norm() <
          (p.points.row(stray) - grid.faceCentroids().row(face)).norm())
        stray = i;
    p.labels[static_cast<std::size_t>(stray)] = 1;
    QCOMPARE(faceLabelsFromPoints(grid, p, o).faceLabels, truth.faceLabels);
    o.neighbours = 1;
    const Labeling nearest = faceLabelsFromPoints(grid, p, o);
    for (int f = 0; f < grid.numFaces(); ++f)
      QCOMPARE(nearest.faceLabels[static_cast<std::size_t>(f)], f == face ? 1 : truth.faceLabels[f]);
    // Unlabelled points give unlabelled faces.
    std::fill(p.labels.begin(), p.labels.end(), kUnlabelled);
    for (int l : faceLabelsFromPoints(grid, p, o).faceLabels) QCOMPARE(l, kUnlabelled);
    o.neighbours = 0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, faceLabelsFromPoints(grid, p, o));
  }

  // Points on the left 6 columns only (240 points, spacing sqrt(100 / 240) = 0.645, limit 4 spacings = 2.58):
  // a face stays unlabelled exactly when its centroid is farther than that from the last column of points.
  void facesFarFromEveryPointStayUnlabelled() {
    const Mesh grid = test::planeGrid(kN, kN);
    const LabelledPoints p = quarterPoints(6);
    PointTransferReport r;
    const Labeling l = faceLabelsFromPoints(grid, p, {}, &r);
    const double limit = 4.0 * std::sqrt(100.0 / 240.0);
    int far = 0;
    for (int f = 0; f < grid.numFaces(); ++f) {
      const Eigen::RowVector3d c = grid.faceCentroids().row(f);
      double d = 1e9;
      for (int i = 0; i < p.numPoints(); ++i) d = std::min(d, (p.points.row(i) - c).norm());
      QCOMPARE(l.faceLabels[static_cast<std::size_t>(f)] == kUnlabelled, d > limit);
      far += d > limit;
    }
    QVERIFY(far > 0);
    QCOMPARE(r.farFaces, far);
    QCOMPARE(r.farAreaShare, far / double(grid.numFaces()));
    // Points in another frame: refused, saying so.
    LabelledPoints moved = p;
    moved.points.col(2).array() += 100.0;
    try {
      faceLabelsFromPoints(grid, moved);
      QFAIL("labelled a mesh from points 100 units away");
    } catch (const InvalidInput& e) {
      QVERIFY2(message(e).find("do not lie on the mesh") != std::string::npos, e.what());
      QVERIFY2(message(e).find("another frame or scale") != std::string::npos, e.what());
    }
    LabelledPoints wrong = p;
    wrong.labels[0] = 2;  // no such label
    QVERIFY_THROWS_EXCEPTION(InvalidInput, faceLabelsFromPoints(grid, wrong));
    wrong.labels.pop_back();
    QVERIFY_THROWS_EXCEPTION(InvalidInput, faceLabelsFromPoints(grid, wrong));
  }

  // Uniform points: the nearest point of a face is 0.47 spacings away in the median (Poisson: the median r of
  // pi r^2 n / A = ln 2).
  void uniformPointsAreHalfASpacingAway() {
    const Mesh grid = test::gridMesh(100, 100, 100.0, 100.0);
    PointSampleOptions o;
    o.count = 5000;
    PointTransferReport r;
    faceLabelsFromPoints(grid, samplePoints(grid, halves(grid, 50), o), {}, &r);
    QVERIFY2(std::abs(r.medianDistance - std::sqrt(std::log(2.0) / M_PI)) < 0.03,
             qPrintable(QString::number(r.medianDistance)));
    QCOMPARE(r.farFaces, 0);
  }

  // Faces -> points -> faces on the example glasses' ground truth: only faces near part boundaries can move, so
  // nearly all the area keeps its label.
  void theRoundTripKeepsTheFacesAwayFromBoundaries() {
    const std::filesystem::path dir = test::examples() / "glasses";
    const Mesh mesh = readMesh(dir / "46.off");
    const Labeling truth = readLabels(dir / "46_labels.txt", mesh);
    PointSampleOptions o;
    o.count = 10000;
    const LabelledPoints p = samplePoints(mesh, truth, o);
    const Labeling back = faceLabelsFromPoints(mesh, p);
    double agree = 0.0;
    for (int f = 0; f < mesh.numFaces(); ++f)
      if (back.faceLabels[static_cast<std::size_t>(f)] == truth.faceLabels[static_cast<std::size_t>(f)])
        agree += mesh.faceAreas()[f];
    const double share = agree / mesh.totalArea();
    qInfo("glasses/46: %.2f%% of the area keeps its label through 10,000 points", 100.0 * share);
    QVERIFY2(share > 0.97, qPrintable(QString::number(share)));
  }

  // A folder to points and back: every example glasses shape through 10,000 points each; a shape whose points
  // are missing, corrupt or doubled is skipped with the reason; ShapeNet part's points/ + points_label/ layout.
  void foldersOfLabelledPoints() {
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    const std::filesystem::path root(tmp.path().toStdString()), glasses = test::examples() / "glasses";
    PointSampleOptions o;
    o.count = 10000;
    const PointFolderReport sampled = samplePointsInFolder(glasses, {}, root / "points", ".ply", o);
    QCOMPARE(sampled.written.size(), std::size_t(6));
    QVERIFY(sampled.skipped.empty());
    QCOMPARE(sampled.written[0].files, std::vector<std::filesystem::path>{root / "points" / "46.ply"});
    const PointFolderReport back = labelFolderFromPoints(glasses, root / "points", root / "labels");
    QCOMPARE(back.written.size(), std::size_t(6));
    for (const auto& shape : back.written) {
      const Mesh mesh = readMesh(glasses / (shape.name + ".off"));
      const Labeling truth = readLabels(glasses / (shape.name + "_labels.txt"), mesh);
      const Labeling got = readLabels(root / "labels" / (shape.name + ".json"), mesh);
      QCOMPARE(got.names, truth.names);
      double agree = 0.0;
      for (int f = 0; f < mesh.numFaces(); ++f)
        if (got.faceLabels[static_cast<std::size_t>(f)] == truth.faceLabels[static_cast<std::size_t>(f)])
          agree += mesh.faceAreas()[f];
      QVERIFY2(agree / mesh.totalArea() > 0.97, qPrintable(QString::fromStdString(shape.name)));
      QCOMPARE(shape.transfer.farFaces, 0);
    }
    // Missing, corrupt and doubled points: skipped, each with its reason; the others are written.
    std::filesystem::remove(root / "points" / "47.ply");
    std::ofstream(root / "points" / "52.ply") << "ply\nformat ascii 1.0\nelement vertex 2\n";
    std::filesystem::copy_file(root / "points" / "53.ply", root / "points" / "53.txt");
    const PointFolderReport partial = labelFolderFromPoints(glasses, root / "points", root / "labels2");
    QCOMPARE(partial.written.size(), std::size_t(3));
    QCOMPARE(partial.skipped.size(), std::size_t(3));
    const auto why = [&](const std::string& name) {
      for (const auto& [n, reason] : partial.skipped)
        if (n == name) return reason;
      return std::string("(not skipped)");
    };
    QVERIFY2(why("47").find("no points file 47.ply") != std::string::npos, why("47").c_str());
    QVERIFY2(why("52").find("52.ply") != std::string::npos, why("52").c_str());
    QVERIFY2(why("53").find("two points files") != std::string::npos, why("53").c_str());
    // ShapeNet part's layout: points/<name>.pts with points_label/<name>.seg.
    const PointFolderReport pts = samplePointsInFolder(glasses, {}, root / "shapenet" / "points", ".pts", o);
    QCOMPARE(pts.written[0].files.size(), std::size_t(2));
    std::filesystem::create_directories(root / "shapenet" / "points_label");
    for (const auto& shape : pts.written)
      std::filesystem::rename(shape.files[1], root / "shapenet" / "points_label" / (shape.name + ".seg"));
    QCOMPARE(findPointsFile(root / "shapenet", "46"), root / "shapenet" / "points" / "46.pts");
    QCOMPARE(labelFolderFromPoints(glasses, root / "shapenet", root / "labels3").written.size(), std::size_t(6));
    // The folders: never the meshes' folder; only the three point formats.
    QVERIFY_THROWS_EXCEPTION(InvalidInput, labelFolderFromPoints(glasses, root / "points", glasses));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, samplePointsInFolder(glasses, {}, glasses, ".ply"));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, samplePointsInFolder(glasses, {}, root / "xyz", ".xyz"));
    QVERIFY(!std::filesystem::exists(root / "xyz"));
  }

  void filesOfLabelledPoints() {
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    const std::filesystem::path root(tmp.path().toStdString());
    const Mesh grid = test::planeGrid(kN, kN);
    Labeling l = halves(grid, 3);
    l.names = {"seat", "back rest"};
    for (std::size_t f = 0; f < 10; ++f) l.faceLabels[f] = kUnlabelled;
    PointSampleOptions o;
    o.count = 300;
    const LabelledPoints p = samplePoints(grid, l, o);
    const auto same = [&](const LabelledPoints& q, bool names, bool normals) {
      QCOMPARE(q.numPoints(), p.numPoints());
      QVERIFY((q.points - p.points).cwiseAbs().maxCoeff() < 1e-5);
      QCOMPARE(q.normals.rows(), normals ? p.normals.rows() : 0);
      QCOMPARE(q.labels, p.labels);
      QCOMPARE(q.names, (names ? p.names : std::vector<std::string>{"0", "1"}));
    };
    // PLY keeps the names (header comments); .txt is ShapeNet part's x y z nx ny nz label; .pts + .seg.
    QCOMPARE(writeLabelledPoints(root / "p.ply", p).size(), std::size_t(1));
    same(readLabelledPoints(root / "p.ply"), true, false);
    writeLabelledPoints(root / "p.txt", p);
    same(readLabelledPoints(root / "p.txt"), false, true);
    const auto written = writeLabelledPoints(root / "p.pts", p);
    QCOMPARE(written.size(), std::size_t(2));
    QCOMPARE(written[1], root / "p.seg");
    QCOMPARE(labelledPointsFiles(root / "p.pts"), written);
    QCOMPARE(labelledPointsFiles(root / "p.PLY"), std::vector<std::filesystem::path>{root / "p.PLY"});
    same(readLabelledPoints(root / "p.pts", root / "p.seg"), false, false);
    same(readLabelledPoints(root / "p.pts"), false, false);  // p.seg beside it is found
    // ShapeNet part's layout: points/<id>.pts and points_label/<id>.seg; a .seg beside the .pts comes first.
    std::filesystem::create_directories(root / "points");
    std::filesystem::create_directories(root / "points_label");
    std::filesystem::copy_file(root / "p.pts", root / "points" / "a.pts");
    std::filesystem::copy_file(root / "p.seg", root / "points_label" / "a.seg");
    QCOMPARE(pointLabelFileFor(root / "points" / "a.pts"), root / "points_label" / "a.seg");
    same(readLabelledPoints(root / "points" / "a.pts"), false, false);
    std::ofstream(root / "points" / "a.seg") << "bad\n";
    QCOMPARE(pointLabelFileFor(root / "points" / "a.pts"), root / "points" / "a.seg");
    QVERIFY(pointLabelFileFor(root / "q.pts").empty());
    // File ids become labels in increasing order, only those some point has; 12.000000 is an id.
    const LabelledPoints ids =
        parseLabelledPoints("0 0 0 15\n1 0 0 12.000000\n# a comment\n\n0 1 0 -1\n1 1 0 12\n", "ids.txt");
    QCOMPARE(ids.names, (std::vector<std::string>{"12", "15"}));
    QCOMPARE(ids.labels, (std::vector<int>{1, 0, kUnlabelled, 0}));
    QCOMPARE(ids.points(3, 0), 1.0);
    const LabelledPoints normal = parseLabelledPoints("0 0 0 0 0 2 3\n1 0 0 0 0 -1 3\n", "n.txt");
    QCOMPARE(normal.normals(0, 2), 1.0);  // made unit
    QCOMPARE(normal.names, std::vector<std::string>{"3"});
    // Errors name the file and the problem.
    const auto fails = [](auto read, const char* what) {
      try {
        read();
        QFAIL(qPrintable(QString("no error for: ") + what));
      } catch (const IoError& e) {
        QVERIFY2(message(e).find(what) != std::string::npos, e.what());
      }
    };
    fails([] { parseLabelledPoints("0 0 0 1\n1 0 0\n", "short.txt"); }, "short.txt");
    fails([] { parseLabelledPoints("0 0 0 1\n1 0 0\n", "short.txt"); }, "3 values where the first line has 4");
    fails([] { parseLabelledPoints("0 0 0 1 2\n", "five.txt"); }, "expected x y z");
    fails([] { parseLabelledPoints("0 0 0 1.5\n", "half.txt"); }, "is not an id");
    fails([] { parseLabelledPoints("0 0 0 -2\n", "neg.txt"); }, "is not an id");
    fails([] { parseLabelledPoints("0 0 0 2000000\n", "big.txt"); }, "is not an id");
    fails([] { parseLabelledPoints("0 0 0 x\n", "word.txt"); }, "expected a number");
    fails([] { parseLabelledPoints("", "empty.txt"); }, "has no points");
    fails([] { parseLabelledPoints("0 0 0\n1 0 0\n", "xyz.pts"); }, "has no label column");
    fails([] { parseLabelledPoints("0 0 0\n1 0 0\n", "xyz.pts", "1\n", "one.seg"); }, "has 1 labels but there are 2");
    fails([] { parseLabelledPoints("0 0 0\n", "xyz.pts", "1 2\n", "two.seg"); }, "one id per point");
    fails([] { parseLabelledPoints("0 0 0 1\n", "x.txt", "1\n", "both.seg"); }, "have theirs in x.txt");
    std::ofstream(root / "nolabel.ply") << "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                           "property float y\nproperty float z\nend_header\n0 0 0\n";
    fails([&] { readLabelledPoints(root / "nolabel.ply"); }, "has no integer vertex 'label'");
    std::ofstream(root / "one.seg") << "4\n";
    QCOMPARE(readLabelledPoints(root / "nolabel.ply", root / "one.seg").names, std::vector<std::string>{"4"});
    fails([&] { readLabelledPoints(root / "p.ply", root / "one.seg"); }, "have theirs in");
    fails([&] { readLabelledPoints(root / "missing.ply"); }, "missing.ply");
    // A binary point cloud (float x y z, uchar label), as point tools write them.
    {
      std::ofstream bin(root / "binary.ply", std::ios::binary);
      bin << "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
             "property float z\nproperty uchar label\nend_header\n";
      const float xyz[2][3] = {{0.5f, 1.5f, -2.0f}, {3.0f, 0.0f, 1.0f}};
      const unsigned char labels[2] = {9, 4};
      for (int i = 0; i < 2; ++i) {
        bin.write(reinterpret_cast<const char*>(xyz[i]), sizeof xyz[i]);
        bin.write(reinterpret_cast<const char*>(&labels[i]), 1);
      }
    }
    const LabelledPoints binary = readLabelledPoints(root / "binary.ply");
    QCOMPARE(binary.names, (std::vector<std::string>{"4", "9"}));
    QCOMPARE(binary.labels, (std::vector<int>{1, 0}));
    QCOMPARE(binary.points(0, 2), -2.0);
    QCOMPARE(binary.points(1, 0), 3.0);
    // A mesh PLY with vertex labels reads as its vertices.
    std::ofstream(root / "mesh.ply") << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                        "property float y\nproperty float z\nproperty int label\n"
                                        "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                        "0 0 0 7\n1 0 0 7\n0 1 0 -1\n3 0 1 2\n";
    QCOMPARE(readLabelledPoints(root / "mesh.ply").labels, (std::vector<int>{0, 0, kUnlabelled}));
    // Points that do not fit their labels are not written.
    LabelledPoints bad = p;
    bad.labels.pop_back();
    QVERIFY_THROWS_EXCEPTION(InvalidInput, writeLabelledPoints(root / "bad.ply", bad));
    QVERIFY(!std::filesystem::exists(root / "bad.ply"));
  }
};

QTEST_APPLESS_MAIN(TestPointLabels)
#include "test_point_labels.moc"
