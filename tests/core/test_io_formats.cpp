// Mesh file formats: round trips through every writer/reader pair, format corner cases (PLY
// endianness and property orders, OBJ index forms and groups, OFF header variants, STL binary
// detection and welding) and one malformed fixture per parser failure mode.
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/errors.h"

using namespace partscope;
namespace fs = std::filesystem;

Q_DECLARE_METATYPE(partscope::MeshFormat)

namespace {

// A bumpy open grid (rows x cols quads, 2 triangles each) with coordinates that are not exact
// in float and have many significant digits, so text writers must print them exactly.
Mesh makeGrid(int rows, int cols, bool floatExact) {
  const int nv = (rows + 1) * (cols + 1);
  Mesh::Vertices V(nv, 3);
  for (int i = 0; i <= rows; ++i)
    for (int j = 0; j <= cols; ++j) {
      const int v = i * (cols + 1) + j;
      if (floatExact) {
        V.row(v) << j * 0.125, i * 0.25, ((i * 7 + j * 3) % 5) * 0.0625;
      } else {
        V.row(v) << j / 3.0 + 1e-9 * i, i * 0.1 - 2.0 / 7.0, std::sin(0.7 * i + 0.3 * j) * 1e3;
      }
    }
  Mesh::Faces F(rows * cols * 2, 3);
  int f = 0;
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const int a = i * (cols + 1) + j, b = a + 1, c = a + cols + 1, d = c + 1;
      F.row(f++) << a, b, d;
      F.row(f++) << a, d, c;
    }
  return Mesh(std::move(V), std::move(F), {}, "grid");
}

std::vector<int> makeLabels(int m) {
  std::vector<int> labels(static_cast<std::size_t>(m));
  for (int f = 0; f < m; ++f) labels[static_cast<std::size_t>(f)] = (f % 7 == 3) ? -1 : (f / 5) % 4;
  return labels;
}

Mesh toMesh(const PolygonSoup& soup) { return Mesh::fromPolygons(soup, "read"); }

// Per-face corner positions equal (within tol; 0 = exactly).
void compareCorners(const Mesh& a, const Mesh& b, double tol) {
  QCOMPARE(b.numFaces(), a.numFaces());
  for (int f = 0; f < a.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d pa = a.vertex(a.faces()(f, k)), pb = b.vertex(b.faces()(f, k));
      if (tol == 0.0) {
        if (pa != pb) QFAIL(qPrintable(QString("face %1 corner %2 differs").arg(f).arg(k)));
      } else if ((pa - pb).norm() > tol * (1.0 + pa.norm())) {
        QFAIL(qPrintable(QString("face %1 corner %2 differs by %3").arg(f).arg(k).arg((pa - pb).norm())));
      }
    }
}

// Expect an IoError whose message names the file and contains the given problem text.
template <typename Fn>
IoError expectIoError(Fn&& fn, const QString& file, const QString& problem) {
  try {
    fn();
  } catch (const IoError& e) {
    const QString what = QString::fromStdString(e.what());
    if (!what.contains(file)) qWarning() << "message" << what << "does not name" << file;
    if (!what.contains(problem)) qWarning() << "message" << what << "lacks" << problem;
    [&] {
      QVERIFY(what.contains(file));
      QVERIFY(what.contains(problem));
    }();
    return e;
  } catch (const std::exception& e) {
    qWarning() << "wrong exception type:" << e.what();
  }
  [] { QFAIL("no IoError thrown"); }();
  return IoError("", "");
}

std::string slurp(const fs::path& p) { return readFileToString(p); }

// Writes value v as PLY type `type` (binary, given endianness) or as text.
void putPlyValue(std::string& out, const std::string& type, double v, bool binary, bool big) {
  if (!binary) {
    out += QString::number(v, 'g', 17).toStdString();
    out += ' ';
    return;
  }
  char b[8];
  std::size_t n = 0;
  auto store = [&](auto x) {
    n = sizeof(x);
    std::memcpy(b, &x, n);
  };
  if (type == "char" || type == "int8")
    store(static_cast<std::int8_t>(v));
  else if (type == "uchar" || type == "uint8")
    store(static_cast<std::uint8_t>(v));
  else if (type == "short" || type == "int16")
    store(static_cast<std::int16_t>(v));
  else if (type == "ushort" || type == "uint16")
    store(static_cast<std::uint16_t>(v));
  else if (type == "int" || type == "int32")
    store(static_cast<std::int32_t>(v));
  else if (type == "uint" || type == "uint32")
    store(static_cast<std::uint32_t>(v));
  else if (type == "float" || type == "float32")
    store(static_cast<float>(v));
  else
    store(v);
  if (big) std::reverse(b, b + n);
  out.append(b, n);
}

