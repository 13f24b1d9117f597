// Label formats (.seg, _labels.txt, JSON), polygon-to-triangle mapping, statistics, ShapeSet,
// export.
#include <QtTest>
#include <filesystem>
#include <fstream>

#include "mesh/export.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/shape_set.h"
#include "test_meshes.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/errors.h"

using namespace partscope;
namespace fs = std::filesystem;

namespace {
Labeling cubeLabels() {
  Labeling l = Labeling::unlabelled(12);
  const int bottom = l.labelId("bottom"), side = l.labelId("side part");
  for (int f = 0; f < 12; ++f)
    l.faceLabels[static_cast<std::size_t>(f)] = f < 2 ? bottom : (f < 4 ? kUnlabelled : side);
  return l;
}
void writeFile(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }
}  // namespace

class TestLabels : public QObject {
  Q_OBJECT
  QTemporaryDir m_dir;
  fs::path tmp(const std::string& name) const { return fs::path(m_dir.path().toStdString()) / name; }

 private slots:
  void roundTripEveryFormat_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("seg") << "cube.seg";
    QTest::newRow("json") << "cube.json";
    QTest::newRow("txt") << "cube_labels.txt";
    QTest::newRow("ply") << "cube_labels.ply";
  }
  void roundTripEveryFormat() {
    QFETCH(QString, file);
    const Mesh cube = test::unitCube();
    const Labeling l = cubeLabels();
    const fs::path p = tmp(file.toStdString());
    writeLabels(p, cube, l);
    const Labeling back = readLabels(p, cube);
    QCOMPARE(back.faceLabels.size(), l.faceLabels.size());
    // .seg and .ply carry ids only, .txt and .json carry names: compare by name where known.
    for (std::size_t f = 0; f < l.faceLabels.size(); ++f) {
      if (l.faceLabels[f] < 0) {
        QCOMPARE(back.faceLabels[f], kUnlabelled);
        continue;
      }
      if (file.endsWith(".json") || file.endsWith(".txt"))
        QCOMPARE(back.names[static_cast<std::size_t>(back.faceLabels[f])],
                 l.names[static_cast<std::size_t>(l.faceLabels[f])]);
      else
        QCOMPARE(back.faceLabels[f], l.faceLabels[f]);
    }
    if (file.endsWith(".json")) {
      QCOMPARE(back.colours, l.colours);
      // Byte-identical when written again.
      QCOMPARE(labelsToJson(back, cube), readFileToString(p));
    }
  }

  void labelsTxtFormat() {
    const Mesh cube = test::unitCube();
    const fs::path p = tmp("t_labels.txt");
    writeFile(p, "top\n1 2 3\n\nsides\n4 5\n");
    const Labeling l = readLabels(p, cube);
    QCOMPARE(l.numLabels(), 2);
    QCOMPARE(l.names[0], std::string("top"));
    QCOMPARE(l.faceLabels[0], 0);
    QCOMPARE(l.faceLabels[3], 1);
    QCOMPARE(l.faceLabels[5], kUnlabelled);  // unlisted = unlabelled
    // A name may come back later in the file (PSB files list a part in several blocks): one label.
    writeFile(p, "top\n1 2\nsides\n4\ntop\n3\n");
    const Labeling again = readLabels(p, cube);
    QCOMPARE(again.numLabels(), 2);
    QCOMPARE(again.faceLabels[0], 0);
    QCOMPARE(again.faceLabels[2], 0);
    QCOMPARE(again.faceLabels[3], 1);
  }

  void polygonLabelsFollowTriangulation() {
    PolygonSoup s;
    for (int i = 0; i < 4; ++i) s.addVertex(i & 1, i >> 1, 0);
    s.addVertex(2, 0, 0);
    s.polygonIndices = {0, 1, 3, 2};
    s.closePolygon();
    for (std::uint32_t i : {1u, 4u, 3u}) s.polygonIndices.push_back(i);
    s.closePolygon();
    const Mesh m = Mesh::fromPolygons(s);
    QCOMPARE(m.numFaces(), 3);
    const fs::path p = tmp("poly.seg");
    writeFile(p, "5\n7\n");  // one label per file polygon
    const Labeling l = readLabels(p, m);
    QCOMPARE(l.faceLabels, (std::vector<int>{5, 5, 7}));
  }

  void malformedLabelFiles_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("content");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("seg too few") << "a.seg"
                                 << "0\n1\n"
                                 << "labels but the mesh has";
    QTest::newRow("seg too many") << "b.seg" << QString("0\n").repeated(20) << "more labels";
    QTest::newRow("seg not a number") << "c.seg" << QString("0\n").repeated(5) + "x\n"
                                      << "expected an integer";
    QTest::newRow("seg huge id") << "d.seg" << QString("0\n").repeated(11) + "99999999999\n"
                                 << "out of range";
    QTest::newRow("txt id out of range") << "e_labels.txt"
                                         << "a\n1 13\n"
                                         << "out of range";
    QTest::newRow("txt id zero") << "f_labels.txt"
                                 << "a\n0\n"
                                 << "out of range";
    QTest::newRow("txt face twice") << "g_labels.txt"
                                    << "a\n1 2\nb\n2\n"
                                    << "listed under both";
    QTest::newRow("txt ids first") << "h_labels.txt"
                                   << "1 2\n"
                                   << "before the first label";
    QTest::newRow("json syntax") << "i.json"
                                 << "{\"format\": "
                                 << "invalid JSON";
    QTest::newRow("json number overflow") << "o.json"
                                          << "{\"format\":\"partscope-labels\",\"version\":6E6666}"
                                          << "invalid JSON";
    // Numbers that nlohmann's get<int>() would cast: a double beyond int's range (undefined behaviour;
    // found by the fuzzer), an integer that wraps to 1 or 0, a fraction that truncates.
    QTest::newRow("json version too large a double")
        << "u.json"
        << "{\"format\":\"partscope-labels\",\"version\":6.7e35,\"labels\":[],\"face_labels\":[]}"
        << "\"version\" must be a whole number";
    QTest::newRow("json version wraps")
        << "v.json"
        << "{\"format\":\"partscope-labels\",\"version\":4294967297,\"labels\":[],\"face_labels\":[]}"
        << "(found 4294967297)";
    QTest::newRow("json face label wraps")
        << "w.json"
        << "{\"format\":\"partscope-labels\",\"version\":1,\"labels\":[{\"id\":0,\"name\":\"a\"}],"
           "\"face_labels\":[0,0,0,0,0,0,0,0,0,0,0,4294967296]}"
        << "face 11 has label id 4294967296";
    QTest::newRow("json face label fraction")
        << "x.json"
        << "{\"format\":\"partscope-labels\",\"version\":1,\"labels\":[{\"id\":0,\"name\":\"a\"},{\"id\":1,"
           "\"name\":\"b\"}],\"face_labels\":[0,0,0,0,0,0,0,0,0,0,0,0.5]}"
        << "face 11 has label id 0.5";
    QTest::newRow("json label id a string")
        << "y.json"
        << "{\"format\":\"partscope-labels\",\"version\":1,\"labels\":[{\"id\":\"0\",\"name\":\"a\"}],"
           "\"face_labels\":[]}"
        << "a label \"id\" must be a whole number";
    QTest::newRow("json foreign") << "j.json"
                                  << "{\"a\": 1}"
                                  << "not a PartScope label file";
    QTest::newRow("json count") << "k.json"
                                << "{\"format\":\"partscope-labels\",\"version\":1,\"labels\":[],\"face_labels\":[-1]}"
                                << "face labels but the mesh has";
    QTest::newRow("json id")
        << "l.json"
        << "{\"format\":\"partscope-labels\",\"version\":1,\"labels\":[],\"face_labels\":[0,0,0,0,0,0,0,0,0,0,0,0]}"
        << "label id";
    QTest::newRow("json version") << "m.json"
                                  << "{\"format\":\"partscope-labels\",\"version\":9,\"labels\":[],\"face_labels\":[]}"
                                  << "newer";
    QTest::newRow("json ids out of order")
        << "q.json"
        << "{\"format\":\"partscope-labels\",\"version\":1,\"labels\":[{\"id\":1,\"name\":\"a\"}],\"face_labels\":[]}"
        << "label ids must be 0, 1, 2, ... in order; found 1";
    QTest::newRow("json bad colour") << "r.json"
                                     << "{\"format\":\"partscope-labels\",\"version\":1,\"labels\":[{\"id\":0,\"name\":"
                                        "\"a\",\"colour\":\"#12345g\"}],\"face_labels\":[]}"
                                     << "'#12345g' is not #rrggbb";
    QTest::newRow("json face labels not a list")
        << "s.json"
        << "{\"format\":\"partscope-labels\",\"version\":1,\"labels\":[],\"face_labels\":3}"
        << "\"face_labels\" must be an array";
    QTest::newRow("ply other face count")
        << "t_labels.ply"
        << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float "
           "y\nproperty float z\nelement face 1\nproperty list uchar int "
           "vertex_indices\nproperty int label\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 0\n"
        << "has 1 faces but the mesh has 12";
    QTest::newRow("unknown ext") << "n.lbl"
                                 << "0"
                                 << "unknown label format";
  }
  void malformedLabelFiles() {
    QFETCH(QString, file);
    QFETCH(QString, content);
    QFETCH(QString, mentions);
    const fs::path p = tmp(file.toStdString());
    writeFile(p, content.toStdString());
    try {
      readLabels(p, test::unitCube());
      QFAIL("no error");
    } catch (const IoError& e) {
      const QString msg = QString::fromStdString(e.what());
      QVERIFY2(msg.contains(file), qPrintable(msg));
      QVERIFY2(msg.contains(mentions), qPrintable(msg));
    }
  }

  void jsonWholeNumbersWrittenAsFloats() {
    // Some writers emit 1.0 for 1: read as the whole number it is (a fraction is refused above).
    const fs::path p = tmp("floats.json");
    writeFile(p,
              "{\"format\":\"partscope-labels\",\"version\":1.0,\"labels\":[{\"id\":0.0,\"name\":\"a\"},"
              "{\"id\":1,\"name\":\"b\"}],\"face_labels\":[1.0,0,0,0,0,0,0,0,0,0,-1.0,1]}");
    const Labeling l = readLabels(p, test::unitCube());
    QCOMPARE(l.numLabels(), 2);
    QCOMPARE(l.faceLabels[0], 1);
    QCOMPARE(l.faceLabels[1], 0);
    QCOMPARE(l.faceLabels[10], kUnlabelled);
    QCOMPARE(l.faceLabels[11], 1);
  }

  void statistics() {
    const LabelStatistics st = computeLabelStatistics(test::unitCube(), cubeLabels());
    QCOMPARE(st.labels[0].faces, 2);
    QVERIFY(std::abs(st.labels[0].area - 1.0) < 1e-12);
    QCOMPARE(st.labels[1].faces, 8);
    QCOMPARE(st.unlabelledFaces, 2);
    // The bottom (z = 0), the unlabelled top (z = 1) and the ring of four sides are one piece each;
    // given the bottom's label, the top is a second piece of it (the two share no edge).
    QCOMPARE(st.labels[0].pieces, 1);
    QCOMPARE(st.labels[1].pieces, 1);
    QCOMPARE(st.unlabelledPieces, 1);
    Labeling both = cubeLabels();
    both.faceLabels[2] = both.faceLabels[3] = 0;
    const LabelStatistics two = computeLabelStatistics(test::unitCube(), both);
    QCOMPARE(two.labels[0].pieces, 2);
    QCOMPARE(two.unlabelledPieces, 0);
  }

  void writeRejectsMismatchAndKeepsOldFile() {
    const Mesh cube = test::unitCube();
    const fs::path p = tmp("keep.json");
    writeLabels(p, cube, cubeLabels());
    const std::string before = readFileToString(p);
    Labeling bad = cubeLabels();
    bad.faceLabels.pop_back();
    QVERIFY_THROWS_EXCEPTION(InvalidInput, writeLabels(p, cube, bad));
    QCOMPARE(readFileToString(p), before);
    bad = cubeLabels();
    bad.faceLabels[0] = 7;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, writeLabels(p, cube, bad));
    QCOMPARE(readFileToString(p), before);
    // No temporary file is left behind.
    int files = 0;
    for (const auto& e : fs::directory_iterator(p.parent_path()))
      if (e.path().filename().string().find("keep.json") == 0) ++files;
    QCOMPARE(files, 1);
  }

  void atomicWriteFailureLeavesNothing() {
    const fs::path p = tmp("atomic.txt");
    writeTextFileAtomically(p, "old");
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, writeFileAtomically(p, [](std::ostream& o) {
                               o << "half";
                               throw std::runtime_error("crash mid-write");
                             }));
    QCOMPARE(readFileToString(p), std::string("old"));
    QVERIFY_THROWS_EXCEPTION(IoError, writeTextFileAtomically(tmp("missing-dir") / "x.txt", "x"));
  }

  void shapeSetReportsBrokenFiles() {
    const fs::path dir = tmp("set");
    fs::create_directories(dir);
    const Mesh cube = test::unitCube();
    writeMesh(dir / "1.off", cube);
    writeLabels(dir / "1.json", cube, cubeLabels());
    writeMesh(dir / "2.off", cube);
    Labeling other = Labeling::unlabelled(12);
    other.labelId("side part");
    other.labelId("lid");
    other.faceLabels.assign(12, 1);
    writeLabels(dir / "2_labels.txt", cube, other);
    writeFile(dir / "10.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n");  // truncated
    writeMesh(dir / "3.off", cube);
    writeFile(dir / "3.seg", "0\n");  // wrong count
    const ShapeSet set = loadShapeSet(dir);
    QCOMPARE(static_cast<int>(set.shapes.size()), 4);
    QCOMPARE(set.shapes[0].name, std::string("1"));
    QCOMPARE(set.shapes[1].name, std::string("2"));
    QCOMPARE(set.shapes[2].name, std::string("3"));
    QCOMPARE(set.shapes[3].name, std::string("10"));  // natural order
    QCOMPARE(set.numLoaded(), 2);
    QVERIFY(QString::fromStdString(set.shapes[3].error).contains("10.off"));
    QVERIFY(QString::fromStdString(set.shapes[2].error).contains("3.seg"));
    QCOMPARE(set.vocabulary, (std::vector<std::string>{"bottom", "side part", "lid"}));
    // Shape 2's "lid" is id 2 in the merged vocabulary.
    QCOMPARE(set.shapes[1].labels->faceLabels[0], 2);
    QCOMPARE(set.shapes[1].labels->numLabels(), 3);
    QCOMPARE(set.shapes[0].labels->numLabels(), 3);
    // Labels optional: the shape with the broken label file is loaded without labels, and says why.
    ShapeSetOptions keep;
    keep.badLabelsSkipShape = false;
    const ShapeSet kept = loadShapeSet(dir, keep);
    QCOMPARE(kept.numLoaded(), 3);
    QVERIFY(kept.shapes[2].loaded && !kept.shapes[2].labels);
    QVERIFY(QString::fromStdString(kept.shapes[2].labelError).contains("3.seg"));
    QVERIFY(kept.shapes[0].labelError.empty() && kept.shapes[0].labels);
    QCOMPARE(kept.vocabulary, set.vocabulary);
    // Only labelled shapes: a mesh without a label file is not read (10.off's truncation is not seen).
    ShapeSetOptions labelledOnly;
    labelledOnly.onlyLabelled = true;
    const ShapeSet only = loadShapeSet(dir, labelledOnly);
    QCOMPARE(only.numLoaded(), 2);
    QCOMPARE(only.shapes[3].error, std::string("no label file found next to it"));
    QVERIFY(QString::fromStdString(only.shapes[2].error).contains("3.seg"));
    QCOMPARE(only.vocabulary, set.vocabulary);
  }

  void renameLabelsRenamesAndMerges() {
    Labeling l = Labeling::unlabelled(6);
    l.labelId("part0");
    l.labelId("part1");
    l.labelId("part2");
    l.colours[2] = {9, 9, 9};
    l.faceLabels = {0, 1, 2, 2, -1, 1};
    // part1 -> leg; part0 and part2 both -> seat: they merge into id 0 with part0's colour.
    const Labeling r = renameLabels(l, {{"part1", "leg"}, {"part0", "seat"}, {"part2", "seat"}, {"nothere", "x"}});
    QCOMPARE(r.names, (std::vector<std::string>{"seat", "leg"}));
    QCOMPARE(r.faceLabels, (std::vector<int>{0, 1, 0, 0, -1, 1}));
    QCOMPARE(r.colours[0], l.colours[0]);
    QCOMPARE(r.colours[1], l.colours[1]);
    // A name not in the map stays; the ids follow the first appearance.
    const Labeling keep = renameLabels(l, {{"part2", "back"}});
    QCOMPARE(keep.names, (std::vector<std::string>{"part0", "part1", "back"}));
    QCOMPARE(keep.faceLabels, l.faceLabels);
    QCOMPARE(keep.colours[2], (Rgb{9, 9, 9}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, renameLabels(l, {{"part0", "a"}, {"part0", "b"}}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, renameLabels(l, {{"part0", ""}}));
  }

  void shapeSetVocabularyColoursAreDistinct() {
    // Label files without colours give each label the default colour of its id in that file: "c",
    // id 0 of the second file, would share "a"'s colour. It gets the first colour not in use.
    const fs::path dir = tmp("set_colours");
    fs::create_directories(dir);
    const Mesh cube = test::unitCube();
    auto two = [](const std::string& x, const std::string& y) {
      Labeling l = Labeling::unlabelled(12);
      l.labelId(x);
      l.labelId(y);
      for (int f = 0; f < 12; ++f) l.faceLabels[f] = f % 2;
      return l;
    };
    writeMesh(dir / "1.off", cube);
    writeMesh(dir / "2.off", cube);
    writeLabels(dir / "1_labels.txt", cube, two("a", "b"));
    writeLabels(dir / "2_labels.txt", cube, two("c", "b"));
    const ShapeSet set = loadShapeSet(dir);
    QCOMPARE(set.vocabulary, (std::vector<std::string>{"a", "b", "c"}));
    QCOMPARE(set.vocabularyColours[0], defaultLabelColour(0));
    QCOMPARE(set.vocabularyColours[1], defaultLabelColour(1));
    QCOMPARE(set.vocabularyColours[2], defaultLabelColour(2));
    // A colour stored in a file (JSON) is kept when it is free.
    Labeling coloured = two("d", "a");
    coloured.colours[0] = {1, 2, 3};
    writeMesh(dir / "3.off", cube);
    writeLabels(dir / "3.json", cube, coloured);
    const ShapeSet withJson = loadShapeSet(dir);
    QCOMPARE(withJson.vocabularyColours[3], (Rgb{1, 2, 3}));
  }

  void shapeSetReadsLabelsFromAnotherFolder() {
    // A method's output folder holds <name>.json per shape: with labelsFolder the labels come from
    // there by name, never from beside the meshes; a shape without an output file has no labels.
    const fs::path dir = tmp("set_out_meshes"), out = tmp("set_out_results");
    fs::create_directories(dir);
    fs::create_directories(out);
    const Mesh cube = test::unitCube();
    writeMesh(dir / "1.off", cube);
    writeMesh(dir / "2.off", cube);
    writeLabels(dir / "1_labels.txt", cube, cubeLabels());  // the truth beside the mesh: not read
    Labeling result = Labeling::unlabelled(12);
    result.labelId("part0");
    result.labelId("part1");
    for (int f = 0; f < 12; ++f) result.faceLabels[f] = f < 4 ? 1 : 0;
    writeLabels(out / "1.json", cube, result);
    ShapeSetOptions o;
    o.labelsFolder = out;
    const ShapeSet set = loadShapeSet(dir, o);
    QCOMPARE(set.numLoaded(), 2);
    QCOMPARE(set.vocabulary, (std::vector<std::string>{"part0", "part1"}));
    QCOMPARE(*set.shapes[0].labelPath, out / "1.json");
    QCOMPARE(set.shapes[0].labels->faceLabels, result.faceLabels);
    QVERIFY(!set.shapes[1].labels && !set.shapes[1].labelPath);
    o.onlyLabelled = true;
    const ShapeSet only = loadShapeSet(dir, o);
    QCOMPARE(only.numLoaded(), 1);
    QCOMPARE(only.shapes[1].error, "no label file for it in " + out.string());
  }

  void meshesWithOneNameAreBothSkipped() {
    // "a.off" and "a.obj" would share a_labels.txt and every <name>.json/.seg output: neither is used,
    // and each says which files clash. A .ply beside a mesh stays that mesh's label file.
    const fs::path dir = tmp("same_stem");
    fs::create_directories(dir);
    const Mesh cube = test::unitCube();
    writeMesh(dir / "a.off", cube);
    writeMesh(dir / "a.obj", cube);
    writeMesh(dir / "b.off", cube);
    writeLabels(dir / "a_labels.txt", cube, cubeLabels());
    const ShapeSet set = loadShapeSet(dir);
    QCOMPARE(static_cast<int>(set.shapes.size()), 3);
    QCOMPARE(set.numLoaded(), 1);
    QVERIFY(set.shapes[2].loaded && set.shapes[2].name == "b");
    const std::string both =
        "a.obj and a.off have the same name: they would share their label file and outputs, so "
        "neither is used; rename one";
    QCOMPARE(set.shapes[0].error, both);
    QCOMPARE(set.shapes[1].error, both);
    const std::vector<fs::path> files = listMeshFiles(dir);
    QVERIFY(sameStemProblems(files)[2].empty());
    // Three files of one name (the CGAL demo data has sphere.off, sphere.ply and sphere.stl): each names all three.
    const std::vector<fs::path> three{dir / "s.off", dir / "s.ply", dir / "s.stl", dir / "t.off"};
    QCOMPARE(sameStemProblems(three)[1],
             std::string("s.off, s.ply and s.stl have the same name: they would share their "
                         "label file and outputs, so none is used; rename all but one"));
    QCOMPARE(sameStemProblems(three)[2], sameStemProblems(three)[0]);
    QVERIFY(sameStemProblems(three)[3].empty());
    // A .ply with per-face labels beside c.off is c's label file (not listed); a .ply without labels
    // beside d.off is a second mesh of that name: both are listed, and both say so.
    writeMesh(dir / "c.off", cube);
    writeLabels(dir / "c.ply", cube, cubeLabels());
    writeMesh(dir / "d.off", cube);
    writeMesh(dir / "d.ply", cube);
    std::vector<std::string> names;
    for (const fs::path& f : listMeshFiles(dir)) names.push_back(f.filename().string());
    QVERIFY(std::find(names.begin(), names.end(), "c.ply") == names.end());
    QVERIFY(std::find(names.begin(), names.end(), "d.ply") != names.end());
    const ShapeSet withPly = loadShapeSet(dir);
    int dSkipped = 0;
    for (const ShapeEntry& e : withPly.shapes)
      if (e.name == "d") dSkipped += !e.loaded && e.error.find("same name") != std::string::npos;
    QCOMPARE(dSkipped, 2);
    QVERIFY(
        plyHeaderHasFaceLabels("ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
                               "property int label\nend_header\n"));
    QVERIFY(!plyHeaderHasFaceLabels("ply\nformat ascii 1.0\nelement face 1\nproperty int label"));  // no end_header
    QVERIFY(!plyHeaderHasFaceLabels("OFF\n"));
  }

  void exportModes() {
    const Mesh cube = test::unitCube();
    const Labeling l = cubeLabels();
    const fs::path out = tmp("export");
    ExportOptions o;
    o.mode = ExportMode::PerLabel;
    o.format = MeshFormat::Off;
    auto files = exportSegmentedMesh(cube, l, out, o);
    QCOMPARE(static_cast<int>(files.size()), 3);  // bottom, side part, unlabelled
    int faces = 0;
    for (const auto& f : files) faces += readMesh(f).numFaces();
    QCOMPARE(faces, 12);
    o.mode = ExportMode::PerSegment;
    files = exportSegmentedMesh(cube, l, out / "seg", o);
    int segments = 0;
    labelSegments(cube, l.faceLabels, &segments);
    QCOMPARE(static_cast<int>(files.size()), segments);
    QCOMPARE(segments, 3);  // bottom, top (unlabelled), the four sides are connected
    o.includeUnlabelled = false;
    QCOMPARE(static_cast<int>(exportSegmentedMesh(cube, l, out / "nolab", o).size()), 2);
    // Names: UTF-8 letters stay; "leg 1", "leg/1" and "leg_1" map to one name, and a part named
    // "unlabelled" to the unlabelled faces' name: each still gets its own file, none overwritten.
    const Mesh named(cube.vertices(), cube.faces(), {}, "cubé");
    Labeling n = Labeling::unlabelled(12);
    const std::vector<std::string> names{"leg 1", "leg/1", "leg_1", "pièce", "unlabelled"};
    for (int f = 0; f < 10; ++f) n.faceLabels[static_cast<std::size_t>(f)] = n.labelId(names[f / 2]);
    o.mode = ExportMode::PerLabel;
    o.includeUnlabelled = true;
    files = exportSegmentedMesh(named, n, out / "names", o);
    std::vector<std::string> got;
    for (const auto& f : files) {
      got.push_back(f.filename().string());
      QCOMPARE(readMesh(f).numFaces(), 2);
    }
    QCOMPARE(got, (std::vector<std::string>{"cubé_leg_1.off", "cubé_leg_1_2.off", "cubé_leg_1_3.off", "cubé_pièce.off",
                                            "cubé_unlabelled.off", "cubé_unlabelled_2.off"}));
    // Exporting a whole "cube.off" as OFF into its own folder would replace the input: refused, the
    // file untouched. Another format, or a protected file that is not an output, is fine.
    const fs::path src = out / "src";
    fs::create_directories(src);
    const Mesh c(cube.vertices(), cube.faces(), {}, "cube");
    writeMesh(src / "cube.off", c);
    writeLabels(src / "cube_labels.txt", c, l);
    const auto size = fs::file_size(src / "cube.off");
    ExportOptions whole;
    whole.format = MeshFormat::Off;
    whole.protectedFiles = {src / "cube.off", src / "cube_labels.txt"};
    QVERIFY_THROWS_EXCEPTION(InvalidInput, exportSegmentedMesh(c, l, src, whole));
    QCOMPARE(fs::file_size(src / "cube.off"), size);
    QCOMPARE(readMesh(src / "cube.off").numFaces(), 12);
    whole.format = MeshFormat::Ply;
    QCOMPARE(exportSegmentedMesh(c, l, src, whole).front(), src / "cube.ply");
  }

  void exportFolder() {
    // Cubes a, b, c, d: a and b labelled beside them, c with a corrupt label file, d without one. A result
    // folder holds b and c. Beside the meshes: a and b exported, c skipped with its reason, d left out.
    const fs::path shapes = tmp("exf_shapes"), res = tmp("exf_res");
    fs::create_directories(shapes);
    fs::create_directories(res);
    const Labeling l = cubeLabels();
    for (const char* id : {"a", "b", "c", "d"}) {
      const Mesh m(test::unitCube().vertices(), test::unitCube().faces(), {}, id);
      writeMesh(shapes / (std::string(id) + ".off"), m);
    }
    const Mesh cube = test::unitCube();
    writeLabels(shapes / "a_labels.txt", cube, l);
    writeLabels(shapes / "b_labels.txt", cube, l);
    writeFile(shapes / "c_labels.txt", "bottom\n1 2 99999\n");
    writeLabels(res / "b.json", cube, l);
    writeFile(res / "c.json", "{");
    ExportOptions o;
    o.mode = ExportMode::PerLabel;
    FolderExportReport r = exportSegmentedFolder(shapes, {}, tmp("exf_out"), o);
    QCOMPARE(static_cast<int>(r.exported.size()), 2);
    QCOMPARE(r.exported[0].name, std::string("a"));
    QCOMPARE(static_cast<int>(r.exported[1].files.size()), 3);  // bottom, side part, unlabelled
    QVERIFY(r.exported[1].files[0].filename().string().rfind("b_", 0) == 0);
    QCOMPARE(static_cast<int>(r.skipped.size()), 1);
    QCOMPARE(r.skipped[0].first, std::string("c"));
    QVERIFY2(QString::fromStdString(r.skipped[0].second).contains("c_labels.txt"), r.skipped[0].second.c_str());
    // From a result folder: b exported, c's corrupt result named, a and d (no result) left out.
    r = exportSegmentedFolder(shapes, res, tmp("exf_out2"), o);
    QCOMPARE(static_cast<int>(r.exported.size()), 1);
    QCOMPARE(r.exported[0].name, std::string("b"));
    QCOMPARE(static_cast<int>(r.skipped.size()), 1);
    QVERIFY2(QString::fromStdString(r.skipped[0].second).contains("c.json"), r.skipped[0].second.c_str());
    // Never into the shapes or the labels folder; a labels folder that is not one.
    QVERIFY_THROWS_EXCEPTION(InvalidInput, exportSegmentedFolder(shapes, {}, shapes, o));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, exportSegmentedFolder(shapes, res, res, o));
    QVERIFY_THROWS_EXCEPTION(IoError, exportSegmentedFolder(shapes, res / "b.json", tmp("exf_out3"), o));
    QVERIFY(!fs::exists(tmp("exf_out3")));
  }

  void realLabelledMesh() {
    PARTSCOPE_REQUIRE_SHARED_DATA();
    const fs::path mesh = test::sharedData() / "labeledDb/Octopus/125.off";
    const Mesh m = readMesh(mesh);
    const Labeling l = readLabels(test::sharedData() / "labeledDb/Octopus/125_labels.txt", m);
    QCOMPARE(static_cast<int>(l.faceLabels.size()), m.numFaces());
    QVERIFY(std::none_of(l.faceLabels.begin(), l.faceLabels.end(), [](int x) { return x < 0; }));
    // .txt round trip reproduces the file's partition.
    const fs::path p = tmp("125_labels.txt");
    writeLabels(p, m, l);
    QCOMPARE(readLabels(p, m).faceLabels, l.faceLabels);
  }
};

QTEST_GUILESS_MAIN(TestLabels)
#include "test_labels.moc"
