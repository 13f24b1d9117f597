// Tests of core/methods/coseg/shape_segments (the Segments tool, `partscope-cli segments`): the contracts of one
// shape's candidate segments (ids, connectivity, the smallest segment, the most segments, determinism, the
// descriptors kept for another setting) on the bundled example meshes, with their ground truths for how well the
// segments fit the parts; splitting one segment (analytic, and on the example shapes); two separate pieces; the CGAL
// demo meshes with real defects; bad input and cancelling.
#include <QtTest>

#include <algorithm>
#include <fstream>
#include <map>
#include <memory>
#include <set>

#include "label_test_support.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/selection.h"
#include "methods/coseg/coseg_output.h"
#include "methods/coseg/shape_segments.h"
#include "test_meshes.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;

namespace {

// The contracts every segmentation must keep; returns an empty string or what broke.
std::string contractBroken(const Mesh& m, const ShapeSegments& r, const ShapeSegmentOptions& o) {
  if (static_cast<int>(r.segments.size()) != m.numFaces()) return "one id per face";
  // At most maxSegments, unless the mesh has more pieces than that (a piece has no neighbour to merge into).
  int pieces = 0;
  std::vector<char> reached(static_cast<std::size_t>(m.numFaces()), 0);
  for (int f = 0; f < m.numFaces(); ++f)
    if (!reached[static_cast<std::size_t>(f)]) {
      ++pieces;
      for (int g : connectedComponentFaces(m, f)) reached[static_cast<std::size_t>(g)] = 1;
    }
  if (r.count < 1 || r.count > std::max(o.maxSegments, pieces))
    return "count " + std::to_string(r.count) + " of " + std::to_string(pieces) + " pieces";
  std::vector<double> area(static_cast<std::size_t>(r.count), 0.0);
  for (int f = 0; f < m.numFaces(); ++f) {
    const int s = r.segments[static_cast<std::size_t>(f)];
    if (s < 0 || s >= r.count) return "id out of range at face " + std::to_string(f);
    area[static_cast<std::size_t>(s)] += m.faceAreas()[f];
  }
  std::vector<char> seen(static_cast<std::size_t>(r.count), 0);
  const double total = m.faceAreas().sum();
  for (int f = 0; f < m.numFaces(); ++f) {
    const int s = r.segments[static_cast<std::size_t>(f)];
    if (seen[static_cast<std::size_t>(s)]) continue;
    seen[static_cast<std::size_t>(s)] = 1;
    // Edge-connected: the faces reached from the first face of the segment through its own faces are all of it.
    const auto size = static_cast<std::size_t>(std::count(r.segments.begin(), r.segments.end(), s));
    if (connectedComponentFaces(m, f, r.segments, true).size() != size)
      return "segment " + std::to_string(s) + " is not edge-connected";
    // At least the smallest segment, unless it is a whole piece of the mesh (nothing to merge it into).
    if (r.count > 1 && area[static_cast<std::size_t>(s)] < o.minSegmentArea * total * (1 - 1e-9) &&
        connectedComponentFaces(m, f).size() != size)
      return "segment " + std::to_string(s) + " is under the smallest segment";
  }
  if (std::find(seen.begin(), seen.end(), 0) != seen.end()) return "an id without faces";
  if (r.descriptors.rows() != m.numFaces() || r.descriptors.cols() != 3) return "the descriptors are not kept";
  return {};
}

// The contracts of splitSegment(m, before, s, o) = after; returns an empty string or what broke: only segment s's
// faces change, into s and new ids from before.count on; the largest piece keeps s; every piece is edge-connected and
// at least the smallest piece of the segment (unless the segment did not split).
std::string splitBroken(const Mesh& m, const ShapeSegments& before, const ShapeSegments& after, int s,
                        const SegmentSplitOptions& o) {
  if (after.segments.size() != before.segments.size()) return "one id per face";
  std::map<int, double> pieceArea;
  double area = 0.0;
  for (int f = 0; f < m.numFaces(); ++f) {
    const int was = before.segments[static_cast<std::size_t>(f)], now = after.segments[static_cast<std::size_t>(f)];
    if (was != s) {
      if (now != was) return "face " + std::to_string(f) + " of another segment changed";
      continue;
    }
    if (!(now == s || (now >= before.count && now < after.count))) return "a piece id out of range";
    pieceArea[now] += m.faceAreas()[f];
    area += m.faceAreas()[f];
  }
  if (static_cast<int>(pieceArea.size()) != after.count - before.count + 1) return "ids without faces";
  for (const auto& [id, a] : pieceArea) {
    if (pieceArea.size() > 1 && a < o.minPieceArea * area * (1 - 1e-9)) return "a piece under the smallest piece";
    if (a > pieceArea[s]) return "a piece larger than the one that kept the id";
    const int first =
        static_cast<int>(std::find(after.segments.begin(), after.segments.end(), id) - after.segments.begin());
    const auto size = static_cast<std::size_t>(std::count(after.segments.begin(), after.segments.end(), id));
    if (connectedComponentFaces(m, first, after.segments, true).size() != size)
      return "piece " + std::to_string(id) + " is not edge-connected";
  }
  return {};
}

// Calls fn(path, mesh, truth) for every bundled example shape (glasses and octopus) with its ground truth; returns how
// many there were.
template <class F>
int forEachExample(F fn) {
  int shapes = 0;
  for (const char* cls : {"glasses", "octopus"})
    for (const auto& e : std::filesystem::directory_iterator(test::examples() / cls)) {
      if (e.path().extension() != ".off") continue;
      const Mesh m = readMesh(e.path());
      fn(e.path(), m, readLabels(e.path().parent_path() / (e.path().stem().string() + "_labels.txt"), m));
      ++shapes;
    }
  return shapes;
}

}  // namespace