// A tetrahedron as PLY with the given list count/index types, a label before the list, a
// colour after it, an unknown per-vertex list and an unknown element in between.
std::string makeTetraPly(const std::string& format, const std::string& countType, const std::string& indexType,
                         const std::string& colourType) {
  const bool binary = format != "ascii", big = format == "binary_big_endian";
  std::string h = "ply\nformat " + format +
                  " 1.0\nelement vertex 4\nproperty double x\nproperty float y\n"
                  "property list uchar short junk\nproperty double z\nelement edge 1\nproperty list int uint16 ends\n"
                  "element face 4\nproperty int16 label\nproperty list " +
                  countType + " " + indexType + " vertex_indices\nproperty " + colourType + " red\nproperty " +
                  colourType + " green\nproperty " + colourType + " blue\nend_header\n";
  const double V[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int F[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  for (const auto& v : V) {
    putPlyValue(h, "double", v[0], binary, big);
    putPlyValue(h, "float", v[1], binary, big);
    putPlyValue(h, "uchar", 2, binary, big);
    putPlyValue(h, "short", -5, binary, big);
    putPlyValue(h, "short", 7, binary, big);
    putPlyValue(h, "double", v[2], binary, big);
    if (!binary) h += '\n';
  }
  putPlyValue(h, "int", 3, binary, big);
  for (int i = 0; i < 3; ++i) putPlyValue(h, "uint16", i, binary, big);
  if (!binary) h += '\n';
  const bool floatColour = colourType == "float" || colourType == "double";
  for (int f = 0; f < 4; ++f) {
    putPlyValue(h, "int16", f - 1, binary, big);
    putPlyValue(h, countType, 3, binary, big);
    for (int k = 0; k < 3; ++k) putPlyValue(h, indexType, F[f][k], binary, big);
    for (int k = 0; k < 3; ++k) putPlyValue(h, colourType, floatColour ? (f + k) / 8.0 : 40 * f + k, binary, big);
    if (!binary) h += '\n';
  }
  return h;
}

}  // namespace

class TestIoFormats : public QObject {
  Q_OBJECT

 private slots:
  // ---- round trips on a synthetic mesh --------------------------------------------------------
  void roundTripSynthetic_data() {
    QTest::addColumn<MeshFormat>("format");
    QTest::addColumn<bool>("binary");
    QTest::addColumn<bool>("exact");        // coordinates survive bit for bit
    QTest::addColumn<bool>("keepsLabels");  // format stores per-face labels
    QTest::newRow("off") << MeshFormat::Off << false << true << false;
    QTest::newRow("obj") << MeshFormat::Obj << false << true << true;
    QTest::newRow("ply-ascii") << MeshFormat::Ply << false << true << true;
    QTest::newRow("ply-binary") << MeshFormat::Ply << true << true << true;
    QTest::newRow("stl-ascii") << MeshFormat::Stl << false << true << false;
    QTest::newRow("stl-binary") << MeshFormat::Stl << true << false << false;  // float32 on disk
    QTest::newRow("gltf") << MeshFormat::Gltf << false << false << true;       // float32, labels as materials
    QTest::newRow("glb") << MeshFormat::Glb << true << false << true;
  }
  void roundTripSynthetic() {
    QFETCH(MeshFormat, format);
    QFETCH(bool, binary);
    QFETCH(bool, exact);
    QFETCH(bool, keepsLabels);
    const Mesh mesh = makeGrid(6, 9, false);
    const std::vector<int> labels = makeLabels(mesh.numFaces());
    const std::vector<std::string> names = {"body", "wing one", "tail", "engine"};
    std::vector<Rgb> colours(static_cast<std::size_t>(mesh.numFaces()));
    for (std::size_t f = 0; f < colours.size(); ++f) colours[f] = Rgb{std::uint8_t(f), std::uint8_t(3 * f), 77};
    MeshWriteOptions o;
    o.binary = binary;
    o.faceLabels = &labels;
    o.labelNames = &names;
    o.faceColours = &colours;
    const std::string text = writeMeshToString(mesh, format, o);
    const PolygonSoup soup = parseMeshBuffer(text, format, "mem");
    const Mesh back = toMesh(soup);
    compareCorners(mesh, back, exact ? 0.0 : 1e-6);
    if (format != MeshFormat::Stl) {
      // Indexed formats keep vertex ids and the face table exactly.
      QCOMPARE(back.numVertices(), mesh.numVertices());
      QVERIFY(back.faces() == mesh.faces());
    } else {
      QCOMPARE(back.numVertices(), mesh.numVertices());  // welding restores the shared vertices
    }
    if (keepsLabels) {
      QCOMPARE(soup.polygonLabels, labels);
      if (format == MeshFormat::Obj) {
        QCOMPARE(soup.labelNames.size(), names.size());
        QCOMPARE(soup.labelNames[0], std::string("body"));
        QCOMPARE(soup.labelNames[1], std::string("wing_one"));  // whitespace cannot be in a group name
      }
      if (format == MeshFormat::Gltf || format == MeshFormat::Glb) QCOMPARE(soup.labelNames, names);  // kept as is
    } else {
      QVERIFY(soup.polygonLabels.empty());
    }
    if (format == MeshFormat::Ply || format == MeshFormat::Off) QCOMPARE(soup.polygonColours, colours);
  }

  // Labels without names: OBJ groups are called label<k>; unlabelled faces read back as -1.
  void objDefaultGroupNames() {
    const Mesh mesh = makeGrid(2, 2, true);
    std::vector<int> labels = {2, 2, -1, 0, 0, 2, -1, -1};
    MeshWriteOptions o;
    o.faceLabels = &labels;
    const std::string text = writeMeshToString(mesh, MeshFormat::Obj, o);
    QVERIFY(text.find("g label1\n") != std::string::npos);  // declared though it has no face
    QVERIFY(text.find("g unlabelled\n") != std::string::npos);
    const PolygonSoup soup = parseObj(text, "mem.obj");
    QCOMPARE(soup.polygonLabels, labels);
    QCOMPARE(soup.labelNames, (std::vector<std::string>{"label0", "label1", "label2"}));
  }

  // ---- round trips on a real labelled mesh ----------------------------------------------------
  void roundTripLabelledDb_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<bool>("binary");
    QTest::addColumn<bool>("keepsLabels");
    QTest::newRow("off") << "x.off" << false << false;
    QTest::newRow("obj") << "x.obj" << false << true;
    QTest::newRow("ply-ascii") << "x.ply" << false << true;
    QTest::newRow("ply-binary") << "x.ply" << true << true;
    QTest::newRow("stl-ascii") << "x.stl" << false << false;
    QTest::newRow("stl-binary") << "x.stl" << true << false;
    QTest::newRow("gltf") << "x.gltf" << false << true;
    QTest::newRow("glb") << "x.glb" << true << true;
  }
  void roundTripLabelledDb() {
    PARTSCOPE_REQUIRE_SHARED_DATA();
    QFETCH(QString, file);
    QFETCH(bool, binary);
    QFETCH(bool, keepsLabels);
    const fs::path dir = test::sharedData() / "labeledDb" / "Chair";
    const Mesh mesh = readMesh(dir / "101.off");
    const Labeling labels = readLabels(dir / "101_labels.txt", mesh);
    QVERIFY(labels.numLabels() >= 2);
    QTemporaryDir tmp;
    const fs::path out = fs::path(tmp.path().toStdString()) / file.toStdString();
    MeshWriteOptions o;
    o.binary = binary;
    o.faceLabels = &labels.faceLabels;
    o.labelNames = &labels.names;
    writeMesh(out, mesh, o);
    const MeshFile back = readMeshFile(out);
    // labeledDb coordinates have 6 decimals: the float32 of binary STL and glTF keeps them to ~1e-7.
    const bool float32 = (binary && file.endsWith(".stl")) || file.endsWith(".gltf") || file.endsWith(".glb");
    compareCorners(mesh, back.mesh, float32 ? 1e-6 : 0.0);
    if (!file.endsWith(".stl")) QCOMPARE(back.mesh.numVertices(), mesh.numVertices());
    if (keepsLabels) {
      const Labeling l2 = labelingFromPolygons(back.mesh, back.polygonLabels, back.labelNames, out.string());
      QCOMPARE(l2.faceLabels, labels.faceLabels);
      if (file.endsWith(".obj") || file.endsWith(".gltf") || file.endsWith(".glb")) QCOMPARE(l2.names, labels.names);
    }
  }

  // ---- PLY ------------------------------------------------------------------------------------
  void plyFixtures_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<std::vector<int>>("labels");
    QTest::addColumn<bool>("colours");
    QTest::newRow("big-endian, props before list, unknown elements")
        << "cube_be.ply" << std::vector<int>{-1, 0, 1, 2, 3, 4} << true;
    QTest::newRow("little-endian, int8/int16 list, ushort label")
        << "cube_le.ply" << std::vector<int>{0, 1, 2, 0, 1, 2} << false;
    QTest::newRow("ascii CRLF, face element first, float indices")
        << "cube_ascii_crlf.ply" << std::vector<int>{0, 1, 2, 3, 4, 5} << false;
  }
  void plyFixtures() {
    QFETCH(QString, file);
    QFETCH(std::vector<int>, labels);
    QFETCH(bool, colours);
    const MeshFile m = readMeshFile(test::testData() / "io" / file.toStdString());
    QCOMPARE(m.mesh.numVertices(), 8);
    QCOMPARE(m.mesh.numPolygons(), 6);
    QCOMPARE(m.mesh.numFaces(), 12);
    QCOMPARE(m.mesh.totalArea(), 6.0);  // unit cube
    QVERIFY(m.mesh.vertex(6) == Eigen::Vector3d(1, 1, 1));
    QVERIFY(m.mesh.faces().row(0) == Eigen::RowVector3i(0, 3, 2));
    QVERIFY(m.mesh.faces().row(1) == Eigen::RowVector3i(0, 2, 1));
    QCOMPARE(m.polygonLabels, labels);
    if (colours) {
      QCOMPARE(m.vertexColours.size(), std::size_t(8));
      QCOMPARE(m.vertexColours[3], (Rgb{30, 60, 90}));
      QCOMPARE(m.polygonColours.size(), std::size_t(6));
      QCOMPARE(m.polygonColours[2], (Rgb{102, 50, 198}));
    } else {
      QVERIFY(m.vertexColours.empty());
      QVERIFY(m.polygonColours.empty());
    }
    // Per-face labels follow the fan triangulation.
    const Labeling l = labelingFromPolygons(m.mesh, m.polygonLabels, m.labelNames, "x");
    for (int f = 0; f < 12; ++f)
      QCOMPARE(l.faceLabels[static_cast<std::size_t>(f)], labels[static_cast<std::size_t>(f / 2)]);
  }

  // Every combination of encoding and list count/index type reads the same tetrahedron.
  void plyListTypes_data() {
    QTest::addColumn<QString>("format");
    QTest::addColumn<QString>("countType");
    QTest::addColumn<QString>("indexType");
    QTest::addColumn<QString>("colourType");
    const char* formats[] = {"ascii", "binary_little_endian", "binary_big_endian"};
    const char* counts[] = {"uchar", "char", "ushort", "short", "uint", "int", "uint8", "int32", "float"};
    const char* indices[] = {"int",   "uint",   "uchar", "char",   "short",  "ushort",
                             "float", "double", "int8",  "uint16", "float32"};
    int i = 0;
    for (const char* f : formats)
      for (const char* c : counts)
        for (const char* x : indices) {
          const char* colour = (i++ % 3 == 0) ? "float" : "uchar";
          QTest::newRow(qPrintable(QString("%1 %2 %3 %4").arg(f, c, x, colour))) << f << c << x << colour;
        }
  }
  void plyListTypes() {
    QFETCH(QString, format);
    QFETCH(QString, countType);
    QFETCH(QString, indexType);
    QFETCH(QString, colourType);
    const std::string data =
        makeTetraPly(format.toStdString(), countType.toStdString(), indexType.toStdString(), colourType.toStdString());
    const PolygonSoup soup = parsePly(data, "tetra.ply");
    const Mesh m = toMesh(soup);
    QCOMPARE(m.numVertices(), 4);
    QCOMPARE(m.numFaces(), 4);
    QVERIFY(m.vertex(3) == Eigen::Vector3d(0, 0, 1));
    QVERIFY(m.faces().row(2) == Eigen::RowVector3i(1, 2, 3));
    QVERIFY(m.boundaryLoops().empty());  // closed: the indices are right
    QCOMPARE(soup.polygonLabels, (std::vector<int>{-1, 0, 1, 2}));
    QCOMPARE(soup.polygonColours.size(), std::size_t(4));
    if (colourType == "uchar")
      QCOMPARE(soup.polygonColours[3], (Rgb{120, 121, 122}));
    else
      QCOMPARE(soup.polygonColours[3], (Rgb{96, 128, 159}));  // (3..5)/8 * 255, rounded
  }

  // Float colours that are NaN or out of 0..1 clamp instead of being undefined behaviour (found
  // by fuzz_ply).
  void plyFloatColourClamp() {
    std::string h =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nproperty float red\nproperty float green\nproperty float blue\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float v[3][6] = {{0, 0, 0, nan, 2.0f, 0.5f}, {1, 0, 0, -1.0f, 1e30f, 0.0f}, {0, 1, 0, 1.0f, 0.25f, -0.0f}};
    for (const auto& row : v)
      for (float x : row) putPlyValue(h, "float", x, true, false);
    putPlyValue(h, "uchar", 3, true, false);
    for (int i = 0; i < 3; ++i) putPlyValue(h, "int", i, true, false);
    const PolygonSoup soup = parsePly(h, "c.ply");
    QCOMPARE(soup.vertexColours.size(), std::size_t(3));
    QCOMPARE(soup.vertexColours[0], (Rgb{0, 255, 128}));
    QCOMPARE(soup.vertexColours[1], (Rgb{0, 255, 0}));
    QCOMPARE(soup.vertexColours[2], (Rgb{255, 64, 0}));
  }

  // A face element with both a 'label' and a 'segment' property gives one label per face, the first property's (two
  // per face broke the one-label-per-polygon invariant; found by fuzz_ply).
  void plyTwoFaceLabelProperties() {
    for (bool binary : {false, true}) {
      std::string h = std::string("ply\nformat ") + (binary ? "binary_little_endian" : "ascii") +
                      " 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                      "element face 2\nproperty int label\nproperty int segment\n"
                      "property list uchar int vertex_indices\nend_header\n";
      const float v[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
      for (const auto& row : v)
        for (float x : row) putPlyValue(h, "float", x, binary, false);
      for (int f = 0; f < 2; ++f) {
        putPlyValue(h, "int", 4 + f, binary, false);  // label
        putPlyValue(h, "int", 7, binary, false);      // segment
        putPlyValue(h, "uchar", 3, binary, false);
        for (int i = 0; i < 3; ++i) putPlyValue(h, "int", f == 0 ? i : 2 - i, binary, false);
      }
      const PolygonSoup soup = parsePly(h, "two_labels.ply");
      QCOMPARE(soup.numPolygons(), std::size_t(2));
      QCOMPARE(soup.polygonLabels, (std::vector<int>{4, 5}));
    }
  }

  // Two properties of one role (red and diffuse_red): the first is read, as for labels and index lists; the colours
  // are kept, not dropped because four colour properties were counted.
  void plyTwoRedPropertiesKeepTheColours() {
    const std::string h =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar diffuse_red\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0 10 20 30 99\n1 0 0 11 21 31 99\n0 1 0 12 22 32 99\n3 0 1 2\n";
    const PolygonSoup soup = parsePly(h, "two_reds.ply");
    QCOMPARE(soup.vertexColours.size(), std::size_t(3));
    QCOMPARE(soup.vertexColours[0], (Rgb{10, 20, 30}));
    QCOMPARE(soup.vertexColours[2], (Rgb{12, 22, 32}));
  }

  // The binary writer reads back identically to the ASCII writer (same header, same values).
  void plyBinaryMatchesAscii() {
    const Mesh mesh = makeGrid(3, 4, false);
    MeshWriteOptions o;
    o.binary = false;
    const PolygonSoup a = parsePly(writeMeshToString(mesh, MeshFormat::Ply, o), "a");
    o.binary = true;
    const std::string bin = writeMeshToString(mesh, MeshFormat::Ply, o);
    QVERIFY(bin.find("binary_little_endian") != std::string::npos);
    const PolygonSoup b = parsePly(bin, "b");
    QCOMPARE(a.positions, b.positions);
    QCOMPARE(a.polygonIndices, b.polygonIndices);
    QCOMPARE(a.polygonOffsets, b.polygonOffsets);
  }

  // ---- OFF ------------------------------------------------------------------------------------
  void offVariants_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("vertices");
    QTest::addColumn<int>("faces");
    QTest::newRow("glued header") << "OFF4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n" << 4 << 2;
    QTest::newRow("comments and blank lines")
        << "# c\n\nOFF # x\n\n# n\n4 2 0\n0 0 0 # v0\n\n1 0 0\n1 1 0\n0 1 0\n# f\n3 0 1 2\n\n3 0 2 3\n"
        << 4 << 2;
    QTest::newRow("COFF")
        << "COFF\n4 2 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n1 1 0 0 0 255 255\n0 1 0 9 9 9 255\n3 0 1 2\n3 0 2 3\n"
        << 4 << 2;
    QTest::newRow("NOFF") << "NOFF\n4 2 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n1 1 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n3 0 2 3\n"
                          << 4 << 2;
    QTest::newRow("quad + pentagon")
        << "OFF\n6 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0.5 0\n2 2 0\n4 0 1 2 3\n5 1 4 5 2 0\n"
        << 6 << 5;
    QTest::newRow("no edge count, CRLF") << "OFF\r\n3 1\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n" << 3 << 1;
  }
  void offVariants() {
    QFETCH(QString, text);
    QFETCH(int, vertices);
    QFETCH(int, faces);
    const Mesh m = toMesh(parseOff(text.toStdString(), "v.off"));
    QCOMPARE(m.numVertices(), vertices);
    QCOMPARE(m.numFaces(), faces);
    QVERIFY(m.vertex(1) == Eigen::Vector3d(1, 0, 0));
  }

  // Polygons are fan-triangulated (v0 v1 v2, v0 v2 v3, ...) and faceToPolygon maps back.
  void fanTriangulation() {
    const std::string off = "OFF\n6 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0.5 0\n2 2 0\n4 0 1 2 3\n3 1 4 2\n5 1 4 5 2 0\n";
    const Mesh m = toMesh(parseOff(off, "fan.off"));
    QCOMPARE(m.numPolygons(), 3);
    QCOMPARE(m.faceToPolygon(), (std::vector<int>{0, 0, 1, 2, 2, 2}));
    QVERIFY(m.faces().row(1) == Eigen::RowVector3i(0, 2, 3));
    QVERIFY(m.faces().row(2) == Eigen::RowVector3i(1, 4, 2));
    QVERIFY(m.faces().row(5) == Eigen::RowVector3i(1, 2, 0));
    // The same polygons through OBJ and PLY give the same triangles.
    const std::string obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0.5 0\nv 2 2 0\nf 1 2 3 4\nf 2 5 3\nf 2 5 6 3 1\n";
    QVERIFY(toMesh(parseObj(obj, "fan.obj")).faces() == m.faces());
    const std::string ply =
        "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 3\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0.5 0\n2 2 0\n4 0 1 2 3\n3 1 4 2\n5 1 4 5 2 0\n";
    const Mesh p = toMesh(parsePly(ply, "fan.ply"));
    QVERIFY(p.faces() == m.faces());
    QCOMPARE(p.faceToPolygon(), m.faceToPolygon());
  }

  // ---- OBJ ------------------------------------------------------------------------------------
  void objForms_data() {
    QTest::addColumn<QString>("faceLines");
    QTest::newRow("plain") << "f 1 2 3\nf 1 3 4\n";
    QTest::newRow("v/vt") << "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n";
    QTest::newRow("v/vt/vn") << "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
    QTest::newRow("v//vn") << "f 1//1 2//1 3//1\nf 1//1 3//1 4//1\n";
    QTest::newRow("negative") << "f -4 -3 -2\nf -4/-4 -2/-2/-1 -1//-1\n";
    QTest::newRow("mixed, tabs, comment") << "f\t1/1\t-3//1 3 # tri\nf -4 3/3/1 4\n";
  }
  void objForms() {
    QFETCH(QString, faceLines);
    const std::string text =
        "# test\nmtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0 1.0\nv 0 1 0 0.5 0.5 0.5\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nusemtl m\ns off\nl 1 2\n" +
        faceLines.toStdString();
    const PolygonSoup soup = parseObj(text, "forms.obj");
    QVERIFY(soup.polygonLabels.empty());  // no groups: no labels
    const Mesh m = toMesh(soup);
    QCOMPARE(m.numVertices(), 4);
    QCOMPARE(m.numFaces(), 2);
    QVERIFY(m.faces().row(0) == Eigen::RowVector3i(0, 1, 2));
    QVERIFY(m.faces().row(1) == Eigen::RowVector3i(0, 2, 3));
  }

  // Negative indices are relative to the vertices defined so far, not to the file's total.
  void objRelativeIndicesInterleaved() {
    const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nv 6 5 5\nf -4 -2 -1\n";
    const Mesh m = toMesh(parseObj(text, "rel.obj"));
    QVERIFY(m.faces().row(0) == Eigen::RowVector3i(0, 1, 2));
    QVERIFY(m.faces().row(1) == Eigen::RowVector3i(1, 3, 4));
  }

  void objGroups() {
    const std::string text =
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\ng seat\nf 1 3 4\no back rest\nf 1 2 4\n"
        "g seat\nf 2 3 4\ng\nf 1 2 3 4\ng back rest # again\nf 4 3 2\n";
    const PolygonSoup soup = parseObj(text, "groups.obj");
    QCOMPARE(soup.polygonLabels, (std::vector<int>{-1, 0, 1, 0, -1, 1}));
    QCOMPARE(soup.labelNames, (std::vector<std::string>{"seat", "back rest"}));
    const Mesh m = toMesh(soup);
    const Labeling l = labelingFromPolygons(m, soup.polygonLabels, soup.labelNames, "groups.obj");
    QCOMPARE(l.faceLabels, (std::vector<int>{-1, 0, 1, 0, -1, -1, 1}));  // the quad's two triangles
  }

  // ---- STL ------------------------------------------------------------------------------------
  void stlBinaryWithSolidHeader() {
    const MeshFile m = readMeshFile(test::testData() / "io" / "cube_solid_header.stl");
    QCOMPARE(m.mesh.numFaces(), 12);
    QCOMPARE(m.mesh.numVertices(), 8);  // corners welded
    QCOMPARE(m.mesh.totalArea(), 6.0);
    QCOMPARE(m.mesh.numComponents(), 1);
    QVERIFY(m.mesh.boundaryLoops().empty());  // welded into a closed surface
  }

  void stlWeldTolerance_data() {
    QTest::addColumn<double>("tolerance");
    QTest::addColumn<int>("vertices");
    QTest::newRow("exact") << 0.0 << 6;
    QTest::newRow("1e-5 merges the 1e-7 gap") << 1e-5 << 4;
    QTest::newRow("1e-9 keeps it") << 1e-9 << 6;
  }
  void stlWeldTolerance() {
    QFETCH(double, tolerance);
    QFETCH(int, vertices);
    // Two triangles sharing an edge whose second copy is moved by 1e-7.
    const std::string text =
        "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nendloop\nendfacet\n"
        "facet normal 0 0 1\nouter loop\nvertex 0.0000001 0 0\nvertex 1 1.0000001 0\nvertex 0 1 0\nendloop\nendfacet\n"
        "endsolid s\n";
    const Mesh m = toMesh(parseStl(text, "weld.stl", tolerance));
    QCOMPARE(m.numVertices(), vertices);
    QCOMPARE(m.numFaces(), 2);
    if (vertices == 4) {
      QCOMPARE(m.faces()(1, 0), 0);  // the lower id (first appearance) wins
      QCOMPARE(m.faces()(1, 1), 2);
      QCOMPARE(m.adjacency().degree(0), 1);
    }
  }

  // Welding a large mesh with a tolerance equals exact welding when the tolerance is far below
  // the edge length, and -0.0 and 0.0 weld together.
  void stlWeldLarge() {
    const Mesh mesh = makeGrid(60, 80, true);
    MeshWriteOptions o;
    const std::string bin = writeMeshToString(mesh, MeshFormat::Stl, o);
    QCOMPARE(bin.size(), std::size_t(84 + 50 * mesh.numFaces()));
    QVERIFY(bin.compare(0, 5, "solid") != 0);
    const Mesh exact = toMesh(parseStl(bin, "big.stl", 0.0));
    const Mesh tol = toMesh(parseStl(bin, "big.stl", 1e-4));
    QCOMPARE(exact.numVertices(), mesh.numVertices());
    QVERIFY(tol.faces() == exact.faces());
    const std::string signedZero =
        "solid z\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
        "facet normal 0 0 1\nouter loop\nvertex -0 -0.0 0\nvertex 0 -1 0\nvertex 1 0 -0\nendloop\nendfacet\nendsolid\n";
    QCOMPARE(toMesh(parseStl(signedZero, "z.stl")).numVertices(), 4);
  }

  // A triangle soup (no corner shared) has 6x the vertices the welder's table is sized for
  // (faces / 2): the table must grow, in both modes, and keep what it held. Each triangle comes
  // again later, reversed, and must find its three vertices after the growths.
  void stlTriangleSoupGrowsTheWeldTable() {
    const int n = 3000;
    Mesh::Vertices V(3 * n, 3);
    Mesh::Faces F(2 * n, 3);
    for (int i = 0; i < n; ++i) {
      const double x = 0.5 * i;  // exact in float
      V.row(3 * i) << x, 0, 0;
      V.row(3 * i + 1) << x, 1, 0;
      V.row(3 * i + 2) << x, 0, 1;
      F.row(i) << 3 * i, 3 * i + 1, 3 * i + 2;
      F.row(n + i) << 3 * i, 3 * i + 2, 3 * i + 1;
    }
    const Mesh soup(V, F, {}, "soup");
    const std::string bin = writeMeshToString(soup, MeshFormat::Stl, MeshWriteOptions{});
    for (double tol : {0.0, 1e-4}) {
      const Mesh back = toMesh(parseStl(bin, "soup.stl", tol));
      QCOMPARE(back.numVertices(), 3 * n);
      QVERIFY(back.faces() == F);
      QVERIFY(back.vertices() == V);
    }
  }

  void stlMultipleSolidsAndCase() {
    const std::string text =
        "solid a\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 1 0 0\nVERTEX 0 1 "
        "0\nENDLOOP\nENDFACET\nENDSOLID a\n"
        "solid b\nfacet normal 0 0 1\nouter loop\nvertex 0 0 1\nvertex 1 0 1\nvertex 0 1 "
        "1\nendloop\nendfacet\nendsolid b\n";
    const Mesh m = toMesh(parseStl(text, "two.stl"));
    QCOMPARE(m.numFaces(), 2);
    QCOMPARE(m.numVertices(), 6);
  }

  // ---- malformed input ------------------------------------------------------------------------
  void malformed_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("problem");
    QTest::addColumn<int>("line");  // expected line; 0 = binary (byte offset given); -1 = none checked
    auto row = [](const char* f, const char* p, int line) { QTest::newRow(f) << f << p << line; };
    row("off_no_header.off", "missing OFF header", 1);
    row("off_truncated_vertices.off", "file ends after 2 of 4 vertices", -1);
    row("off_truncated_faces.off", "file ends after 1 of 2 faces", -1);
    row("off_bad_number.off", "expected a number", 4);
    row("off_nan.off", "not finite", 4);
    row("off_inf.off", "not finite", 4);
    row("off_index_range.off", "refers to vertex 3", 6);
    row("off_negative_index.off", "refers to vertex -1", 6);
    row("off_huge_count.off", "header claims 1000000000000 vertices", -1);
    row("off_two_corners.off", "has 2 corners", 6);
    row("off_short_face.off", "ends after 2 of 3 indices", 6);
    row("obj_bad_number.obj", "expected a number", 2);
    row("obj_nan.obj", "not finite", 2);
    row("obj_index_zero.obj", "vertex index 0", 4);
    row("obj_index_range.obj", "refers to vertex 4", 4);
    row("obj_relative_range.obj", "reaches before the first vertex", 4);
    row("obj_two_corners.obj", "has 2 corners", 3);
    row("obj_short_vertex.obj", "needs 3 coordinates", 1);
    row("obj_bad_corner.obj", "expected an integer", 4);
    row("obj_garbage.obj", "not an OBJ statement", 2);
    row("ply_no_magic.ply", "missing 'ply' magic", 1);
    row("ply_unknown_format.ply", "unknown PLY format", 2);
    row("ply_unknown_header_line.ply", "unknown PLY header line", 3);
    row("ply_unknown_type.ply", "unknown property type", 4);
    row("ply_no_end_header.ply", "no end_header", -1);
    row("ply_no_format.ply", "no format line", -1);
    row("ply_huge_count.ply", "header claims 1000000000000", -1);
    row("ply_no_face.ply", "no face element", -1);
    row("ply_no_xyz.ply", "lacks an x, y or z", 3);
    row("ply_truncated_binary.ply", "file ends inside", 0);
    row("ply_truncated_ascii.ply", "file ends while reading", -1);
    row("ply_index_range.ply", "refers to vertex 3", 0);
    row("ply_negative_index.ply", "refers to vertex -1", 13);
    row("ply_two_corners.ply", "has 2 corners", 0);
    row("ply_nan_binary.ply", "non-finite coordinate", 0);
    row("ply_ascii_bad_number.ply", "expected a number", 11);
    row("ply_ascii_inf.ply", "not finite", 11);
    row("ply_uchar_out_of_range.ply", "out of range", 13);
    row("ply_bad_label.ply", "has label -7", 14);
    row("ply_huge_list.ply", "file ends inside a face's index list", 0);
    row("stl_short.stl", "neither an ASCII STL", -1);
    row("stl_truncated_binary.stl", "claims 12 triangles", 0);
    row("stl_huge_count.stl", "claims 4000000000 triangles", 0);
    row("stl_nan_binary.stl", "non-finite coordinate", 0);
    row("stl_ascii_truncated.stl", "file ends inside a facet", -1);
    row("stl_ascii_bad_number.stl", "expected a number", 6);
    row("stl_ascii_two_vertices.stl", "facet has 2 vertices", 6);
    row("stl_ascii_bad_keyword.stl", "expected 'outer'", 3);
    row("stl_ascii_no_endsolid.stl", "no endsolid", -1);
  }
  void malformed() {
    QFETCH(QString, file);
    QFETCH(QString, problem);
    QFETCH(int, line);
    const fs::path path = test::testData() / "malformed" / file.toStdString();
    QVERIFY2(fs::file_size(path) < 1024, "malformed fixtures stay tiny");
    const IoError e = expectIoError([&] { readMeshFile(path); }, file, problem);
    if (QTest::currentTestFailed()) return;
    if (line > 0) QCOMPARE(e.line(), std::int64_t(line));
    if (line == 0) {
      QVERIFY(e.byte() >= 0);
      QVERIFY(e.byte() <= static_cast<std::int64_t>(fs::file_size(path)));
    }
    // The in-memory parser gives the same error.
    const std::string data = slurp(path);
    expectIoError([&] { parseMeshBuffer(data, meshFormatFromPath(path), file.toStdString()); }, file, problem);
  }

  // Every prefix of valid files either parses or throws IoError (no crash, no other exception).
  void truncatedPrefixes_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("cube_be.ply") << "cube_be.ply";
    QTest::newRow("cube_le.ply") << "cube_le.ply";
    QTest::newRow("cube_ascii_crlf.ply") << "cube_ascii_crlf.ply";
    QTest::newRow("cube_solid_header.stl") << "cube_solid_header.stl";
  }
  void truncatedPrefixes() {
    QFETCH(QString, file);
    const fs::path path = test::testData() / "io" / file.toStdString();
    const std::string data = slurp(path);
    const MeshFormat format = meshFormatFromPath(path);
    int failures = 0;
    for (std::size_t n = 0; n < data.size(); ++n) {
      try {
        parseMeshBuffer(std::string_view(data).substr(0, n), format, "prefix");
      } catch (const IoError&) {
        ++failures;
      }
    }
    // A binary file cut anywhere is incomplete; an ASCII file can only end early at a newline
    // of the last record, which parsePly accepts for the trailing CRLF alone.
    QVERIFY(failures >= static_cast<int>(data.size()) - 2);
  }

  // The fuzz seed corpora (including regression inputs that once crashed a sanitizer build)
  // parse or fail with a partscope::Error in the ordinary build too.
  void fuzzCorpusReplay() {
    const fs::path corpus = test::testData().parent_path().parent_path() / "fuzz" / "corpus";
    if (!fs::is_directory(corpus)) QSKIP("fuzz/corpus not found");
    int files = 0;
    for (const char* format : {"off", "obj", "ply", "stl", "gltf"}) {
      for (const auto& e : fs::directory_iterator(corpus / format)) {
        const std::string data = slurp(e.path());
        const MeshFormat f = meshFormatFromPath(fs::path(std::string("x.") + format));
        try {
          const PolygonSoup soup = parseMeshBuffer(data, f, e.path().string());
          (void)toMesh(soup);
        } catch (const Error&) {
        }
        ++files;
      }
    }
    QVERIFY(files >= 10);
  }

  void writerRejectsMismatchedLabels() {
    const Mesh mesh = makeGrid(2, 2, true);
    std::vector<int> labels(3, 0);
    MeshWriteOptions o;
    o.faceLabels = &labels;
    QVERIFY_THROWS_EXCEPTION(IoError, writeMeshToString(mesh, MeshFormat::Ply, o));
  }
};

QTEST_GUILESS_MAIN(TestIoFormats)
#include "test_io_formats.moc"
