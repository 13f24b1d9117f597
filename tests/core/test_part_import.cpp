// Tests of core/mesh/part_import: part meshes merged in order with a label each (faces in the files' order, the
// weld of vertices at the same position), PartNet's part tree at each depth, and the folder import with its
// errors, on small hand-written PartNet folders whose answers are known by construction.
#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/part_import.h"
#include "mesh/shape_set.h"
#include "util/errors.h"

using namespace partscope;
namespace fs = std::filesystem;

namespace {

void writeText(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// A unit square [x, x+1] x [0, 1] as one quad (quad = true: 2 triangles of one polygon) or two triangles.
std::string square(int x, bool quad) {
  const std::string a = std::to_string(x), b = std::to_string(x + 1);
  std::string s = "v " + a + " 0 0\nv " + b + " 0 0\nv " + b + " 1 0\nv " + a + " 1 0\n";
  return s + (quad ? "f 1 2 3 4\n" : "f 1 2 3\nf 1 3 4\n");
}

// A chair-like PartNet folder: back = square 0 (a quad); base/leg = square 1; base/bar = square 2; plus a piece
// no part lists. Squares 0-1 and 1-2 share an edge (two vertices each), so the weld removes 4 vertices.
fs::path writeChair(const fs::path& dir, const std::string& tree = {}) {
  writeText(dir / "objs" / "original-1.obj", square(0, true));
  writeText(dir / "objs" / "new-2.obj", square(1, false));
  writeText(dir / "objs" / "new-3.obj", square(2, false));
  writeText(dir / "objs" / "unused-9.obj", square(7, false));
  writeText(dir / "result_after_merging.json", tree.empty()
                                                   ? R"([{"text": "Chair", "name": "chair", "id": 0, "children": [
                 {"text": "Chair Back", "name": "chair_back", "id": 1, "objs": ["original-1"]},
                 {"text": "Chair Base", "name": "chair_base", "id": 2, "children": [
                   {"name": "leg", "id": 3, "objs": ["new-2"]},
                   {"name": "bar", "id": 4, "objs": ["new-3"]}]}]}])"
                                                   : tree);
  writeText(dir / "meta.json", R"({"model_cat": "Chair", "anno_id": "x"})");
  return dir;
}

// Runs f and checks it throws E whose message holds every one of `parts`.
template <typename E>
bool throwsWith(const std::function<void()>& f, const std::vector<std::string>& parts, std::string* got) {
  try {
    f();
  } catch (const E& e) {
    *got = e.what();
    for (const std::string& p : parts)
      if (got->find(p) == std::string::npos) return false;
    return true;
  } catch (const std::exception& e) {
    *got = std::string("another error: ") + e.what();
    return false;
  }
  *got = "no error";
  return false;
}

}  // namespace

class TestPartImport : public QObject {
  Q_OBJECT
  QTemporaryDir m_tmp;
  fs::path dir(const char* name) const { return fs::path(m_tmp.path().toStdString()) / name; }

 private slots:
  void partsFollowEachOtherWithTheirLabels() {
    const fs::path a = dir("merge") / "a.obj", b = dir("merge") / "b.obj", c = dir("merge") / "c.obj";
    writeText(a, square(0, true));
    writeText(b, square(1, false));
    writeText(c, square(5, false));  // touches nothing
    const MergedParts m = mergePartMeshes({{a, "back"}, {b, "seat"}, {c, "back"}}, "m");
    QCOMPARE(m.mesh.numFaces(), 6);
    QCOMPARE(m.mesh.name(), std::string("m"));
    QCOMPARE(m.labels.names, (std::vector<std::string>{"back", "seat"}));
    QCOMPARE(m.labels.faceLabels, (std::vector<int>{0, 0, 1, 1, 0, 0}));
    QCOMPARE(m.firstFace, (std::vector<int>{0, 2, 4}));
    QCOMPARE(m.weldedVertices, 2);  // b's two corners on x = 1
    QCOMPARE(m.mesh.numVertices(), 12 - 2);
    QCOMPARE(m.mesh.numComponents(), 2);  // a and b joined, c alone
    // The quad of a stays one polygon of the merged mesh; b's triangles are polygons of their own.
    QCOMPARE(m.mesh.faceToPolygon(), (std::vector<int>{0, 0, 1, 2, 3, 4}));
    // Faces keep their corners: face 2 is b's first triangle (1,0) (2,0) (2,1).
    QCOMPARE(m.mesh.vertex(m.mesh.faces()(2, 1)), Eigen::Vector3d(2, 0, 0));
    QCOMPARE(m.mesh.totalArea(), 3.0);
    const MergedParts apart = mergePartMeshes({{a, "back"}, {b, "seat"}}, "m", PartMergeOptions{false});
    QCOMPARE(apart.weldedVertices, 0);
    QCOMPARE(apart.mesh.numVertices(), 8);
    QCOMPARE(apart.mesh.numComponents(), 2);
    std::string got;
    QVERIFY2(throwsWith<IoError>(
                 [&] {
                   mergePartMeshes({{a, "x"}, {dir("merge") / "none.obj", "y"}}, "m");
                 },
                 {"none.obj"}, &got),
             got.c_str());
    QVERIFY2(throwsWith<InvalidInput>([&] { mergePartMeshes({}, "m"); }, {"m", "no part"}, &got), got.c_str());
  }