class TestShapeSegments : public QObject {
  Q_OBJECT
 private slots:
  void exampleShapesSplitAlongTheirParts() {
    // The bundled labelled shapes: the contracts hold, a second run gives the same segments, the steps after the
    // descriptors give them again from the kept descriptors, and the segments' majority labels agree with the truth
    // on most of the area (the ceiling of bench-segments: 94.0% on the dev half of labeledDb).
    const int shapes = forEachExample([](const std::filesystem::path& path, const Mesh& m, const Labeling& truth) {
      const ShapeSegmentOptions o;
      const ShapeSegments r = segmentShape(m, o);
      QVERIFY2(contractBroken(m, r, o).empty(), (path.string() + ": " + contractBroken(m, r, o)).c_str());
      QVERIFY2(r.count >= static_cast<int>(truth.names.size()), path.string().c_str());
      QCOMPARE(segmentShape(m, o).segments, r.segments);
      QCOMPARE(resegmentShape(m, r, o).segments, r.segments);
      const double ceiling = segmentOracleAccuracy(m, r.segments, truth.faceLabels);
      QVERIFY2(ceiling > 0.9, (path.string() + ": " + std::to_string(ceiling)).c_str());
      // A coarser setting from the same descriptors: fewer segments, and the contracts still hold.
      ShapeSegmentOptions coarse = o;
      coarse.bandwidth = 0.12;
      coarse.minSegmentArea = 0.1;
      const ShapeSegments c = resegmentShape(m, r, coarse);
      QCOMPARE(c.segments, segmentShape(m, coarse).segments);
      QVERIFY2(contractBroken(m, c, coarse).empty(), contractBroken(m, c, coarse).c_str());
      QVERIFY(c.count < r.count && c.count <= 10);
    });
    QCOMPARE(shapes, 8);
  }

