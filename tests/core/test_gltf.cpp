// glTF 2.0 files (core/mesh/io_gltf.cpp): what the reader takes from a scene written by hand
// (node transforms down a tree, the three triangle modes, index types, shared positions, labels from
// material names), a chain of 100,000 nodes, quantized positions, what gltfpack writes, external
// buffers beside a .gltf and the paths it refuses, one error per broken part of a file (a small file
// that would expand to millions of triangles among them), every prefix of a .glb, and the writer's
// face order and materials. The writer's round trips through every format are in test_io_formats;
// VTK's reader reads what it writes in tests/widgets/test_gltf_vtk.
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "util/atomic_file.h"
#include "util/errors.h"

using namespace partscope;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

template <typename T>
void put(std::string& out, T value) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  out.append(b, sizeof(T));
}

// The binary part of the hand-written scene: 5 positions (bytes 0-59), 6 uint8 indices (60-65),
// 4 uint16 indices (68-75).
std::string sceneBinary() {
  std::string bin;
  const float p[5][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5f, 0.5f, 1}};
  for (const auto& v : p)
    for (float x : v) put(bin, x);
  for (std::uint8_t i : {0, 1, 2, 0, 2, 3}) put(bin, i);
  bin.append(2, '\0');
  for (std::uint16_t i : {4, 0, 1, 2}) put(bin, i);
  return bin;
}

// Two meshes over the same positions. Mesh 0 (node 0, turned 90 degrees about z): uint8 triangles
// of material "seat", a strip over all five positions (unnamed material), a uint16 fan (a second
// material named "seat"), and lines. Mesh 1 (node 1, a child of node 0, moved by (10,0,0) and scaled
// by 2): the uint8 triangles of material "back".
json sceneJson() {
  const double s = std::sqrt(0.5);
  return json::parse(R"({
    "asset": {"version": "2.0"},
    "scene": 0,
    "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0, "children": [1], "rotation": [0, 0, )" +
                     std::to_string(s) + ", " + std::to_string(s) + R"(]},
              {"mesh": 1, "translation": [10, 0, 0], "scale": [2, 2, 2]}],
    "materials": [{"name": "seat"}, {}, {"name": "seat"}, {"name": "back"}],
    "meshes": [
      {"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0},
                      {"attributes": {"POSITION": 0}, "mode": 5, "material": 1},
                      {"attributes": {"POSITION": 0}, "indices": 2, "mode": 6, "material": 2},
                      {"attributes": {"POSITION": 0}, "indices": 1, "mode": 1}]},
      {"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 3}]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 5, "type": "VEC3"},
                  {"bufferView": 1, "componentType": 5121, "count": 6, "type": "SCALAR"},
                  {"bufferView": 2, "componentType": 5123, "count": 4, "type": "SCALAR"}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 60},
                    {"buffer": 0, "byteOffset": 60, "byteLength": 6},
                    {"buffer": 0, "byteOffset": 68, "byteLength": 8}],
    "buffers": [{"byteLength": 76}]
  })");
}

// A .glb of the JSON and the binary chunk.
std::string glb(const json& doc, std::string bin) {
  std::string text = doc.dump();
  while (text.size() % 4 != 0) text += ' ';
  while (bin.size() % 4 != 0) bin += '\0';
  std::string out = "glTF";
  put<std::uint32_t>(out, 2);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size())));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(text.size()));
  out += "JSON" + text;
  if (!bin.empty()) {
    put<std::uint32_t>(out, static_cast<std::uint32_t>(bin.size()));
    out += std::string("BIN\0", 4) + bin;
  }
  return out;
}

Eigen::Vector3d position(const PolygonSoup& soup, std::uint32_t v) {
  return {soup.positions[3 * v], soup.positions[3 * v + 1], soup.positions[3 * v + 2]};
}
std::array<std::uint32_t, 3> triangle(const PolygonSoup& soup, std::size_t f) {
  return {soup.polygonIndices[3 * f], soup.polygonIndices[3 * f + 1], soup.polygonIndices[3 * f + 2]};
}

template <typename Fn>
QString ioErrorOf(Fn&& fn) {
  try {
    fn();
  } catch (const IoError& e) {
    return QString::fromStdString(e.what());
  } catch (const std::exception& e) {
    return QString("wrong exception type: ") + e.what();
  }
  return QString("no error");
}

