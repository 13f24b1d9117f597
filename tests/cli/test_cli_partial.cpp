// partscope-cli partial / eval partial / eval retrieval (thesis chapter 5), run as a subprocess:
// the match file, ground-truth errors, bad input, and the JSON of both evaluations.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>

#include "cli_test_support.h"
#include "mesh/mesh_io.h"
#include "test_support.h"

using namespace partscope;

namespace {
using test::CliRun;
using test::runCli;
QString octopus(const char* id) {
  return QString::fromStdString((test::examples() / "octopus" / (std::string(id) + ".off")).string());
}
bool haveOctopus() { return std::filesystem::is_regular_file(test::examples() / "octopus" / "124.off"); }
QJsonObject parse(const QByteArray& bytes) {
  QJsonParseError e;
  const QJsonObject o = QJsonDocument::fromJson(bytes, &e).object();
  return e.error == QJsonParseError::NoError ? o : QJsonObject();
}
}  // namespace

class TestCliPartial : public QObject {
  Q_OBJECT
  QTemporaryDir m_dir;

 private slots:
  void partialWritesMatchesAndErrors() {
    if (!haveOctopus()) QSKIP("examples/octopus not found");
    const Mesh a = readMesh(octopus("124").toStdString());
    // Self-match with the identity as ground truth: every error is 0.
    QByteArray identity;
    for (int v = 0; v < a.numVertices(); ++v) identity += QByteArray::number(v) + "\n";
    QVERIFY(test::writeWholeFile(m_dir.filePath("id.txt"), identity));
    const QString out = m_dir.filePath("self.json");
    const CliRun r = runCli({"partial", octopus("124"), octopus("124"), "--out", out, "--features", "20", "--truth",
                             m_dir.filePath("id.txt")});
    QVERIFY2(r.code == 0, r.err.constData());
    const QJsonObject j = parse(test::readWholeFile(out));
    QCOMPARE(j["features_a"].toArray().size(), 20);
    const QJsonArray m = j["matches"].toArray();
    QVERIFY(m.size() >= 5);
    for (const auto& v : m) {
      const QJsonObject e = v.toObject();
      QCOMPARE(e["face_a"].toInt(), e["face_b"].toInt());
      QCOMPARE(e["error"].toDouble(), 0.0);
    }
    QCOMPARE(j["summary"].toObject()["mean_error"].toDouble(), 0.0);
    // Two different shapes, geodesic-map descriptor: faces in range.
    const Mesh b = readMesh(octopus("125").toStdString());
    const CliRun g = runCli({"partial", octopus("124"), octopus("125"), "--out", m_dir.filePath("g.json"),
                             "--descriptor", "geodesic", "--extent", "0.6", "--features", "12"});
    QVERIFY2(g.code == 0, g.err.constData());
    for (const auto& v : parse(test::readWholeFile(m_dir.filePath("g.json")))["matches"].toArray()) {
      QVERIFY(v.toObject()["face_a"].toInt() < a.numFaces());
      QVERIFY(v.toObject()["face_b"].toInt() < b.numFaces());
    }
  }