  void theMostSegmentsAndSeparatePieces() {
    const Mesh m = readMesh(test::examples() / "octopus" / "124.off");
    ShapeSegmentOptions one;
    one.maxSegments = 1;
    const ShapeSegments r = segmentShape(m, one);
    QCOMPARE(r.count, 1);  // a connected shape merged into a single segment
    QVERIFY(contractBroken(m, r, one).empty());
    // Two spheres apart: no segment has faces of both.
    Mesh a = test::icosphere(3, 1.0), b = test::icosphere(3, 0.5, {4.0, 0.0, 0.0});
    const Mesh two = test::joinedMeshes(a, b, "two spheres");
    const ShapeSegments s = segmentShape(two, {});
    QVERIFY2(contractBroken(two, s, {}).empty(), contractBroken(two, s, {}).c_str());  // the small one: 20%
    std::set<int> first, second;
    for (int f = 0; f < two.numFaces(); ++f) (f < a.numFaces() ? first : second).insert(s.segments[f]);
    for (int id : first) QVERIFY(!second.count(id));
  }

  void cgalMeshesWithDefects() {
    PARTSCOPE_REQUIRE_CGAL_MESHES();
    // Holes, several pieces, degenerate and duplicate faces: the contracts hold or the mesh is refused by name.
    int segmented = 0, refused = 0, splits = 0;
    const int seen = test::forEachReadableMesh(test::cgalMeshes(), 20000, [&](const std::string& name, const Mesh& m) {
      ShapeSegmentOptions o;
      o.descriptors.sdf.raysPerFace = 8;  // the contracts do not need the default 30 rays
      ShapeSegments r;
      try {
        r = segmentShape(m, o);
      } catch (const InvalidInput& e) {
        ++refused;
        QVERIFY2(std::string(e.what()).find("segments") != std::string::npos || !(m.faceAreas().sum() > 0),
                 (name + ": " + e.what()).c_str());
        return;
      }
      const std::string broken = contractBroken(m, r, o);
      if (!broken.empty()) QFAIL((name + ": " + broken).c_str());
      // The largest segment split: the split's contracts hold on these meshes too.
      std::vector<double> area(static_cast<std::size_t>(r.count), 0.0);
      for (int f = 0; f < m.numFaces(); ++f) area[static_cast<std::size_t>(r.segments[f])] += m.faceAreas()[f];
      const int largest = static_cast<int>(std::max_element(area.begin(), area.end()) - area.begin());
      const ShapeSegments split = splitSegment(m, r, largest);
      const std::string splitProblem = splitBroken(m, r, split, largest, {});
      if (!splitProblem.empty()) QFAIL((name + ": split: " + splitProblem).c_str());
      splits += split.count > r.count;
      ++segmented;
    });
    QVERIFY(seen >= 100);
    QVERIFY2(segmented >= seen - 5, (std::to_string(segmented) + " of " + std::to_string(seen)).c_str());
    qInfo("%d CGAL meshes segmented, %d refused; the largest segment split in %d", segmented, refused, splits);
    QVERIFY(splits >= segmented / 2);
  }

  void everyMeshOfAFolder() {
    // Two example meshes, one that does not read, and two files of one stem: the two are written (equal to
    // segmentShape, as labels named segment 1, ...), the others skipped with the reason; the folder itself as the
    // output is refused before anything is written.
    QTemporaryDir tmp;
    const std::filesystem::path in = std::filesystem::path(tmp.path().toStdString()) / "in",
                                out = std::filesystem::path(tmp.path().toStdString()) / "out";
    std::filesystem::create_directories(in);
    for (const char* name : {"46.off", "47.off"})
      std::filesystem::copy_file(test::examples() / "glasses" / name, in / name);
    { std::ofstream(in / "broken.off") << "OFF\n3 1 0\n0 0 0\n"; }
    std::filesystem::copy_file(test::examples() / "glasses" / "52.off", in / "twin.off");
    std::filesystem::copy_file(test::examples() / "glasses" / "52.off", in / "twin.obj");
    QVERIFY_THROWS_EXCEPTION(InvalidInput, segmentFolder(in, in, {}));
    const FolderSegmentsReport r = segmentFolder(in, out, {});
    QCOMPARE(static_cast<int>(r.written.size()), 2);
    for (const auto& w : r.written) {
      const Mesh m = readMesh(in / (w.name + ".off"));
      const ShapeSegments expected = segmentShape(m);
      const Labeling written = readLabels(w.out, m);
      QCOMPARE(written.faceLabels, expected.segments);
      QCOMPARE(w.segments, expected.count);
      QCOMPARE(written.names.back(), "segment " + std::to_string(expected.count));
    }
    QCOMPARE(static_cast<int>(r.skipped.size()), 3);  // broken.off, twin.obj, twin.off
    QCOMPARE(r.skipped[0].first, std::string("broken.off"));
    for (const auto& [name, why] : r.skipped) QVERIFY2(!why.empty(), name.c_str());
    QVERIFY(!std::filesystem::exists(out / "broken.json") && !std::filesystem::exists(out / "twin.json"));
    // Nothing to write: no output folder.
    const std::filesystem::path none = std::filesystem::path(tmp.path().toStdString()) / "none";
    std::filesystem::remove(in / "46.off");
    std::filesystem::remove(in / "47.off");
    QCOMPARE(static_cast<int>(segmentFolder(in, none, {}).written.size()), 0);
    QVERIFY(!std::filesystem::exists(none));
  }