Mesh grid(int n) {
  Mesh::Vertices V((n + 1) * (n + 1), 3);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) V.row(i * (n + 1) + j) << j / 3.0, i / 7.0, std::sin(i + 2.0 * j);
  Mesh::Faces F(2 * n * n, 3);
  int f = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + 1, c = a + n + 1, d = c + 1;
      F.row(f++) << a, b, d;
      F.row(f++) << a, d, c;
    }
  return Mesh(std::move(V), std::move(F), {}, "grid");
}

}  // namespace

class TestGltf : public QObject {
  Q_OBJECT

 private slots:
  // The hand-written scene, read from a .glb in memory: every triangle where the spec puts it.
  void readsTheScene() {
    const PolygonSoup soup = parseGltf(glb(sceneJson(), sceneBinary()), "scene.glb", nullptr);
    // 2 + 3 (strip over 5 positions) + 2 (fan of 4) triangles of mesh 0, the lines skipped, 2 of mesh 1.
    QCOMPARE(soup.numPolygons(), std::size_t{9});
    // Mesh 0's primitives share positions 0-4; mesh 1's node has its own copy, 5-9.
    QCOMPARE(soup.numVertices(), std::size_t{10});
    QCOMPARE(triangle(soup, 0), (std::array<std::uint32_t, 3>{0, 1, 2}));
    QCOMPARE(triangle(soup, 1), (std::array<std::uint32_t, 3>{0, 2, 3}));
    QCOMPARE(triangle(soup, 2), (std::array<std::uint32_t, 3>{0, 1, 2}));  // strip: 0 1 2
    QCOMPARE(triangle(soup, 3), (std::array<std::uint32_t, 3>{2, 1, 3}));  // 1 2 3 turned back
    QCOMPARE(triangle(soup, 4), (std::array<std::uint32_t, 3>{2, 3, 4}));
    QCOMPARE(triangle(soup, 5), (std::array<std::uint32_t, 3>{4, 0, 1}));  // fan around 4
    QCOMPARE(triangle(soup, 6), (std::array<std::uint32_t, 3>{4, 1, 2}));
    QCOMPARE(triangle(soup, 7), (std::array<std::uint32_t, 3>{5, 6, 7}));
    // Labels: the two materials named "seat" are one label; the unnamed one is no label.
    QCOMPARE(soup.labelNames, (std::vector<std::string>{"seat", "back"}));
    QCOMPARE(soup.polygonLabels, (std::vector<int>{0, 0, -1, -1, -1, 0, 0, 1, 1}));
    // Node 0 turns (x, y, z) to (-y, x, z); node 1 scales by 2, then moves by (10, 0, 0), inside node 0.
    auto near = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm() < 1e-6; };
    QVERIFY(near(position(soup, 1), {0, 1, 0}));
    QVERIFY(near(position(soup, 4), {-0.5, 0.5, 1}));
    QVERIFY(near(position(soup, 5), {0, 10, 0}));
    QVERIFY(near(position(soup, 6), {0, 12, 0}));
    QVERIFY(near(position(soup, 9), {-1, 11, 2}));
    // A matrix gives the same as translation * rotation * scale.
    json m = sceneJson();
    m["nodes"][1].erase("translation");
    m["nodes"][1].erase("scale");
    m["nodes"][1]["matrix"] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 10, 0, 0, 1};  // column-major
    const PolygonSoup withMatrix = parseGltf(glb(m, sceneBinary()), "matrix.glb", nullptr);
    QCOMPARE(withMatrix.positions.size(), soup.positions.size());
    for (std::uint32_t v = 0; v < 10; ++v) QVERIFY(near(position(withMatrix, v), position(soup, v)));
    // Without scenes, every mesh once, where it is defined.
    json flat = sceneJson();
    flat.erase("scenes");
    flat.erase("scene");
    const PolygonSoup noScene = parseGltf(glb(flat, sceneBinary()), "flat.glb", nullptr);
    QCOMPARE(noScene.numPolygons(), std::size_t{9});
    QVERIFY(near(position(noScene, 6), {1, 0, 0}));
    // Points only: the positions as vertices without faces (a point cloud), as from a PLY without faces.
    json points = sceneJson();
    points["meshes"][0]["primitives"] = json::array({{{"attributes", {{"POSITION", 0}}}, {"mode", 0}}});
    points["meshes"][1]["primitives"] = points["meshes"][0]["primitives"];
    const PolygonSoup cloud = parseGltf(glb(points, sceneBinary()), "points.glb", nullptr);
    QCOMPARE(cloud.numPolygons(), std::size_t{0});
    QCOMPARE(cloud.numVertices(), std::size_t{10});
    // No named material anywhere: no labels at all.
    json plain = sceneJson();
    plain["materials"] = json::array({json::object(), json::object(), json::object(), json::object()});
    const PolygonSoup unlabelled = parseGltf(glb(plain, sceneBinary()), "plain.glb", nullptr);
    QVERIFY(unlabelled.polygonLabels.empty());
    QVERIFY(unlabelled.labelNames.empty());
  }

  // A chain of 100,000 nodes, each moving by (1, 0, 0), the last placing mesh 1: read without running out of
  // stack (the walk keeps its own), the mesh 100,000 along x.
  void aDeepChainOfNodes() {
    json doc = sceneJson();
    const int n = 100000;
    json nodes = json::array();
    for (int k = 0; k < n; ++k) {
      json node = {{"translation", {1, 0, 0}}};
      if (k + 1 < n) node["children"] = {k + 1};
      nodes.push_back(node);
    }
    nodes[n - 1]["mesh"] = 1;
    doc["nodes"] = nodes;
    const PolygonSoup soup = parseGltf(glb(doc, sceneBinary()), "chain.glb", nullptr);
    QCOMPARE(soup.numPolygons(), std::size_t{2});
    QVERIFY((position(soup, 1) - Eigen::Vector3d(n + 1, 0, 0)).norm() < 1e-6);
  }

  // Positions as integers (KHR_mesh_quantization): unsigned shorts that the node scales back, as gltfpack
  // writes them, and normalized signed bytes (127 is 1, -128 is clamped to -1).
  void quantizedPositions() {
    auto scene = [](int componentType, bool normalized, int stride, const std::string& positions, json node) {
      const std::size_t viewLength = positions.size();
      std::string bin = positions;
      for (std::uint8_t i : {0, 1, 2, 0, 2, 3}) put(bin, i);
      json doc = {{"asset", {{"version", "2.0"}}},
                  {"extensionsUsed", {"KHR_mesh_quantization"}},
                  {"extensionsRequired", {"KHR_mesh_quantization"}},
                  {"scene", 0},
                  {"scenes", {{{"nodes", {0}}}}},
                  {"nodes", {node}},
                  {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
                  {"accessors",
                   {{{"bufferView", 0},
                     {"componentType", componentType},
                     {"normalized", normalized},
                     {"count", 5},
                     {"type", "VEC3"}},
                    {{"bufferView", 1}, {"componentType", 5121}, {"count", 6}, {"type", "SCALAR"}}}},
                  {"bufferViews",
                   {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", viewLength}, {"byteStride", stride}},
                    {{"buffer", 0}, {"byteOffset", viewLength}, {"byteLength", 6}}}},
                  {"buffers", {{{"byteLength", bin.size()}}}}};
      return parseGltf(glb(doc, bin), "quantized.glb", nullptr);
    };
    std::string shorts;
    for (const auto& v : {std::array<int, 3>{0, 0, 0}, {1000, 0, 0}, {1000, 1000, 0}, {0, 1000, 0}, {500, 500, 1000}}) {
      for (int x : v) put<std::uint16_t>(shorts, static_cast<std::uint16_t>(x));
      put<std::uint16_t>(shorts, 0);  // each element padded to 8 bytes, as the extension asks
    }
    const PolygonSoup a = scene(5123, false, 8, shorts, {{"mesh", 0}, {"scale", {0.001, 0.001, 0.001}}});
    QCOMPARE(a.numPolygons(), std::size_t{2});
    QVERIFY((position(a, 1) - Eigen::Vector3d(1, 0, 0)).norm() < 1e-9);
    QVERIFY((position(a, 4) - Eigen::Vector3d(0.5, 0.5, 1)).norm() < 1e-9);
    std::string bytes;
    for (const auto& v : {std::array<int, 3>{0, 0, 0}, {127, 0, 0}, {127, 127, 0}, {0, 127, 0}, {-128, 64, 127}}) {
      for (int x : v) put<std::int8_t>(bytes, static_cast<std::int8_t>(x));
      put<std::int8_t>(bytes, 0);
    }
    const PolygonSoup b = scene(5120, true, 4, bytes, {{"mesh", 0}});
    QVERIFY((position(b, 2) - Eigen::Vector3d(1, 1, 0)).norm() < 1e-9);
    QVERIFY((position(b, 4) - Eigen::Vector3d(-1, 64 / 127.0, 1)).norm() < 1e-9);
    // Integer types the extension does not allow for positions are refused by name.
    const QString ints = ioErrorOf([&] { scene(5125, false, 12, std::string(60, '\0'), {{"mesh", 0}}); });
    QVERIFY2(ints.contains("quantized.glb") && ints.contains("not triples of floats, bytes or shorts"),
             qPrintable(ints));
  }

  // A file another tool wrote: gltfpack (Debian's, in cmake/debian-packages.txt) optimises PartScope's .glb of
  // the example glasses 46: it reorders the triangles, splits the vertices per part and quantizes the
  // positions to 14 bits. The parts still come back by their material names with their faces; gltfpack -c
  // (meshopt compression) is refused by name.
  void readsWhatGltfpackWrites() {
    const QString gltfpack = QStandardPaths::findExecutable("gltfpack");
    if (gltfpack.isEmpty()) QSKIP("gltfpack is not installed (apt-get install gltfpack; ./test.sh installs it)");
    const fs::path meshPath = fs::path(PARTSCOPE_EXAMPLES) / "glasses" / "46.off";
    const MeshFile in = readMeshFile(meshPath);
    const Labeling labels = readLabels(fs::path(PARTSCOPE_EXAMPLES) / "glasses" / "46_labels.txt", in.mesh);
    QTemporaryDir tmp;
    const fs::path ours = fs::path(tmp.path().toStdString()) / "46.glb";
    MeshWriteOptions o;
    o.faceLabels = &labels.faceLabels;
    o.labelNames = &labels.names;
    writeMesh(ours, in.mesh, o);
    auto pack = [&](const QString& out, const QStringList& extra) {
      QProcess p;
      p.start(gltfpack, QStringList{"-i", QString::fromStdString(ours.string()), "-o", out} + extra);
      QVERIFY(p.waitForFinished(60000));
      QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
    };
    const QString packed = tmp.filePath("packed.glb");
    pack(packed, {});
    if (QTest::currentTestFailed()) return;
    const MeshFile back = readMeshFile(packed.toStdString());
    QCOMPARE(back.mesh.numFaces(), in.mesh.numFaces());
    const Labeling l = labelingFromPolygons(back.mesh, back.polygonLabels, back.labelNames, "packed.glb");
    QCOMPARE(l.names, labels.names);
    std::vector<int> before(labels.names.size()), after(labels.names.size());
    std::vector<double> areaBefore(labels.names.size()), areaAfter(labels.names.size());
    for (int f = 0; f < in.mesh.numFaces(); ++f) {
      const auto a = static_cast<std::size_t>(labels.faceLabels[static_cast<std::size_t>(f)]);
      const auto b = static_cast<std::size_t>(l.faceLabels[static_cast<std::size_t>(f)]);
      ++before[a], ++after[b];
      areaBefore[a] += in.mesh.faceAreas()[f];
      areaAfter[b] += back.mesh.faceAreas()[f];
    }
    QCOMPARE(after, before);
    for (std::size_t k = 0; k < before.size(); ++k)  // 14-bit positions: areas to about 1e-4
      QVERIFY2(std::abs(areaAfter[k] - areaBefore[k]) < 1e-3 * areaBefore[k],
               qPrintable(QString("%1: %2 vs %3").arg(k).arg(areaAfter[k]).arg(areaBefore[k])));
    const QString compressed = tmp.filePath("compressed.glb");
    pack(compressed, {"-c"});
    if (QTest::currentTestFailed()) return;
    const QString what = ioErrorOf([&] { readMeshFile(compressed.toStdString()); });
    QVERIFY2(what.contains("compressed.glb") && what.contains("EXT_meshopt_compression"), qPrintable(what));
  }

  // A .gltf whose buffer is a file beside it: read from disk, the same scene; never from above its
  // folder, and never for an in-memory buffer.
  void externalBuffers() {
    QTemporaryDir tmp;
    const fs::path dir = fs::path(tmp.path().toStdString()) / "shape";
    fs::create_directories(dir / "bin");
    writeFileAtomically(dir / "bin" / "scene.bin", [](std::ostream& o) { o << sceneBinary(); });
    json doc = sceneJson();
    doc["buffers"][0]["uri"] = "bin/scene.bin";
    writeFileAtomically(dir / "chair.gltf", [&](std::ostream& o) { o << doc.dump(1); });
    const MeshFile file = readMeshFile(dir / "chair.gltf");
    QCOMPARE(file.format, MeshFormat::Gltf);
    QCOMPARE(file.mesh.numFaces(), 9);
    QCOMPARE(file.mesh.numVertices(), 10);
    QCOMPARE(file.polygonLabels, (std::vector<int>{0, 0, -1, -1, -1, 0, 0, 1, 1}));
    const Labeling labels = labelingFromPolygons(file.mesh, file.polygonLabels, file.labelNames, "chair.gltf");
    QCOMPARE(labels.names, (std::vector<std::string>{"seat", "back"}));

    // The same file in memory has no folder to read from.
    const QString inMemory = ioErrorOf([&] { parseMeshBuffer(doc.dump(), MeshFormat::Gltf, "memory.gltf"); });
    QVERIFY2(inMemory.contains("memory.gltf") && inMemory.contains("bin/scene.bin") &&
                 inMemory.contains("read from memory cannot refer to files"),
             qPrintable(inMemory));
    // A buffer above the file's folder is refused, though the file is there.
    writeFileAtomically(fs::path(tmp.path().toStdString()) / "above.bin", [](std::ostream& o) { o << sceneBinary(); });
    doc["buffers"][0]["uri"] = "../above.bin";
    writeFileAtomically(dir / "up.gltf", [&](std::ostream& o) { o << doc.dump(); });
    const QString up = ioErrorOf([&] { readMeshFile(dir / "up.gltf"); });
    QVERIFY2(up.contains("up.gltf") && up.contains("above.bin") && up.contains("outside the file's folder"),
             qPrintable(up));
    // An image, even one that is there, is never read: the mesh loads without it.
    writeFileAtomically(dir / "wood.png", [](std::ostream& o) { o << "not a png"; });
    doc["buffers"][0]["uri"] = "bin/scene.bin";
    doc["images"] = json::array({{{"uri", "wood.png"}}});
    doc["textures"] = json::array({{{"source", 0}}});
    doc["materials"][0]["pbrMetallicRoughness"] = {{"baseColorTexture", {{"index", 0}}}};
    writeFileAtomically(dir / "textured.gltf", [&](std::ostream& o) { o << doc.dump(); });
    QCOMPARE(readMeshFile(dir / "textured.gltf").mesh.numFaces(), 9);
  }

  // One broken part of the scene at a time: an IoError that names the file and what is wrong.
  void brokenScenes_data() {
    QTest::addColumn<QString>("change");
    QTest::addColumn<QString>("problem");
    QTest::newRow("index out of range") << "index"
                                        << "is 7, but there are 5 positions";
    QTest::newRow("accessor beyond its view") << "count"
                                              << "more than its buffer view holds";
    QTest::newRow("view beyond the buffer") << "view"
                                            << "ends at byte";
    QTest::newRow("sparse positions") << "sparse"
                                      << "is sparse";
    QTest::newRow("no positions") << "noposition"
                                  << "has no POSITION";
    QTest::newRow("integer positions") << "intposition"
                                       << "not triples of floats, bytes or shorts";
    QTest::newRow("corners not in threes") << "corners"
                                           << "not a multiple of 3";
    QTest::newRow("a cycle of nodes") << "cycle"
                                      << "reached twice";
    QTest::newRow("a missing node") << "missingnode"
                                    << "node 5 does not exist";
    QTest::newRow("a missing material") << "material"
                                        << "material that does not exist";
    QTest::newRow("no mesh") << "nomesh"
                             << "has no mesh with positions";
    QTest::newRow("an infinite transform") << "infinite"
                                           << "not finite";
    QTest::newRow("a face order of the wrong size") << "ordersize"
                                                    << "has 6 entries for 2 triangles";
    QTest::newRow("a face order that repeats") << "orderrepeat"
                                               << "is not an order of the 2 triangles";
    QTest::newRow("a face order that is not there") << "ordermissing"
                                                    << "partscope_face_order (accessor 9) does not exist";
    QTest::newRow("indices that are not there") << "indicesmissing"
                                                << "indices accessor out of bounds";  // tinygltf checks these
    QTest::newRow("a small file that expands") << "expand"
                                               << "more than 33554432 triangles once every node's mesh is placed";
    QTest::newRow("compressed geometry") << "draco"
                                         << "compressed (KHR_draco_mesh_compression), which PartScope does not decode";
    QTest::newRow("not JSON") << "notjson"
                              << "glTF";
  }
  void brokenScenes() {
    QFETCH(QString, change);
    QFETCH(QString, problem);
    json doc = sceneJson();
    std::string bin = sceneBinary();
    if (change == "index") bin[62] = 7;
    if (change == "count") doc["accessors"][1]["count"] = 7;
    if (change == "view") doc["bufferViews"][2]["byteLength"] = 80;
    if (change == "sparse")
      doc["accessors"][0]["sparse"] = {
          {"count", 1}, {"indices", {{"bufferView", 1}, {"componentType", 5121}}}, {"values", {{"bufferView", 0}}}};
    if (change == "noposition") doc["meshes"][1]["primitives"][0]["attributes"] = {{"NORMAL", 0}};
    if (change == "intposition") doc["accessors"][0]["componentType"] = 5125;
    if (change == "corners") doc["accessors"][1]["count"] = 5;
    if (change == "cycle") doc["nodes"][1]["children"] = {0};
    if (change == "missingnode") doc["nodes"][1]["children"] = {5};
    if (change == "indicesmissing") doc["meshes"][1]["primitives"][0]["indices"] = 9;
    if (change == "material") doc["meshes"][1]["primitives"][0]["material"] = 9;
    if (change == "expand") {  // a strip of 60,000 corners placed by 600 nodes: 36 million triangles in 70 KB
      bin.resize(76);
      for (int k = 0; k < 60000; ++k) bin += static_cast<char>(k % 5);
      doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 76}, {"byteLength", 60000}});
      doc["accessors"].push_back({{"bufferView", 3}, {"componentType", 5121}, {"count", 60000}, {"type", "SCALAR"}});
      doc["buffers"][0]["byteLength"] = 76 + 60000;
      doc["meshes"][1]["primitives"] = {{{"attributes", {{"POSITION", 0}}}, {"indices", 3}, {"mode", 5}}};
      for (int k = 0; k < 600; ++k) doc["nodes"].push_back({{"mesh", 1}});
      for (int k = 0; k < 600; ++k) doc["nodes"][0]["children"].push_back(2 + k);
    }
    if (change == "draco") doc["extensionsRequired"] = {"KHR_mesh_quantization", "KHR_draco_mesh_compression"};
    if (change == "nomesh") doc["nodes"] = json::array({json::object(), json::object()});
    if (change == "infinite") {
      doc["nodes"][1]["scale"] = {1e308, 1e308, 1e308};
      doc["nodes"][1]["translation"] = {1e308, 0, 0};
    }
    if (change.startsWith("order")) {
      doc["scenes"][0]["nodes"] = {1};  // mesh 1 alone: 2 triangles
      doc["nodes"][0].erase("children");
      doc["accessors"].push_back(
          {{"bufferView", 1}, {"byteOffset", 1}, {"componentType", 5121}, {"count", 2}, {"type", "SCALAR"}});
      doc["meshes"][1]["extras"] = {{"partscope_face_order", change == "ordersize"      ? 1
                                                             : change == "ordermissing" ? 9
                                                                                        : 3}};
    }
    if (change == "orderrepeat") bin[61] = bin[62] = 1;  // the order [1, 1]
    const std::string data = change == "notjson" ? std::string("{\"asset\": ") : glb(doc, bin);
    const QString what = ioErrorOf([&] { parseMeshBuffer(data, MeshFormat::Glb, "broken.glb"); });
    QVERIFY2(what.contains("broken.glb") && what.contains(problem), qPrintable(what));
  }

  // The face order the writer keeps: right, it is restored; the scene without it reads grouped by label.
  void writerKeepsFaceOrderAndMaterials() {
    const Mesh mesh = grid(6);
    std::vector<int> labels(static_cast<std::size_t>(mesh.numFaces()));
    for (std::size_t f = 0; f < labels.size(); ++f) labels[f] = f % 5 == 4 ? -1 : static_cast<int>(f % 3);
    const std::vector<std::string> names = {"seat", "leg", "back", "arm rest"};  // "arm rest" has no face
    std::vector<Rgb> colours(labels.size(), Rgb{255, 0, 0});
    MeshWriteOptions o;
    o.faceLabels = &labels;
    o.labelNames = &names;
    o.faceColours = &colours;
    const std::string data = writeMeshToString(mesh, MeshFormat::Glb, o);
    const PolygonSoup back = parseGltf(data, "grid.glb", nullptr);
    QCOMPARE(back.polygonLabels, labels);
    QCOMPARE(back.labelNames, names);
    for (std::size_t f = 0; f < labels.size(); ++f)
      for (int c = 0; c < 3; ++c)
        QCOMPARE(back.polygonIndices[3 * f + static_cast<std::size_t>(c)],
                 static_cast<std::uint32_t>(mesh.faces()(static_cast<int>(f), c)));
    // What other programs see: a material per label with its colour (linear: sRGB 255 is 1.0), and
    // one primitive per label that has faces.
    const std::uint32_t jsonLength = [&] {
      std::uint32_t n;
      std::memcpy(&n, data.data() + 12, 4);
      return n;
    }();
    json doc = json::parse(data.substr(20, jsonLength));
    QCOMPARE(doc["materials"].size(), std::size_t{5});  // four labels and the unlabelled faces
    QCOMPARE(doc["materials"][3]["name"].get<std::string>(), std::string("arm rest"));
    QCOMPARE(doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"][0].get<double>(), 1.0);
    QCOMPARE(doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"][1].get<double>(), 0.0);
    QCOMPARE(doc["meshes"][0]["primitives"].size(), std::size_t{4});
    // Without the stored order, the triangles come grouped by label, in label order.
    doc["meshes"][0].erase("extras");
    std::string bin = data.substr(20 + jsonLength + 8);
    const PolygonSoup grouped = parseGltf(glb(doc, bin), "grouped.glb", nullptr);
    QVERIFY(std::is_sorted(grouped.polygonLabels.begin(), grouped.polygonLabels.end(),
                           [](int a, int b) { return (a < 0 ? 99 : a) < (b < 0 ? 99 : b); }));
    QVERIFY(grouped.polygonLabels != labels);
    // A mesh without labels: one primitive, no material, no stored order (nothing was moved).
    const std::string plain = writeMeshToString(mesh, MeshFormat::Gltf, {});
    const json plainDoc = json::parse(plain);
    QCOMPARE(plainDoc["meshes"][0]["primitives"].size(), std::size_t{1});
    QVERIFY(!plainDoc.contains("materials"));
    QVERIFY(!plainDoc["meshes"][0].contains("extras"));
    QVERIFY(plainDoc["buffers"][0]["uri"].get<std::string>().rfind("data:", 0) == 0);  // one file
    QVERIFY(parseGltf(plain, "plain.gltf", nullptr).polygonLabels.empty());
    // Vertices without faces (a point cloud read from a PLY) are written as points and read back.
    const Mesh cloud(mesh.vertices(), Mesh::Faces(0, 3), {}, "cloud");
    const PolygonSoup points = parseGltf(writeMeshToString(cloud, MeshFormat::Glb, {}), "cloud.glb", nullptr);
    QCOMPARE(points.numVertices(), static_cast<std::size_t>(mesh.numVertices()));
    QCOMPARE(points.numPolygons(), std::size_t{0});
  }

  // Every prefix of a .glb parses or throws IoError; none but the whole file parses.
  void truncatedGlb() {
    const std::string data = glb(sceneJson(), sceneBinary());
    int failures = 0;
    for (std::size_t n = 0; n < data.size(); ++n) {
      try {
        parseGltf(std::string_view(data).substr(0, n), "prefix.glb", nullptr);
      } catch (const IoError&) {
        ++failures;
      }
    }
    QCOMPARE(failures, static_cast<int>(data.size()));
  }
};

QTEST_GUILESS_MAIN(TestGltf)
#include "test_gltf.moc"