  void theTreeAtEachDepth() {
    const fs::path chair = writeChair(dir("chair"));
    const PartNetNode root = parsePartNetHierarchy(R"([{"name": "chair", "id": 0, "text": "Chair", "children": [
          {"name": "back", "objs": ["p1"]},
          {"name": "base", "children": [{"name": "leg", "objs": ["p2", "p3"]}, {"name": "bar", "objs": ["p4"]}]}]}])",
                                                   "t.json");
    QCOMPARE(root.name, std::string("chair"));
    QCOMPARE(root.text, std::string("Chair"));
    QCOMPARE(root.id, 0LL);
    QCOMPARE(root.children.size(), std::size_t(2));
    auto labels = [&](int level) {
      std::vector<std::string> out;
      for (const PartFile& p : partNetPartFiles(root, "objs", level))
        out.push_back(p.path.filename().string() + "=" + p.label);
      return out;
    };
    QCOMPARE(labels(1), (std::vector<std::string>{"p1.obj=back", "p2.obj=base", "p3.obj=base", "p4.obj=base"}));
    const std::vector<std::string> finest{"p1.obj=back", "p2.obj=base/leg", "p3.obj=base/leg", "p4.obj=base/bar"};
    QCOMPARE(labels(2), finest);
    QCOMPARE(labels(3), finest);  // deeper than the tree: the leaves' paths
    QCOMPARE(labels(0), finest);
    // A root without children is one part.
    QCOMPARE(partNetPartFiles(parsePartNetHierarchy(R"([{"name": "cup", "objs": ["a"]}])", "t"), "o", 1)[0].label,
             std::string("cup"));
    // Instances: each part node at the depth is a label of its own, numbered as split-label numbers pieces.
    const PartNetNode two = parsePartNetHierarchy(R"([{"name": "chair", "children": [{"name": "back", "objs": ["p1"]},
        {"name": "base", "children": [{"name": "leg", "objs": ["p2"]}, {"name": "leg", "objs": ["p3"]},
                                      {"name": "bar", "objs": ["p4"]}]},
        {"name": "base", "children": [{"name": "leg", "objs": ["p5"]}]}]}])",
                                                  "t.json");
    auto instances = [&](int level, bool each) {
      std::vector<std::string> out;
      for (const PartFile& p : partNetPartFiles(two, "objs", level, each)) out.push_back(p.label);
      return out;
    };
    QCOMPARE(instances(0, true),
             (std::vector<std::string>{"back", "base/leg", "base/leg 2", "base/bar", "base/leg 3"}));
    QCOMPARE(instances(1, true), (std::vector<std::string>{"back", "base", "base", "base", "base 2"}));
    QCOMPARE(instances(1, false), (std::vector<std::string>{"back", "base", "base", "base", "base"}));
    QCOMPARE(instances(0, false), (std::vector<std::string>{"back", "base/leg", "base/leg", "base/bar", "base/leg"}));
    std::string got;
    QVERIFY2(throwsWith<InvalidInput>([&] { partNetPartFiles(root, "objs", -1); }, {"level", "-1"}, &got), got.c_str());
    const PartNetNode twice = parsePartNetHierarchy(
        R"([{"name": "r", "children": [{"name": "a", "objs": ["p"]}, {"name": "b", "objs": ["p"]}]}])", "t");
    QVERIFY2(throwsWith<InvalidInput>([&] { partNetPartFiles(twice, "o", 0); }, {"p", "'r/a'", "'r/b'"}, &got),
             got.c_str());
    (void)chair;
  }

  void badTreesAreNamed() {
    std::string got;
    const std::vector<std::pair<std::string, std::string>> cases{
        {"not json", "not JSON"},
        {"[]", "first entry is the root"},
        {"{\"a\": 1}", "first entry is the root"},
        {R"([{"id": 3}])", "the root (id 3) has no \"name\""},
        {R"([{"name": "r", "objs": "p"}])", "\"objs\" of part 'r' is not a list"},
        {R"([{"name": "r", "objs": [1]}])", "other than a file name"},
        {R"([{"name": "r", "children": {}}])", "\"children\" of part 'r' is not a list"},
        {R"([{"name": "r", "children": [{"text": "x"}]}])", "child 0 of part 'r' has no \"name\""},
        {R"([{"name": "r", "children": [7]}])", "child 0 of part 'r' is not an object"},
        {R"([{"name": "r", "children": [{"name": "a/b"}]}])", "the name 'a/b' of child 0 of part 'r' holds a '/'"},
    };
    for (const auto& [json, what] : cases)
      QVERIFY2(throwsWith<InvalidInput>([&] { parsePartNetHierarchy(json, "tree.json"); }, {"tree.json", what}, &got),
               (json + " -> " + got).c_str());
    std::string deep = R"({"name": "n"})";
    for (int i = 0; i < 300; ++i) deep = R"({"name": "n", "children": [)" + deep + "]}";
    QVERIFY2(throwsWith<InvalidInput>([&] { parsePartNetHierarchy("[" + deep + "]", "deep.json"); },
                                      {"deep.json", "deeper than 200"}, &got),
             got.c_str());
  }

  void oneShapeFolder() {
    const fs::path chair = writeChair(dir("1001"));
    QVERIFY(isPartNetShapeFolder(chair));
    QVERIFY(!isPartNetShapeFolder(chair / "objs"));
    QCOMPARE(partNetCategory(chair), std::string("Chair"));
    const PartNetShape s = importPartNetShape(chair);
    QCOMPARE(s.category, std::string("Chair"));
    QCOMPARE(s.hierarchyFile.filename().string(), std::string("result_after_merging.json"));
    QCOMPARE(s.unusedObjs, (std::vector<std::string>{"unused-9.obj"}));
    QCOMPARE(s.parts.mesh.name(), std::string("1001"));
    QCOMPARE(s.parts.mesh.numFaces(), 6);
    QCOMPARE(s.parts.weldedVertices, 4);
    QCOMPARE(s.parts.mesh.numComponents(), 1);
    QCOMPARE(s.parts.labels.names, (std::vector<std::string>{"chair_back", "chair_base"}));
    QCOMPARE(s.parts.labels.faceLabels, (std::vector<int>{0, 0, 1, 1, 1, 1}));
    PartNetOptions fine;
    fine.level = 0;
    QCOMPARE(importPartNetShape(chair, fine).parts.labels.names,
             (std::vector<std::string>{"chair_back", "chair_base/leg", "chair_base/bar"}));
    // result.json is read when there is no merged tree, or when asked for.
    writeText(chair / "result.json", R"([{"name": "chair", "children": [{"name": "all", "objs": ["new-2"]}]}])");
    PartNetOptions raw;
    raw.hierarchy = chair / "result.json";
    const PartNetShape r = importPartNetShape(chair, raw);
    QCOMPARE(r.parts.labels.names, (std::vector<std::string>{"all"}));
    QCOMPARE(r.unusedObjs.size(), std::size_t(3));
    fs::remove(chair / "result_after_merging.json");
    QCOMPARE(importPartNetShape(chair).hierarchyFile.filename().string(), std::string("result.json"));
    // Errors name the file.
    std::string got;
    QVERIFY2(throwsWith<IoError>([&] { importPartNetShape(chair / "objs"); }, {"objs", "no PartNet part tree"}, &got),
             got.c_str());
    writeText(chair / "result.json", R"([{"name": "chair", "children": [{"name": "a", "objs": ["gone"]}]}])");
    QVERIFY2(
        throwsWith<IoError>([&] { importPartNetShape(chair); }, {"gone.obj", "missing", "'a'", "result.json"}, &got),
        got.c_str());
    writeText(chair / "result.json", R"([{"name": "chair", "children": [{"name": "a"}]}])");
    QVERIFY2(
        throwsWith<InvalidInput>([&] { importPartNetShape(chair); }, {"result.json", "no part lists a piece"}, &got),
        got.c_str());
    writeText(chair / "objs" / "new-2.obj", "v 0 0 0\nf 1 2 3\n");
    writeText(chair / "result.json", R"([{"name": "chair", "children": [{"name": "a", "objs": ["new-2"]}]}])");
    QVERIFY2(throwsWith<IoError>([&] { importPartNetShape(chair); }, {"new-2.obj"}, &got), got.c_str());
  }

  void aWholeDataFolder() {
    const fs::path data = dir("data");
    writeChair(data / "1001");
    writeChair(data / "1002");
    writeText(data / "1002" / "meta.json", R"({"model_cat": "Table"})");
    writeText(data / "1003" / "result.json", R"([{"name": "x", "children": [{"name": "y", "objs": ["gone"]}]}])");
    fs::create_directories(data / "not_a_shape");
    const fs::path out = dir("imported");
    const PartNetFolderReport all = importPartNetFolder(data, out, ".ply", "");
    QCOMPARE(all.written.size(), std::size_t(2));
    QCOMPARE(all.written[0].name, std::string("1001"));
    QCOMPARE(all.written[0].faces, 6);
    QCOMPARE(all.written[0].unusedObjs, std::size_t(1));
    QCOMPARE(all.skipped.size(), std::size_t(1));
    QCOMPARE(all.skipped[0].first, std::string("1003"));
    QVERIFY2(all.skipped[0].second.find("gone.obj") != std::string::npos, all.skipped[0].second.c_str());
    QCOMPARE(all.otherCategory, 0);
    // The output is a labelled folder: every shape with its label file found by name.
    ShapeSet set = loadShapeSet(out);
    QCOMPARE(set.shapes.size(), std::size_t(2));
    for (const ShapeEntry& e : set.shapes) {
      QVERIFY2(e.loaded && e.labels, e.name.c_str());
      QCOMPARE(e.labels->names, (std::vector<std::string>{"chair_back", "chair_base"}));
      QCOMPARE(e.mesh.numFaces(), 6);
    }
    const PartNetFolderReport chairs = importPartNetFolder(data, dir("chairs"), ".off", "CHAIR");
    QCOMPARE(chairs.written.size(), std::size_t(1));
    QCOMPARE(chairs.otherCategory, 2);  // the table, and 1003 without meta.json
    QVERIFY(fs::exists(dir("chairs") / "1001.off") && fs::exists(dir("chairs") / "1001.json"));
    // Nothing to import: no folder is made.
    const PartNetFolderReport none = importPartNetFolder(data, dir("lamps"), ".ply", "Lamp");
    QVERIFY(none.written.empty());
    QVERIFY(!fs::exists(dir("lamps")));
    std::string got;
    QVERIFY2(throwsWith<InvalidInput>([&] { importPartNetFolder(data, data, ".ply", ""); }, {"PartNet folder"}, &got),
             got.c_str());
    QVERIFY2(throwsWith<InvalidInput>([&] { importPartNetFolder(data, out, ".stl", ""); }, {".stl"}, &got),
             got.c_str());
    QVERIFY2(throwsWith<IoError>([&] { importPartNetFolder(data / "nothing", out, ".ply", ""); }, {"nothing"}, &got),
             got.c_str());
  }

  void initTestCase() { QVERIFY(m_tmp.isValid()); }
};

QTEST_APPLESS_MAIN(TestPartImport)
#include "test_part_import.moc"