  void splittingOneSegment() {
    // Analytic: a 20 x 20 grid in three segments (columns 0-4, 5-14, 15-19) whose first descriptor steps from 0 to 1
    // at column 8. The middle segment splits there: its larger piece (columns 8-14) keeps id 1, the other (5-7) is
    // new segment 3; the uniform segments do not split, and nothing else moves.
    const int n = 20;
    const Mesh grid = test::planeGrid(n);
    ShapeSegments three;
    three.segments = test::gridColumnLabels(n, [](int i) { return i < 5 ? 0 : i < 15 ? 1 : 2; });
    three.count = 3;
    three.descriptors = Eigen::MatrixXd::Constant(grid.numFaces(), 3, 0.5);
    const std::vector<int> column = test::gridColumnLabels(n, [](int i) { return i; });
    for (int f = 0; f < grid.numFaces(); ++f) three.descriptors(f, 0) = column[static_cast<std::size_t>(f)] < 8 ? 0 : 1;
    const ShapeSegments split = splitSegment(grid, three, 1);
    QCOMPARE(split.count, 4);
    QCOMPARE(split.segments, test::gridColumnLabels(n, [](int i) { return i < 5 ? 0 : i < 8 ? 3 : i < 15 ? 1 : 2; }));
    QCOMPARE(split.descriptors, three.descriptors);
    for (int uniform : {0, 2}) {
      const ShapeSegments same = splitSegment(grid, three, uniform);
      QCOMPARE(same.count, 3);
      QCOMPARE(same.segments, three.segments);
    }
    // The bundled shapes at a coarse setting: every segment whose majority label covers under 95% of it is split.
    // Each split keeps the contracts (only that segment's faces change, the largest piece keeps its id, new ids
    // follow the count, every piece edge-connected and at least the smallest piece), is deterministic, and over the
    // eight shapes the segments' majority labels fit the truth better than before.
    double before = 0.0, after = 0.0;
    int splits = 0;
    const int shapes = forEachExample([&](const std::filesystem::path&, const Mesh& m, const Labeling& truth) {
      ShapeSegmentOptions coarse;
      coarse.bandwidth = 0.12;
      coarse.minSegmentArea = 0.1;
      ShapeSegments r = segmentShape(m, coarse);
      before += segmentOracleAccuracy(m, r.segments, truth.faceLabels);
      for (int s = 0, count = r.count; s < count; ++s) {
        std::map<int, double> byLabel;
        double area = 0.0;
        for (int f = 0; f < m.numFaces(); ++f)
          if (r.segments[static_cast<std::size_t>(f)] == s) {
            byLabel[truth.faceLabels[static_cast<std::size_t>(f)]] += m.faceAreas()[f];
            area += m.faceAreas()[f];
          }
        double majority = 0.0;
        for (const auto& [label, a] : byLabel) majority = std::max(majority, a);
        if (majority >= 0.95 * area) continue;
        const SegmentSplitOptions o;
        const ShapeSegments next = splitSegment(m, r, s, o);
        QCOMPARE(splitSegment(m, r, s, o).segments, next.segments);
        QVERIFY2(splitBroken(m, r, next, s, o).empty(), splitBroken(m, r, next, s, o).c_str());
        if (next.count > r.count) ++splits;
        r = next;
      }
      after += segmentOracleAccuracy(m, r.segments, truth.faceLabels);
    });
    QCOMPARE(shapes, 8);
    qInfo("%d splits: majority labels %.2f%% -> %.2f%% right over the 8 example shapes", splits, 100 * before / 8,
          100 * after / 8);
    QVERIFY(splits >= 3);
    QVERIFY(after > before + 0.01 * 8);
  }

