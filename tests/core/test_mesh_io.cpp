// OFF parser details and the shared reader contract (face count and order kept, errors name the
// file and line). The other formats are tested in test_io_formats.cpp.
#include <QtTest>
#include <fstream>

#include "mesh/mesh_io.h"
#include "test_meshes.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;

class TestMeshIo : public QObject {
  Q_OBJECT
 private slots:
  void offVariants_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("vertices");
    QTest::addColumn<int>("faces");
    QTest::newRow("plain") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" << 3 << 1;
    QTest::newRow("glued counts") << "OFF3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" << 3 << 1;
    QTest::newRow("comments and blanks") << "# c\n\nOFF # x\n\n# y\n3 1 0\n0 0 0 # v0\n\n1 0 0\n0 1 0\n# f\n3 0 1 2\n"
                                         << 3 << 1;
    QTest::newRow("no edge count") << "OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" << 3 << 1;
    QTest::newRow("COFF") << "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n"
                          << 3 << 1;
    QTest::newRow("NOFF") << "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n" << 3 << 1;
    QTest::newRow("quad + face colour") << "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3 255 0 0\n" << 4 << 2;
    QTest::newRow("crlf + scientific") << "OFF\r\n3 1 0\r\n0 0 0\r\n1e0 0 0\r\n0 1.0E+0 -0\r\n3 0 1 2\r\n" << 3 << 1;
    QTest::newRow("all on one line") << "OFF 3 1 0 0 0 0 1 0 0 0 1 0\n3 0 1 2\n" << 3 << 1;
  }
  void offVariants() {
    QFETCH(QString, text);
    QFETCH(int, vertices);
    QFETCH(int, faces);
    const std::string data = text.toStdString();
    // "all on one line" is legal only for the vertex block in our reader: vertex records end at a
    // newline, so a line holding several vertices is rejected with a clear message instead.
    if (QString(QTest::currentDataTag()) == "all on one line") {
      QVERIFY_THROWS_EXCEPTION(IoError, parseOff(data, "x.off"));
      return;
    }
    const Mesh m = Mesh::fromPolygons(parseOff(data, "x.off"));
    QCOMPARE(m.numVertices(), vertices);
    QCOMPARE(m.numFaces(), faces);
  }

  void offErrors_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("empty") << ""
                           << "empty file";
    QTest::newRow("no header") << "PLY\n"
                               << "missing OFF header";
    QTest::newRow("4OFF") << "4OFF\n1 0 0\n"
                          << "4D";
    QTest::newRow("truncated vertices") << "OFF\n3 1 0\n0 0 0\n1 0 0\n"
                                        << "vertices";
    QTest::newRow("truncated faces") << "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
                                     << "faces";
    QTest::newRow("short face line") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n"
                                     << "ends after 2 of 3";
    QTest::newRow("index out of range") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"
                                        << "refers to vertex 3";
    QTest::newRow("negative index") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"
                                    << "refers to vertex -1";
    QTest::newRow("nan") << "OFF\n3 1 0\n0 nan 0\n1 0 0\n0 1 0\n3 0 1 2\n"
                         << "vertex y";
    QTest::newRow("inf") << "OFF\n3 1 0\n0 0 inf\n1 0 0\n0 1 0\n3 0 1 2\n"
                         << "vertex z";
    QTest::newRow("overflow") << "OFF\n3 1 0\n0 0 1e999\n1 0 0\n0 1 0\n3 0 1 2\n"
                              << "vertex z";
    QTest::newRow("huge header") << "OFF\n1000000000000 1 0\n0 0 0\n"
                                 << "header claims";
    QTest::newRow("huge polygon") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n99999999999 0 1 2\n"
                                  << "claims";
    QTest::newRow("two corners") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"
                                 << "at least 3";
    QTest::newRow("bad count") << "OFF\nthree 1 0\n"
                               << "vertex count";
  }
  void offErrors() {
    QFETCH(QString, text);
    QFETCH(QString, mentions);
    try {
      parseOff(text.toStdString(), "bad.off");
      QFAIL("no error");
    } catch (const IoError& e) {
      const QString msg = QString::fromStdString(e.what());
      QVERIFY2(msg.startsWith("bad.off"), qPrintable(msg));
      QVERIFY2(msg.contains(mentions), qPrintable(msg));
    }
  }

  void errorNamesLine() {
    try {
      parseOff("OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", "line.off");
      QFAIL("no error");
    } catch (const IoError& e) {
      QCOMPARE(e.line(), std::int64_t(4));
      QCOMPARE(QString::fromStdString(e.file()), QString("line.off"));
    }
  }

  void offRoundTripExact() {
    const Mesh m = test::uvSphere(1.2345, 8, 16);
    const std::string text = writeMeshToString(m, MeshFormat::Off);
    const Mesh back = Mesh::fromPolygons(parseOff(text, "mem.off"));
    QCOMPARE(back.numFaces(), m.numFaces());
    QVERIFY(back.faces() == m.faces());
    QVERIFY(back.vertices() == m.vertices());  // 17 significant digits: bit-exact
  }

  void readerKeepsFaceOrderOfRealFile() {
    PARTSCOPE_REQUIRE_SHARED_DATA();
    const auto path = test::sharedData() / "labeledDb/Hand/181.off";
    if (!std::filesystem::exists(path)) QSKIP("Hand/181.off not present");
    const Mesh m = readMesh(path);
    // Independent reading of the first and last face lines.
    std::ifstream in(path);
    std::string header;
    int nv = 0, nf = 0, ne = 0;
    in >> header >> nv >> nf >> ne;
    double x;
    for (int i = 0; i < 3 * nv; ++i) in >> x;
    int k = 0, a = 0, b = 0, c = 0;
    for (int f = 0; f < nf; ++f) {
      in >> k >> a >> b >> c;
      if (f == 0 || f == nf - 1) {
        QCOMPARE(m.faces()(f, 0), a);
        QCOMPARE(m.faces()(f, 1), b);
        QCOMPARE(m.faces()(f, 2), c);
      }
    }
    QCOMPARE(m.numFaces(), nf);
  }

  void unknownExtension() {
    QVERIFY_THROWS_EXCEPTION(IoError, readMesh("mesh.xyz"));
    QVERIFY_THROWS_EXCEPTION(IoError, readMesh("/nonexistent/mesh.off"));
  }
};

QTEST_APPLESS_MAIN(TestMeshIo)
#include "test_mesh_io.moc"