  void badInputExitsOne() {
    if (!haveOctopus()) QSKIP("examples/octopus not found");
    QVERIFY(test::writeWholeFile(m_dir.filePath("short.txt"), "0\n1\n2\n"));
    const QString out = m_dir.filePath("bad.json");
    CliRun r =
        runCli({"partial", octopus("124"), octopus("125"), "--out", out, "--truth", m_dir.filePath("short.txt")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("short.txt") && r.err.contains("entries"), r.err.constData());
    QVERIFY(!QFile::exists(out));  // nothing written on error
    QVERIFY(test::writeWholeFile(m_dir.filePath("word.txt"), "0\nseven\n"));
    r = runCli({"partial", octopus("124"), octopus("125"), "--out", out, "--truth", m_dir.filePath("word.txt")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("word.txt") && r.err.contains("seven"), r.err.constData());
    // A fraction is not a vertex id (it used to read as its whole part).
    QVERIFY(test::writeWholeFile(m_dir.filePath("fraction.txt"), "0\n1.5\n"));
    r = runCli({"partial", octopus("124"), octopus("125"), "--out", out, "--truth", m_dir.filePath("fraction.txt")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("fraction.txt") && r.err.contains("not a vertex id: '1.5'"), r.err.constData());
    r = runCli({"partial", octopus("124"), octopus("125"), "--out", out, "--features", "99999999999"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--features expects an integer between"), r.err.constData());
    r = runCli({"partial", octopus("124"), octopus("125")});
    QCOMPARE(r.code, 1);
    QVERIFY(r.err.contains("--out"));
    r = runCli({"partial", octopus("124"), octopus("125"), "--out", out, "--descriptor", "heat"});
    QCOMPARE(r.code, 1);
    QVERIFY(r.err.contains("--descriptor"));
    r = runCli({"partial", octopus("124"), m_dir.filePath("missing.off"), "--out", out});
    QCOMPARE(r.code, 1);
    QVERIFY(r.err.contains("missing.off"));
    // --out onto the --truth file: refused, the file untouched.
    r = runCli({"partial", octopus("124"), octopus("125"), "--out", m_dir.filePath("word.txt"), "--truth",
                m_dir.filePath("word.txt")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("is an input of this command"), r.err.constData());
    QCOMPARE(test::readWholeFile(m_dir.filePath("word.txt")), QByteArray("0\nseven\n"));
  }

  void evalPartialJson() {
    PARTSCOPE_REQUIRE_SHARED_DATA();
    const CliRun r = runCli({"eval", "partial", "--data",
                             QString::fromStdString((test::sharedData() / "misc" / "tosca-pyfm").string()), "--pairs",
                             "1", "--features", "15", "--json", "--csv", m_dir.filePath("curves.csv"), "--svg",
                             m_dir.filePath("curves.svg")});
    QVERIFY2(r.code == 0, r.err.constData());
    const QJsonObject j = parse(r.out);
    QCOMPARE(j["pairs"].toInt(), 1);
    for (const char* set : {"complete", "cut"}) {
      const QJsonObject s = j["results"].toObject()[set].toObject();
      QCOMPARE(s.size(), 6);  // bilateral + geodesic maps at 5 scales
      const QJsonObject b = s["bilateral"].toObject();
      QVERIFY(b["matches"].toInt() > 0);
      QVERIFY(b["mean_error"].toDouble() >= 0.0 && b["mean_error"].toDouble() < 2.0);
      const double within = b["fraction_within"].toObject()["0.50"].toDouble();
      QVERIFY(within >= 0.0 && within <= 1.0);
    }
    // The curves: a header and 61 thresholds, 12 columns of percentages that never decrease.
    const QList<QByteArray> rows = test::readWholeFile(m_dir.filePath("curves.csv")).trimmed().split('\n');
    QCOMPARE(rows.size(), 62);
    QVERIFY(rows[0].startsWith("error,\"complete: bilateral\""));
    std::vector<double> previous(12, -1.0);
    for (int k = 1; k < rows.size(); ++k) {
      const QList<QByteArray> cells = rows[k].split(',');
      QCOMPARE(cells.size(), 13);
      for (int c = 0; c < 12; ++c) {
        const double v = cells[c + 1].toDouble();
        QVERIFY(v >= previous[static_cast<std::size_t>(c)] && v <= 100.0);
        previous[static_cast<std::size_t>(c)] = v;
      }
    }
    QVERIFY(test::readWholeFile(m_dir.filePath("curves.svg")).contains("<polyline"));
  }

  void evalRetrievalJson() {
    if (!haveOctopus()) QSKIP("examples not found");
    const CliRun r = runCli({"eval", "retrieval", QString::fromStdString(test::examples().string()), "--per-class", "2",
                             "--features", "6", "--json"});
    QVERIFY2(r.code == 0, r.err.constData());
    const QJsonObject j = parse(r.out);
    QCOMPARE(j["shapes"].toInt(), 4);  // 2 glasses + 2 octopuses
    for (const char* m : {"bilateral", "geodesic map 100%"})
      for (const char* kind : {"complete", "cut"}) {
        const QJsonObject k = j["results"].toObject()[m].toObject()[kind].toObject();
        for (const char* key : {"top3_hit_rate", "top5_hit_rate", "first_tier"}) {
          const double v = k[key].toDouble(-1.0);
          QVERIFY2(v >= 0.0 && v <= 100.0, key);
        }
        // 3 other shapes: top-3 covers them all, so every query hits its class.
        QCOMPARE(k["top3_hit_rate"].toDouble(), 100.0);
      }
  }
};

QTEST_GUILESS_MAIN(TestCliPartial)
#include "test_cli_partial.moc"