  void segmentsLikeEachOther() {
    // Analytic: a 16 x 16 grid in four column bands of equal shape and area, bands 0 and 2 with every descriptor 0.2,
    // bands 1 and 3 with 0.8. Equal descriptors give eq. 4.3 = 0; the two kinds differ by an EMD of 9/16 (bins 3 and
    // 12 of 16) in each descriptor, eq. 4.3 = sqrt(3) x 9/16 = 0.974.
    const int n = 16;
    const Mesh grid = test::planeGrid(n);
    ShapeSegments bands;
    bands.segments = test::gridColumnLabels(n, [](int i) { return i / 4; });
    bands.count = 4;
    bands.descriptors.resize(grid.numFaces(), 3);
    for (int f = 0; f < grid.numFaces(); ++f)
      bands.descriptors.row(f).setConstant(bands.segments[static_cast<std::size_t>(f)] % 2 == 0 ? 0.2 : 0.8);
    SimilarSegmentOptions o;
    o.maxDissimilarity = 0.0;
    QCOMPARE(similarSegments(grid, bands, o), (std::vector<std::vector<int>>{{2}, {3}, {0}, {1}}));
    o.maxDissimilarity = 0.97;
    QCOMPARE(similarSegments(grid, bands, o), (std::vector<std::vector<int>>{{2}, {3}, {0}, {1}}));
    o.maxDissimilarity = 0.98;
    QCOMPARE(similarSegments(grid, bands, o),
             (std::vector<std::vector<int>>{{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}}));
    // A band of half the width is not like the others of its kind at 0.1: its share of the area differs by 1/8 and
    // its linear/planar/spherical triple too.
    ShapeSegments uneven = bands;
    uneven.segments = test::gridColumnLabels(n, [](int i) { return i < 2 ? 0 : i < 6 ? 1 : i < 10 ? 2 : 3; });
    for (int f = 0; f < grid.numFaces(); ++f)
      uneven.descriptors.row(f).setConstant(uneven.segments[static_cast<std::size_t>(f)] % 2 == 0 ? 0.2 : 0.8);
    o.maxDissimilarity = 0.1;
    QCOMPARE(similarSegments(grid, uneven, o)[0], std::vector<int>{});
    // The bundled shapes: symmetric lists without the segment itself, deterministic; some segments have likes.
    int withLikes = 0, segments = 0;
    forEachExample([&](const std::filesystem::path&, const Mesh& m, const Labeling&) {
      const ShapeSegments r = segmentShape(m);
      const std::vector<std::vector<int>> like = similarSegments(m, r);
      QCOMPARE(static_cast<int>(like.size()), r.count);
      QCOMPARE(similarSegments(m, r), like);
      for (int a = 0; a < r.count; ++a) {
        const std::vector<int>& v = like[static_cast<std::size_t>(a)];
        QVERIFY(std::is_sorted(v.begin(), v.end()));
        QVERIFY(std::find(v.begin(), v.end(), a) == v.end());
        for (int b : v) {
          const std::vector<int>& back = like[static_cast<std::size_t>(b)];
          QVERIFY(std::find(back.begin(), back.end(), a) != back.end());
        }
        withLikes += v.empty() ? 0 : 1;
        ++segments;
      }
    });
    qInfo("%d of %d segments of the 8 example shapes have segments like them", withLikes, segments);
    QVERIFY(withLikes > 0);
    // Bad input.
    o.maxDissimilarity = -1.0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, similarSegments(grid, bands, o));
    o.maxDissimilarity = 0.1;
    o.bins = 0;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, similarSegments(grid, bands, o));
    ShapeSegments wrong = bands;
    wrong.descriptors = Eigen::MatrixXd::Zero(3, 3);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, similarSegments(grid, wrong, {}));
    wrong = bands;
    wrong.count = 2;  // ids 2 and 3 out of range
    QVERIFY_THROWS_EXCEPTION(InvalidInput, similarSegments(grid, wrong, {}));
  }

  void badInputAndCancelling() {
    const Mesh cube = test::unitCube();
    auto refuses = [&](const Mesh& m, const ShapeSegmentOptions& o) {
      try {
        segmentShape(m, o);
      } catch (const InvalidInput&) {
        return true;
      }
      return false;
    };
    QVERIFY(refuses(Mesh(), {}));
    Mesh::Vertices flat = Mesh::Vertices::Zero(cube.numVertices(), 3);  // every face degenerate: no area
    QVERIFY(refuses(Mesh(flat, cube.faces(), {}, "collapsed"), {}));
    for (double bw : {0.0, -0.1, 1.5}) {
      ShapeSegmentOptions o;
      o.bandwidth = bw;
      QVERIFY(refuses(cube, o));
    }
    for (double a : {-0.01, 1.0}) {
      ShapeSegmentOptions o;
      o.minSegmentArea = a;
      QVERIFY(refuses(cube, o));
    }
    ShapeSegmentOptions o;
    o.maxSegments = 0;
    QVERIFY(refuses(cube, o));
    o = {};
    o.affinity = 0.0;
    QVERIFY(refuses(cube, o));
    o = {};
    o.diffusionTime = -1;
    QVERIFY(refuses(cube, o));
    ShapeSegments wrong;
    wrong.descriptors = Eigen::MatrixXd::Zero(3, 3);  // not one row per face of the cube
    QVERIFY_THROWS_EXCEPTION(InvalidInput, resegmentShape(cube, wrong, {}));
    // Splitting: a segment that does not exist, segments or descriptors of another mesh, options out of range.
    const ShapeSegments cubeSegments = segmentShape(cube, {});
    for (int s : {-1, cubeSegments.count}) QVERIFY_THROWS_EXCEPTION(InvalidInput, splitSegment(cube, cubeSegments, s));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, splitSegment(cube, wrong, 0));
    ShapeSegments shortIds = cubeSegments;
    shortIds.segments.pop_back();
    QVERIFY_THROWS_EXCEPTION(InvalidInput, splitSegment(cube, shortIds, 0));
    for (int k = 0; k < 5; ++k) {
      SegmentSplitOptions bad;
      if (k == 0) bad.bandwidth = 0.0;
      if (k == 1) bad.minPieceArea = 1.0;
      if (k == 2) bad.maxPieces = 0;
      if (k == 3) bad.diffusionTime = -1;
      if (k == 4) bad.affinity = -1.0;
      QVERIFY_THROWS_EXCEPTION(InvalidInput, splitSegment(cube, cubeSegments, 0, bad));
    }
    auto token = std::make_shared<CancelToken>();
    token->cancel();
    const RunControl cancelled([](double, std::string_view) {}, token);
    QVERIFY_THROWS_EXCEPTION(Cancelled, segmentShape(test::icosphere(3), {}, cancelled));
    QVERIFY_THROWS_EXCEPTION(Cancelled, splitSegment(cube, cubeSegments, 0, {}, cancelled));
  }
};

QTEST_GUILESS_MAIN(TestShapeSegments)
#include "test_shape_segments.moc"
