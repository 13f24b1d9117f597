// partscope-cli info / convert / export / compare, run as a subprocess: exit codes, messages, outputs.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QtTest>

#include "eval/segmentation_metrics.h"
#include "mesh/boundary_smoothing.h"
#include "mesh/decimation.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "util/atomic_file.h"
#include "cli_test_support.h"
#include "label_test_support.h"
#include "test_meshes.h"
#include "test_support.h"

using namespace partscope;

namespace {
using test::CliRun;
using test::runCli;
QString example(const char* rel) { return QString::fromStdString((test::examples() / rel).string()); }
}  // namespace

class TestCliMesh : public QObject {
  Q_OBJECT
  QTemporaryDir m_dir;
  QString tmp(const QString& n) const { return m_dir.filePath(n); }

 private slots:
  void infoJson() {
    const CliRun r = runCli({"info", example("octopus/125.off"), "--json"});
    QCOMPARE(r.code, 0);
    const QJsonObject j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["faces"].toInt(), 2682);
    QCOMPARE(j["components"].toInt(), 1);
    QCOMPARE(j["non_manifold_edges"].toInt(), 0);
    const QJsonArray labels = j["labels"].toArray();
    QCOMPARE(labels.size(), 2);
    int faces = j["unlabelled_faces"].toInt();
    for (const auto& l : labels) faces += l.toObject()["faces"].toInt();
    QCOMPARE(faces, 2682);
  }

  // info counts each label's pieces and the pieces under 0.1% of the area (what clean-labels would
  // change), for one mesh and in a dataset check: the octopus's ground truth (body 1 piece, legs 3) with
  // 12 single-face specks inside its parts.
  void infoCountsPieces() {
    const Mesh mesh = readMesh(example("octopus/125.off").toStdString());
    const Labeling truth = readLabels(example("octopus/125_labels.txt").toStdString(), mesh);
    Labeling specked = truth;
    int small = 0;
    for (int f : test::speckSites(mesh, truth.faceLabels, 12, 11)) {
      specked.faceLabels[f] = 1 - truth.faceLabels[f];
      small += mesh.faceAreas()[f] < 0.001 * mesh.totalArea();
    }
    QVERIFY(small > 0);
    QDir().mkpath(tmp("pieces"));
    for (const char* f : {"124.off", "124_labels.txt", "125.off"})
      QVERIFY(QFile::copy(example((std::string("octopus/") + f).c_str()), tmp("pieces/") + f));
    writeLabels(tmp("pieces/125.json").toStdString(), mesh, specked);
    CliRun r = runCli({"info", tmp("pieces/125.off"), "--json"});
    QCOMPARE(r.code, 0);
    QJsonObject j = QJsonDocument::fromJson(r.out).object();
    int pieces = j["unlabelled_pieces"].toInt();
    for (const auto& l : j["labels"].toArray()) pieces += l.toObject()["pieces"].toInt();
    QCOMPARE(pieces, 4 + 12);
    QCOMPARE(j["small_pieces"].toInt(), small);
    r = runCli({"info", example("octopus/125.off"), "--json"});
    QCOMPARE(QJsonDocument::fromJson(r.out).object()["small_pieces"].toInt(), 0);
    r = runCli({"info", tmp("pieces")});
    QCOMPARE(r.code, 0);
    const QByteArray row = QByteArray::number(small) + (small == 1 ? " small piece" : " small pieces");
    QVERIFY2(r.out.contains("125.json (0.0%), " + row), r.out.constData());
    QVERIFY2(r.out.contains("1 labeling has pieces under 0.1% of the area"), r.out.constData());
  }

  void infoText() {
    const CliRun r = runCli({"info", example("octopus/125.off")});
    QCOMPARE(r.code, 0);
    QVERIFY(r.out.contains("faces (triangles):     2682"));
    QVERIFY(r.out.contains("leg"));
  }

  void infoFolderChecksADataset() {
    // Two labelled glasses, one without labels, one with an unusable label file, one truncated mesh, and
    // one that reads but has no face (every method skips it, so the check says so).
    QDir().mkpath(tmp("dataset"));
    for (const char* f : {"46.off", "46_labels.txt", "52.off", "52_labels.txt", "47.off", "53.off"})
      QVERIFY(QFile::copy(example((std::string("glasses/") + f).c_str()), tmp("dataset/") + f));
    QVERIFY(test::writeWholeFile(tmp("dataset/53.seg"), "0\n"));  // one label for thousands of faces
    QVERIFY(test::writeWholeFile(tmp("dataset/broken.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n"));
    QVERIFY(test::writeWholeFile(tmp("dataset/nofaces.off"), "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"));
    CliRun r = runCli({"info", tmp("dataset")});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("6 meshes, 5 readable, 2 with labels"), r.out.constData());
    QVERIFY2(r.out.contains("46_labels.txt (0.0%)"), r.out.constData());
    QVERIFY2(r.out.contains("unusable: ") && r.out.contains("53.seg"), r.out.constData());
    QVERIFY2(r.out.contains("broken.off"), r.out.constData());
    QVERIFY2(r.out.contains("middle                   1 of 2"), r.out.constData());  // only 52 has a bridge
    const QByteArray noFacesRow = r.out.mid(
        r.out.indexOf("  nofaces "), r.out.indexOf('\n', r.out.indexOf("  nofaces ")) - r.out.indexOf("  nofaces "));
    QVERIFY2(noFacesRow.simplified().startsWith("nofaces 0 0 0 0 0 unusable: no faces or zero area"),
             noFacesRow.constData());
    QVERIFY2(r.out.contains("3 shapes cannot be read, have no faces or have unusable labels"), r.out.constData());
    r = runCli({"info", tmp("dataset"), "--json"});
    QCOMPARE(r.code, 0);
    const QJsonObject j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["meshes"].toInt(), 6);
    QCOMPARE(j["labelled"].toInt(), 2);
    int unreadable = 0, faces46 = 0;
    for (const auto& v : j["shapes"].toArray()) {
      const QJsonObject s = v.toObject();
      unreadable += s["readable"].toBool() ? 0 : 1;
      if (s["name"].toString() == "46") {
        faces46 = s["faces"].toInt();
        QCOMPARE(s["unlabelled_area_percent"].toDouble(), 0.0);
      }
      if (s["name"].toString() == "53") QVERIFY(s["labels_error"].toString().contains("53.seg"));
      if (s["name"].toString() == "47") QVERIFY(s["labels_file"].isNull());
      if (s["name"].toString() == "nofaces") {
        QVERIFY(s["readable"].toBool());
        QVERIFY2(s["error"].toString().contains("no faces"), qPrintable(s["error"].toString()));
      }
      if (s["name"].toString() == "46") QVERIFY(!s.contains("error"));
    }
    QCOMPARE(unreadable, 1);
    QCOMPARE(faces46, 4784);
    QCOMPARE(j["vocabulary"].toArray().size(), 3);
    r = runCli({"info", tmp("dataset"), "--labels", example("glasses/52_labels.txt")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--labels goes with one mesh"), r.err.constData());
    QDir().mkpath(tmp("empty"));
    r = runCli({"info", tmp("empty")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("no meshes"), r.err.constData());
  }

  // Names with non-ASCII characters line up in the tables: printf's %-20s counts bytes, the CLI pads
  // by display columns (ü is one column in two bytes, each of 眼镜 two columns in three bytes).
  void tablesLineUpForNonAsciiNames() {
    QDir().mkpath(tmp("utf8"));
    QVERIFY(QFile::copy(example("glasses/47.off"), tmp("utf8/47.off")));
    QVERIFY(QFile::copy(example("glasses/47.off"), tmp("utf8/brille_ü.off")));
    QVERIFY(QFile::copy(example("glasses/47.off"), tmp("utf8/眼镜.off")));
    const CliRun r = runCli({"info", tmp("utf8")});
    QCOMPARE(r.code, 0);
    const QString out = QString::fromUtf8(r.out);
    const QString faces = QStringLiteral("     4052");  // %9d
    QVERIFY2(out.contains(QStringLiteral("  47") + QString(18 + 1, ' ') + faces), r.out.constData());
    QVERIFY2(out.contains(QStringLiteral("  brille_ü") + QString(12 + 1, ' ') + faces), r.out.constData());
    QVERIFY2(out.contains(QStringLiteral("  眼镜") + QString(16 + 1, ' ') + faces), r.out.constData());
  }

  void renameLabelsNamesAResult() {
    // A "result" for two glasses with anonymous names, one corrupt result file, a mesh without one.
    QDir().mkpath(tmp("rn_shapes"));
    QDir().mkpath(tmp("rn_result"));
    for (const char* id : {"46", "47", "52"})
      QVERIFY(QFile::copy(example((std::string("glasses/") + id + ".off").c_str()), tmp("rn_shapes/") + id + ".off"));
    for (const char* id : {"46", "47"}) {
      const Mesh m = readMesh((tmp("rn_shapes/") + id + ".off").toStdString());
      Labeling l = readLabels(test::examples() / "glasses" / (std::string(id) + "_labels.txt"), m);
      l.names = {"part0", "part1"};
      writeLabels((tmp("rn_result/") + id + ".json").toStdString(), m, l);
    }
    QVERIFY(test::writeWholeFile(tmp("rn_result/52.json"), "{\"format\": "));
    CliRun r = runCli({"rename-labels", tmp("rn_shapes"), tmp("rn_result"), "--map", "part0=lens", "--map",
                       "part1=skeleton", "--map", "part7=x", "--out", tmp("rn_out")});
    QVERIFY2(r.code == 0, r.err.constData());
    QVERIFY2(r.out.contains("renamed the labels of 2 result files"), r.out.constData());
    QVERIFY2(r.err.contains("52") && r.err.contains("skipped"), r.err.constData());
    QVERIFY2(r.err.contains("no result file has a label 'part7'"), r.err.constData());
    for (const char* id : {"46", "47"}) {
      const Mesh m = readMesh((tmp("rn_shapes/") + id + ".off").toStdString());
      const Labeling got = readLabels((tmp("rn_out/") + id + ".json").toStdString(), m);
      const Labeling truth = readLabels(test::examples() / "glasses" / (std::string(id) + "_labels.txt"), m);
      QCOMPARE(got.names, truth.names);  // lens, skeleton: the truth's own names again
      QCOMPARE(got.faceLabels, truth.faceLabels);
    }
    // The originals are untouched; the output may not be the result folder or the shapes folder.
    QVERIFY(readFileToString((tmp("rn_result/46.json")).toStdString()).find("part0") != std::string::npos);
    r = runCli({"rename-labels", tmp("rn_shapes"), tmp("rn_result"), "--map", "part0=a", "--out", tmp("rn_result")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--out is RESULTDIR"), r.err.constData());
    r = runCli({"rename-labels", tmp("rn_shapes"), tmp("rn_result"), "--map", "part0=a", "--out", tmp("rn_shapes")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("is the input folder"), r.err.constData());
    r = runCli({"rename-labels", tmp("rn_shapes"), tmp("rn_result"), "--map", "part0", "--out", tmp("rn_x")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--map needs OLD=NEW"), r.err.constData());
    r = runCli({"rename-labels", tmp("rn_shapes"), tmp("rn_result"), "--out", tmp("rn_x")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("at least one --map"), r.err.constData());
  }

  void badInputExitsOneNamingFile() {
    QFile f(tmp("broken.off"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("OFF\n3 1 0\n0 0 0\n1 0 0\n");
    f.close();
    CliRun r = runCli({"info", tmp("broken.off")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("broken.off"), r.err.constData());
    r = runCli({"info"});
    QCOMPARE(r.code, 1);
    QVERIFY(r.err.contains("usage"));
    r = runCli({"frobnicate"});
    QCOMPARE(r.code, 1);
    r = runCli({"info", example("octopus/125.off"), "--bogus", "1"});
    QCOMPARE(r.code, 1);
    QVERIFY(r.err.contains("--bogus"));
    r = runCli({"info", example("octopus/125.off"), "--labels", example("glasses/52_labels.txt")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("52_labels.txt"), r.err.constData());
  }

  void convertKeepsLabels() {
    const QString out = tmp("125.json");
    const CliRun r = runCli({"convert", example("octopus/125.off"), tmp("125.off"), "--labels",
                             example("octopus/125_labels.txt"), "--labels-out", out});
    QCOMPARE(r.code, 0);
    const Mesh a = readMesh(example("octopus/125.off").toStdString());
    const Mesh b = readMesh(tmp("125.off").toStdString());
    QVERIFY(a.faces() == b.faces());
    QVERIFY(a.vertices() == b.vertices());
    const Labeling la = readLabels(example("octopus/125_labels.txt").toStdString(), a);
    const Labeling lb = readLabels(out.toStdString(), b);
    QCOMPARE(la.faceLabels, lb.faceLabels);
    QCOMPARE(la.names, lb.names);
    // --labels-out onto OUT, onto an input, or without labels: refused before OUT is written.
    CliRun bad = runCli({"convert", example("octopus/125.off"), tmp("same.ply"), "--labels",
                         example("octopus/125_labels.txt"), "--labels-out", tmp("same.ply")});
    QCOMPARE(bad.code, 1);
    QVERIFY2(bad.err.contains("is OUT itself"), bad.err.constData());
    QVERIFY(!QFile::exists(tmp("same.ply")));
    const QString labelsCopy = tmp("125_copy_labels.txt");
    QVERIFY(QFile::copy(example("octopus/125_labels.txt"), labelsCopy));
    bad = runCli(
        {"convert", example("octopus/125.off"), tmp("other.ply"), "--labels", labelsCopy, "--labels-out", labelsCopy});
    QCOMPARE(bad.code, 1);
    QVERIFY2(bad.err.contains("is an input of this command"), bad.err.constData());
    QVERIFY(!QFile::exists(tmp("other.ply")));
    bad = runCli({"convert", example("octopus/125.off"), tmp("nolabels.ply"), "--labels-out", tmp("x.json")});
    QCOMPARE(bad.code, 1);
    QVERIFY(!QFile::exists(tmp("nolabels.ply")));
  }

  void exportPerLabel() {
    const CliRun r = runCli({"export", example("octopus/125.off"), example("octopus/125_labels.txt"), "--out",
                             tmp("parts"), "--per-label", "--format", "off"});
    QCOMPARE(r.code, 0);
    const QStringList files = QString::fromUtf8(r.out).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(files.size(), 2);
    int faces = 0;
    for (const QString& f : files) faces += readMesh(f.toStdString()).numFaces();
    QCOMPARE(faces, 2682);
    QCOMPARE(runCli({"export", example("octopus/125.off"), example("octopus/125_labels.txt")}).code, 1);  // no --out
  }
  void exportFolder() {
    // export DIR: both example octopuses in one run, one PLY each; unknown extra folders are refused.
    const CliRun r = runCli({"export", example("octopus"), "--out", tmp("octo_parts")});
    QVERIFY2(r.code == 0, r.err.constData());
    QVERIFY2(r.out.contains("exported 2 shapes (2 files)"), r.out.constData());
    QCOMPARE(readMesh(tmp("octo_parts/125.ply").toStdString()).numFaces(), 2682);
    QVERIFY(QFile::exists(tmp("octo_parts/124.ply")));
    // A folder with no label file for any mesh: exit 1, saying so.
    const CliRun none = runCli({"export", example("octopus"), tmp("octo_parts"), "--out", tmp("octo_none")});
    QCOMPARE(none.code, 1);
    QVERIFY2(none.err.contains("has a usable label file"), none.err.constData());
    QCOMPARE(runCli({"export", example("octopus"), tmp("a"), tmp("b"), "--out", tmp("c")}).code, 1);
  }
  // compare: a copy of the octopus labels with renamed, swapped ids and 200 faces moved to the
  // other label; the agreement is 1 - their area / the labelled area, found by the best matching.
  void compareReportsTheChangedArea() {
    const Mesh mesh = readMesh(example("octopus/125.off").toStdString());
    const Labeling truth = readLabels(example("octopus/125_labels.txt").toStdString(), mesh);
    QCOMPARE(truth.numLabels(), 2);
    const test::RelabelledCopy copy = test::swappedCopyWithMovedFaces(
        mesh, truth, [](int f, std::size_t movedSoFar) { return f % 13 == 0 && movedSoFar < 200; });
    const Labeling& other = copy.labels;
    const double moved = copy.movedArea, labelled = copy.labelledArea;
    const std::vector<int>& changed = copy.moved;
    writeLabels(tmp("other.json").toStdString(), mesh, other);
    CliRun r = runCli({"compare", example("octopus/125.off"), tmp("other.json"), example("octopus/125_labels.txt"),
                       "--json", "--differences-out", tmp("diff.json")});
    QCOMPARE(r.code, 0);
    const QJsonObject j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["matching"].toString(), QString("best"));
    QVERIFY2(std::abs(j["agreement"].toDouble() - 100.0 * (1.0 - moved / labelled)) < 1e-9, r.out.constData());
    QCOMPARE(j["differing_faces"].toInt(), static_cast<int>(changed.size()));
    const QJsonArray mapping = j["mapping"].toArray();
    QCOMPARE(mapping[0].toObject()["reference"].toString(), QString::fromStdString(truth.names[1]));
    QCOMPARE(mapping[1].toObject()["reference"].toString(), QString::fromStdString(truth.names[0]));
    // The differences file marks exactly the moved faces.
    const Labeling diff = readLabels(tmp("diff.json").toStdString(), mesh);
    const int differ = diff.findLabel("differ");
    QVERIFY(differ >= 0);
    std::vector<int> marked;
    for (int f = 0; f < mesh.numFaces(); ++f)
      if (diff.faceLabels[static_cast<std::size_t>(f)] == differ) marked.push_back(f);
    QCOMPARE(marked, changed);
    // By name nothing matches ("c0", "c1" are not octopus parts).
    r = runCli({"compare", example("octopus/125.off"), tmp("other.json"), example("octopus/125_labels.txt"), "--json",
                "--match", "names"});
    QCOMPARE(r.code, 0);
    QCOMPARE(QJsonDocument::fromJson(r.out).object()["agreement"].toDouble(), 0.0);
    // Text output names the parts.
    r = runCli({"compare", example("octopus/125.off"), tmp("other.json"), example("octopus/125_labels.txt")});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("agreement: ") && r.out.contains(truth.names[0].c_str()), r.out.constData());
  }
  // compare reports the mean IoU and the segmentation benchmark's measures: all 0 (IoU 1) for the same partition
  // under other ids, and for a copy with moved faces the values the core computes, by label and by piece.
  void compareReportsSegmentationMeasures() {
    const Mesh mesh = readMesh(example("octopus/125.off").toStdString());
    const Labeling truth = readLabels(example("octopus/125_labels.txt").toStdString(), mesh);
    const test::RelabelledCopy same =
        test::swappedCopyWithMovedFaces(mesh, truth, [](int, std::size_t) { return false; });
    writeLabels(tmp("same.json").toStdString(), mesh, same.labels);
    CliRun r =
        runCli({"compare", example("octopus/125.off"), tmp("same.json"), example("octopus/125_labels.txt"), "--json"});
    QVERIFY2(r.code == 0, r.err.constData());
    QJsonObject j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["mean_iou"].toDouble(), 1.0);
    QJsonObject s = j["segmentation"].toObject();
    for (const char* key : {"cut_discrepancy", "hamming_distance", "rand_index_error", "global_consistency_error",
                            "local_consistency_error"})
      QVERIFY2(s[key].isDouble() && s[key].toDouble() == 0.0, key);
    QCOMPARE(s["segments_from"].toString(), QString("labels"));
    // Moved faces: the CLI prints what compareSegmentations gives.
    const test::RelabelledCopy moved = test::swappedCopyWithMovedFaces(
        mesh, truth, [](int f, std::size_t movedSoFar) { return f % 13 == 0 && movedSoFar < 200; });
    writeLabels(tmp("moved.json").toStdString(), mesh, moved.labels);
    for (const SegmentUnit unit : {SegmentUnit::Labels, SegmentUnit::Pieces}) {
      const bool pieces = unit == SegmentUnit::Pieces;
      r = runCli({"compare", example("octopus/125.off"), tmp("moved.json"), example("octopus/125_labels.txt"), "--json",
                  "--segments", pieces ? "pieces" : "labels"});
      QVERIFY2(r.code == 0, r.err.constData());
      s = QJsonDocument::fromJson(r.out).object()["segmentation"].toObject();
      SegmentationMetricsOptions o;
      o.unit = unit;
      const SegmentationMetrics m = compareSegmentations(mesh, moved.labels.faceLabels, truth.faceLabels, o);
      QVERIFY(m.randIndexError > 0.0 && m.cutDiscrepancy > 0.0);
      QVERIFY(std::abs(s["rand_index_error"].toDouble() - m.randIndexError) < 1e-12);
      QVERIFY(std::abs(s["cut_discrepancy"].toDouble() - m.cutDiscrepancy) < 1e-12);
      QVERIFY(std::abs(s["hamming_missing"].toDouble() - m.hammingMissing) < 1e-12);
      QVERIFY(std::abs(s["global_consistency_error"].toDouble() - m.globalConsistencyError) < 1e-12);
      QCOMPARE(s["segments"].toInt(), m.segments);
      QCOMPARE(s["segments_from"].toString(), QString(pieces ? "pieces" : "labels"));
      if (pieces) QVERIFY(m.segments > 2);  // the moved faces are specks of their own
    }
    r = runCli({"compare", example("octopus/125.off"), tmp("moved.json"), example("octopus/125_labels.txt")});
    QVERIFY2(r.out.contains("mean IoU: ") && r.out.contains("Rand index error"), r.out.constData());
    r = runCli({"compare", example("octopus/125.off"), tmp("moved.json"), example("octopus/125_labels.txt"),
                "--segments", "faces"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--segments must be labels or pieces"), r.err.constData());
  }
  // clean-labels: single-face specks of the other label, placed inside the octopus's parts, go back to
  // the ground truth exactly; --keep leaves one label's specks; bad options and an output over an
  // input exit 1 naming the problem, with nothing written.
  void cleanLabelsRemovesSpecks() {
    const Mesh mesh = readMesh(example("octopus/125.off").toStdString());
    const Labeling truth = readLabels(example("octopus/125_labels.txt").toStdString(), mesh);
    Labeling specked = truth;
    const std::vector<int> sites = test::speckSites(mesh, truth.faceLabels, 40, 7);
    const int specks = static_cast<int>(sites.size());
    int specksOfZero = 0;
    for (int f : sites) {
      specked.faceLabels[f] = 1 - truth.faceLabels[f];
      specksOfZero += truth.faceLabels[f] == 1;
    }
    QCOMPARE(specks, 40);
    QVERIFY(specksOfZero > 0 && specksOfZero < specks);
    writeLabels(tmp("specked.json").toStdString(), mesh, specked);
    CliRun r = runCli({"clean-labels", example("octopus/125.off"), tmp("specked.json"), "--out", tmp("cleaned.json"),
                       "--max-area", "1", "--json"});
    QCOMPARE(r.code, 0);
    const QJsonObject j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["pieces_removed"].toInt(), specks);
    QCOMPARE(j["changed_faces"].toInt(), specks);
    QCOMPARE(j["small_pieces_left"].toInt(), 0);
    QCOMPARE(readLabels(tmp("cleaned.json").toStdString(), mesh).faceLabels, truth.faceLabels);
    // --keep the label the zero-specks carry: they stay.
    r = runCli({"clean-labels", example("octopus/125.off"), tmp("specked.json"), "--out", tmp("kept.json"),
                "--max-area", "1", "--keep", QString::fromStdString(truth.names[0])});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains(QByteArray::number(specks - specksOfZero) + " smaller than 1%"), r.out.constData());
    const Labeling kept = readLabels(tmp("kept.json").toStdString(), mesh);
    for (int f = 0; f < mesh.numFaces(); ++f)
      if (specked.faceLabels[f] == 0) QCOMPARE(kept.faceLabels[f], 0);
    // Bad input.
    r = runCli({"clean-labels", example("octopus/125.off"), tmp("specked.json"), "--out", tmp("specked.json")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("is an input of this command"), r.err.constData());
    r = runCli(
        {"clean-labels", example("octopus/125.off"), tmp("specked.json"), "--out", tmp("x.json"), "--max-area", "150"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--max-area"), r.err.constData());
    r = runCli(
        {"clean-labels", example("octopus/125.off"), tmp("specked.json"), "--out", tmp("x.json"), "--keep", "wing"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("specked.json") && r.err.contains("wing"), r.err.constData());
    r = runCli({"clean-labels", example("octopus/125.off"), example("glasses/52_labels.txt"), "--out", tmp("x.json")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("52_labels.txt"), r.err.constData());
    QVERIFY(!QFile::exists(tmp("x.json")));
    // A folder: the specked result of 125 by name in a result folder; its other meshes have no result
    // there and are not part of the run. The outputs may not go over the results or beside the meshes.
    QVERIFY(QDir().mkpath(tmp("cl_result")));
    writeLabels(tmp("cl_result/125.json").toStdString(), mesh, specked);
    r = runCli(
        {"clean-labels", example("octopus"), tmp("cl_result"), "--out", tmp("cl_out"), "--max-area", "1", "--json"});
    QCOMPARE(r.code, 0);
    const QJsonArray shapes = QJsonDocument::fromJson(r.out).object()["shapes"].toArray();
    QCOMPARE(shapes.size(), 1);
    QCOMPARE(shapes[0].toObject()["name"].toString(), QString("125"));
    QCOMPARE(shapes[0].toObject()["pieces_removed"].toInt(), specks);
    QCOMPARE(readLabels(tmp("cl_out/125.json").toStdString(), mesh).faceLabels, truth.faceLabels);
    r = runCli({"clean-labels", example("octopus"), tmp("cl_result"), "--out", tmp("cl_result")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--out is RESULTDIR"), r.err.constData());
    r = runCli({"clean-labels", example("octopus"), "--out", example("octopus")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("is the input folder"), r.err.constData());
    // The label files beside the meshes: each example written, none changed (ground truth has no specks).
    r = runCli({"clean-labels", example("octopus"), "--out", tmp("cl_beside")});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("pieces removed, 0 files changed"), r.out.constData());
    QVERIFY(QFile::exists(tmp("cl_beside/125.json")));
  }
  // vertex-labels: the ground truth to per-vertex ids and back (only faces at part boundaries may move),
  // the JSON form keeping the names, and bad input.
  void vertexLabelsBothWays() {
    const QString mesh = example("octopus/125.off"), truth = example("octopus/125_labels.txt");
    CliRun r = runCli({"vertex-labels", mesh, truth, "--to-vertices", "--out", tmp("125_vertices.txt")});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("wrote per-vertex labels") && r.out.contains("0 = "), r.out.constData());
    const Mesh m = readMesh(mesh.toStdString());
    QCOMPARE(test::readWholeFile(tmp("125_vertices.txt")).count('\n'), m.numVertices());
    r = runCli({"vertex-labels", mesh, tmp("125_vertices.txt"), "--out", tmp("125_back.json"), "--json"});
    QCOMPARE(r.code, 0);
    const QJsonObject j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["vertices"].toInt(), m.numVertices());
    QCOMPARE(j["labelled_faces"].toInt(), m.numFaces());
    r = runCli({"compare", mesh, tmp("125_back.json"), truth, "--json"});
    QCOMPARE(r.code, 0);
    const double agreement = QJsonDocument::fromJson(r.out).object()["agreement"].toDouble();
    QVERIFY2(agreement > 98.0 && agreement < 100.0, qPrintable(QString::number(agreement)));
    // JSON keeps the names; read back as a face labeling by readLabels itself.
    r = runCli({"vertex-labels", mesh, truth, "--to-vertices", "--out", tmp("125_vertices.json")});
    QCOMPARE(r.code, 0);
    QCOMPARE(readLabels(tmp("125_vertices.json").toStdString(), m).names, readLabels(truth.toStdString(), m).names);
    // Bad input: the ids read as face labels say they are per vertex; a face file read as vertex labels,
    // an output over an input, no --out.
    r = runCli({"info", mesh, "--labels", tmp("125_vertices.txt")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("one label per vertex") && r.err.contains("vertex-labels"), r.err.constData());
    writeLabels(tmp("125.seg").toStdString(), m, readLabels(truth.toStdString(), m));
    r = runCli({"vertex-labels", mesh, tmp("125.seg"), "--out", tmp("x.json")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("vertices"), r.err.constData());
    r = runCli({"vertex-labels", mesh, tmp("125_vertices.txt"), "--out", tmp("125_vertices.txt")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("is an input of this command"), r.err.constData());
    r = runCli({"vertex-labels", mesh, tmp("125_vertices.txt")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--out"), r.err.constData());
    QVERIFY(!QFile::exists(tmp("x.json")));
  }

  // point-labels: faces -> points (PLY with names, ShapeNet part's .pts + .seg, text) -> faces on the octopus's
  // truth; points in another frame, bad options, an output over an input.
  // symmetry and mirror-labels: the example glasses 47 are symmetric about a plane across x; its labels erased on
  // one side come back from the other (lens.L becoming lens.R there); a given plane is used as it is; bad input is
  // refused with the reason and nothing written.
  void mirrorLabelsOfTheExample() {
    const QString mesh = example("glasses/47.off"), truthPath = example("glasses/47_labels.txt");
    const Mesh m = readMesh(mesh.toStdString());
    const Labeling truth = readLabels(truthPath.toStdString(), m);
    CliRun r = runCli({"symmetry", mesh, "--json"});
    QCOMPARE(r.code, 0);
    QJsonObject j = QJsonDocument::fromJson(r.out).object();
    const QJsonArray normal = j["normal"].toArray();
    QCOMPARE(normal.size(), 3);
    const Eigen::Vector3d n(normal[0].toDouble(), normal[1].toDouble(), normal[2].toDouble());
    const double offset = j["offset"].toDouble();
    QVERIFY2(n.x() > 0.99, r.out.constData());
    QVERIFY2(j["matched_share"].toDouble() > 0.95, r.out.constData());
    // The truth's negative side erased, its lens called lens.L.
    Labeling erased = truth;
    const int lens = erased.findLabel("lens");
    QVERIFY(lens >= 0);
    erased.names[static_cast<std::size_t>(lens)] = "lens.L";
    int negative = 0;
    for (int f = 0; f < m.numFaces(); ++f)
      if (n.dot(m.faceCentroids().row(f).transpose()) < offset) {
        erased.faceLabels[static_cast<std::size_t>(f)] = kUnlabelled;
        ++negative;
      }
    QVERIFY(negative > m.numFaces() / 3);
    writeLabels(tmp("47_half.json").toStdString(), m, erased);
    r = runCli({"mirror-labels", mesh, tmp("47_half.json"), "--out", tmp("47_mirrored.json"), "--json"});
    QCOMPARE(r.code, 0);
    j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["from"].toString(), QString("positive"));
    QVERIFY(j["changed_faces"].toInt() > negative * 9 / 10);
    QCOMPARE(j["swapped_names"].toArray().size(), 1);
    QCOMPARE(j["swapped_names"].toArray()[0].toArray()[1].toString(), QString("lens.R"));
    QVERIFY(j["label_names"].toArray().contains(QJsonValue("lens.R")));
    const Labeling mirrored = readLabels(tmp("47_mirrored.json").toStdString(), m);
    double same = 0.0, total = 0.0;  // the restored side against the truth, lens.L and lens.R as lens
    for (int f = 0; f < m.numFaces(); ++f) {
      const int t = truth.faceLabels[static_cast<std::size_t>(f)];
      if (erased.faceLabels[static_cast<std::size_t>(f)] != kUnlabelled || t == kUnlabelled) continue;
      const int got = mirrored.faceLabels[static_cast<std::size_t>(f)];
      std::string name = got >= 0 ? mirrored.names[static_cast<std::size_t>(got)] : "";
      if (name == "lens.R" || name == "lens.L") name = "lens";
      total += m.faceAreas()[f];
      if (name == truth.names[static_cast<std::size_t>(t)]) same += m.faceAreas()[f];
    }
    QVERIFY2(same / total > 0.95, qPrintable(QString::number(same / total)));
    // The copied side is untouched.
    for (int f = 0; f < m.numFaces(); ++f)
      if (erased.faceLabels[static_cast<std::size_t>(f)] != kUnlabelled)
        QCOMPARE(mirrored.names[static_cast<std::size_t>(mirrored.faceLabels[static_cast<std::size_t>(f)])],
                 erased.names[static_cast<std::size_t>(erased.faceLabels[static_cast<std::size_t>(f)])]);
    // --keep-names: the same lens.L on both sides; the text report names the plane and the file.
    r = runCli({"mirror-labels", mesh, tmp("47_half.json"), "--out", tmp("47_kept.json"), "--keep-names"});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("plane") && r.out.contains("47_kept.json") && !r.out.contains("lens.R"), r.out.constData());
    QCOMPARE(readLabels(tmp("47_kept.json").toStdString(), m).numLabels(), erased.numLabels());
    // A plane given is used as it is: x = 0 exactly, scored far worse than the shape's own for this file.
    r = runCli({"symmetry", mesh, "--plane", "2,0,0,0", "--json"});
    QCOMPARE(r.code, 0);
    j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["normal"].toArray()[0].toDouble(), 1.0);
    QCOMPARE(j["offset"].toDouble(), 0.0);
    // Bad input: the reason, exit 1, nothing written.
    for (const QStringList& bad : {QStringList{"--plane", "0,0,0,1"}, QStringList{"--plane", "x,y"},
                                   QStringList{"--plane", "1,0,0,0", "--no-refine"}, QStringList{"--from", "left"},
                                   QStringList{"--max-distance", "0"}}) {
      r = runCli(QStringList{"mirror-labels", mesh, tmp("47_half.json"), "--out", tmp("bad.json")} + bad);
      QCOMPARE(r.code, 1);
      QVERIFY2(r.err.contains("--"), r.err.constData());
      QVERIFY(!QFile::exists(tmp("bad.json")));
    }
    r = runCli({"mirror-labels", mesh, tmp("47_half.json"), "--out", tmp("47_half.json")});
    QCOMPARE(r.code, 1);
    QCOMPARE(readLabels(tmp("47_half.json").toStdString(), m).faceLabels, erased.faceLabels);
    QVERIFY(QFile::copy(mesh, tmp("bare.off")));
    r = runCli({"mirror-labels", tmp("bare.off"), "--out", tmp("bad.json")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("bare.off") && r.err.contains("no labels"), r.err.constData());
    QVERIFY(!QFile::exists(tmp("bad.json")));
  }

  // grow-label: the example's lens grown by two rings and shrunk back by two changes only faces at its boundary;
  // --fill-unlabelled gives a hole the labels around it; --keep holds a label; the label file found beside the mesh
  // is never the output (nor for mirror-labels); bad input exits 1 with nothing written.
  void growAndShrinkALabel() {
    const QString mesh = example("glasses/46.off");
    const Mesh m = readMesh(mesh.toStdString());
    const Labeling truth = readLabels(example("glasses/46_labels.txt").toStdString(), m);
    const int lens = truth.findLabel("lens");
    QVERIFY(lens >= 0);
    CliRun r = runCli({"grow-label", mesh, "--label", "lens", "--rings", "2", "--out", tmp("grown.json"), "--json"});
    QCOMPARE(r.code, 0);
    QJsonObject j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["action"].toString(), QString("grow"));
    QCOMPARE(j["rings"].toInt(), 2);
    const Labeling grown = readLabels(tmp("grown.json").toStdString(), m);
    int changed = 0;
    for (int f = 0; f < m.numFaces(); ++f)
      if (grown.faceLabels[static_cast<std::size_t>(f)] != truth.faceLabels[static_cast<std::size_t>(f)]) {
        ++changed;
        QCOMPARE(grown.faceLabels[static_cast<std::size_t>(f)], lens);
        bool nearLens = false;  // within two rings of the lens: a neighbour, or a neighbour's neighbour
        const FaceAdjacency& adj = m.adjacency();
        for (int e = adj.offsets[f]; e < adj.offsets[f + 1]; ++e) {
          const int g = adj.neighbours[e];
          nearLens |= truth.faceLabels[static_cast<std::size_t>(g)] == lens;
          for (int k = adj.offsets[g]; k < adj.offsets[g + 1]; ++k)
            nearLens |= truth.faceLabels[static_cast<std::size_t>(adj.neighbours[k])] == lens;
        }
        QVERIFY(nearLens);
      }
    QCOMPARE(j["changed_faces"].toInt(), changed);
    QVERIFY(changed > 0);
    r = runCli({"grow-label", mesh, tmp("grown.json"), "--label", "lens", "--shrink", "--rings", "2", "--out",
                tmp("back.json")});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("shrank lens") && r.out.contains("2 rings"), r.out.constData());
    int differ = 0;
    const Labeling back = readLabels(tmp("back.json").toStdString(), m);
    for (int f = 0; f < m.numFaces(); ++f)
      differ += back.faceLabels[static_cast<std::size_t>(f)] != truth.faceLabels[static_cast<std::size_t>(f)];
    QVERIFY2(differ < changed / 2, qPrintable(QString("%1 of %2").arg(differ).arg(changed)));
    // A hole fills from the labels around it; --keep lens: a grown label does not take the lens.
    Labeling holed = truth;
    for (int f = 0; f < m.numFaces(); f += 3) holed.faceLabels[static_cast<std::size_t>(f)] = kUnlabelled;
    writeLabels(tmp("holed.json").toStdString(), m, holed);
    r = runCli({"grow-label", mesh, tmp("holed.json"), "--fill-unlabelled", "--out", tmp("filled.json"), "--json"});
    QCOMPARE(r.code, 0);
    j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["unlabelled_faces"].toInt(), 0);
    const Labeling filled = readLabels(tmp("filled.json").toStdString(), m);
    int same = 0;
    for (int f = 0; f < m.numFaces(); f += 3)
      same += filled.faceLabels[static_cast<std::size_t>(f)] == truth.faceLabels[static_cast<std::size_t>(f)];
    QVERIFY2(same > (m.numFaces() / 3) * 9 / 10, qPrintable(QString::number(same)));
    const std::string other = truth.names[static_cast<std::size_t>(lens == 0 ? 1 : 0)];
    r = runCli({"grow-label", mesh, "--label", QString::fromStdString(other), "--rings", "4", "--keep", "lens", "--out",
                tmp("kept.json")});
    QCOMPARE(r.code, 0);
    const Labeling kept = readLabels(tmp("kept.json").toStdString(), m);
    for (int f = 0; f < m.numFaces(); ++f)
      if (truth.faceLabels[static_cast<std::size_t>(f)] == lens)
        QCOMPARE(kept.faceLabels[static_cast<std::size_t>(f)], lens);
    // The label file found beside the mesh is an input: refused as the output, and left as it is.
    QVERIFY(QFile::copy(mesh, tmp("46.off")));
    QVERIFY(QFile::copy(example("glasses/46_labels.txt"), tmp("46_labels.txt")));
    QFile::setPermissions(tmp("46_labels.txt"), QFile::ReadOwner | QFile::WriteOwner);
    for (const QStringList& command :
         {QStringList{"grow-label", tmp("46.off"), "--label", "lens"}, QStringList{"mirror-labels", tmp("46.off")}}) {
      r = runCli(command + QStringList{"--out", tmp("46_labels.txt")});
      QCOMPARE(r.code, 1);
      QVERIFY2(r.err.contains("it would be replaced"), r.err.constData());
      QCOMPARE(readLabels(tmp("46_labels.txt").toStdString(), m).faceLabels, truth.faceLabels);
    }
    // A folder: the example glasses with holes in a result folder, filled into another folder by name.
    const QString shapes = tmp("shapes"), results = tmp("holed_results");
    QVERIFY(QDir().mkpath(shapes) && QDir().mkpath(results));
    QVERIFY(QFile::copy(mesh, shapes + "/46.off"));
    QVERIFY(QFile::copy(example("glasses/47.off"), shapes + "/47.off"));
    writeLabels((results + "/46.json").toStdString(), m, holed);
    r = runCli({"grow-label", shapes, results, "--fill-unlabelled", "--out", tmp("filled_set"), "--json"});
    QCOMPARE(r.code, 0);
    j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["shapes"].toArray().size(), 1);  // 47 has no result
    QCOMPARE(j["shapes"].toArray()[0].toObject()["unlabelled_faces"].toInt(), 0);
    QCOMPARE(readLabels(tmp("filled_set/46.json").toStdString(), m).faceLabels, filled.faceLabels);
    r = runCli({"grow-label", shapes, results, "--fill-unlabelled", "--out", results});
    QCOMPARE(r.code, 1);
    QCOMPARE(readLabels((results + "/46.json").toStdString(), m).faceLabels, holed.faceLabels);
    // Bad input: the reason, exit 1, nothing written.
    for (const QStringList& bad :
         {QStringList{"--label", "nose"}, QStringList{"--label", "lens", "--rings", "-3"},
          QStringList{"--label", "lens", "--distance", "-1"},
          QStringList{"--label", "lens", "--rings", "1", "--distance", "1"},
          QStringList{"--fill-unlabelled", "--shrink"}, QStringList{"--label", "lens", "--fill-unlabelled"},
          QStringList{"--label", "lens", "--shrink", "--unlabelled-only"},
          QStringList{"--label", "lens", "--keep", "nose"}, QStringList{}}) {
      r = runCli(QStringList{"grow-label", mesh, "--out", tmp("bad.json")} + bad);
      QCOMPARE(r.code, 1);
      QVERIFY2(!r.err.isEmpty(), qPrintable(bad.join(' ')));
      QVERIFY(!QFile::exists(tmp("bad.json")));
    }
  }

  // smooth-boundary: the labels core's smoothLabelBoundary gives (the default convex factor 0.1, and 1 when asked),
  // the other label found as the app finds it; bad input exits 1 with nothing written.
  void smoothABoundary() {
    const QString mesh = example("glasses/46.off");
    const Mesh m = readMesh(mesh.toStdString());
    const Labeling truth = readLabels(example("glasses/46_labels.txt").toStdString(), m);
    const int lens = truth.findLabel("lens"), skeleton = truth.findLabel("skeleton");
    QVERIFY(lens >= 0 && skeleton >= 0);
    QCOMPARE(longestBoundaryNeighbour(m, truth.faceLabels, lens), skeleton);
    CliRun r = runCli({"smooth-boundary", mesh, "--label", "lens", "--out", tmp("smooth.json"), "--json"});
    QCOMPARE(r.code, 0);
    QJsonObject j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["with"].toString(), QString("skeleton"));
    QCOMPARE(j["rings"].toInt(), 3);
    QCOMPARE(j["convex_scale"].toDouble(), 0.1);
    const BoundarySmoothingResult expect = smoothLabelBoundary(m, truth.faceLabels, lens, skeleton);
    QVERIFY(expect.changedFaces > 0);
    QCOMPARE(j["changed_faces"].toInt(), expect.changedFaces);
    QCOMPARE(readLabels(tmp("smooth.json").toStdString(), m).faceLabels, expect.labels);
    BoundarySmoothingOptions thesis;
    thesis.convexAngleScale = 1.0;
    const BoundarySmoothingResult expect1 = smoothLabelBoundary(m, truth.faceLabels, lens, skeleton, thesis);
    QVERIFY(expect1.labels != expect.labels);
    r = runCli({"smooth-boundary", mesh, example("glasses/46_labels.txt"), "--label", "skeleton", "--with", "lens",
                "--convex-scale", "1", "--out", tmp("smooth1.json")});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("smoothed the boundary of skeleton with lens"), r.out.constData());
    QCOMPARE(readLabels(tmp("smooth1.json").toStdString(), m).faceLabels,
             smoothLabelBoundary(m, truth.faceLabels, skeleton, lens, thesis).labels);
    // --all: every boundary, as core's smoothAllLabelBoundaries; the folder form writes each shape's.
    r = runCli({"smooth-boundary", mesh, "--all", "--out", tmp("smoothall.json"), "--json"});
    QCOMPARE(r.code, 0);
    j = QJsonDocument::fromJson(r.out).object();
    const AllBoundariesSmoothingResult all = smoothAllLabelBoundaries(m, truth.faceLabels);
    QCOMPARE(j["boundaries"].toInt(), all.boundaries);
    QCOMPARE(j["changed_faces"].toInt(), all.changedFaces);
    QCOMPARE(readLabels(tmp("smoothall.json").toStdString(), m).faceLabels, all.labels);
    r = runCli({"smooth-boundary", example("glasses"), "--all", "--out", tmp("smoothset"), "--json"});
    QCOMPARE(r.code, 0);
    j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["shapes"].toArray().size(), 6);
    QCOMPARE(j["shapes"].toArray()[0].toObject()["name"].toString(), QString("46"));
    QCOMPARE(j["shapes"].toArray()[0].toObject()["changed_faces"].toInt(), all.changedFaces);
    QCOMPARE(readLabels(tmp("smoothset/46.json").toStdString(), m).faceLabels, all.labels);
    r = runCli({"smooth-boundary", example("glasses"), "--label", "lens", "--out", tmp("smoothset2")});
    QCOMPARE(r.code, 1);
    QVERIFY(!QFile::exists(tmp("smoothset2")));
    // Bad input: the reason, exit 1, nothing written.
    for (const QStringList& bad :
         {QStringList{}, QStringList{"--label", "nose"}, QStringList{"--label", "lens", "--with", "lens"},
          QStringList{"--label", "lens", "--all"}, QStringList{"--all", "--with", "lens"},
          QStringList{"--label", "lens", "--with", "nose"}, QStringList{"--label", "lens", "--rings", "0"},
          QStringList{"--label", "lens", "--convex-scale", "0"},
          QStringList{"--label", "lens", "--convex-scale", "1.5"}}) {
      r = runCli(QStringList{"smooth-boundary", mesh, "--out", tmp("badsmooth.json")} + bad);
      QCOMPARE(r.code, 1);
      QVERIFY2(!r.err.isEmpty(), qPrintable(bad.join(' ')));
      QVERIFY(!QFile::exists(tmp("badsmooth.json")));
    }
    r = runCli({"smooth-boundary", mesh, "--label", "lens", "--out", example("glasses/46_labels.txt")});
    QCOMPARE(r.code, 1);
  }

  // cut-label: on a grid of unit cells, a closed path around a square labels the 32 faces inside it on a mesh
  // without labels; an open path across a label splits it; a path that separates nothing is said; bad input exits 1
  // with nothing written.
  void cutALabelAlongAPath() {
    const Mesh grid = test::planeGrid(8, 8.0);
    const QString mesh = tmp("cutgrid.off");
    writeMesh(mesh.toStdString(), grid);
    auto vertex = [](int i, int j) { return QString::number(j * 9 + i); };
    const QString square = QStringList{vertex(2, 2), vertex(6, 2), vertex(6, 6), vertex(2, 6)}.join(',');
    const QString inside = QString::number(2 * (3 * 8 + 3));  // a face of cell (3, 3)
    CliRun r = runCli({"cut-label", mesh, "--through", square, "--closed", "--at", inside, "--label", "plate", "--out",
                       tmp("cut.json"), "--json"});
    QCOMPARE(r.code, 0);
    QJsonObject j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["region_faces"].toInt(), 32);
    QCOMPARE(j["changed_faces"].toInt(), 32);
    QCOMPARE(j["path_vertices"].toArray().size(), 17);
    QCOMPARE(j["path_length"].toDouble(), 16.0);
    QVERIFY(j["separates"].toBool());
    const Labeling cut = readLabels(tmp("cut.json").toStdString(), grid);
    QCOMPARE(cut.names, std::vector<std::string>{"plate"});
    for (int f = 0; f < grid.numFaces(); ++f) {
      const auto c = grid.faceCentroids().row(f);
      const bool in = c.x() > 2 && c.x() < 6 && c.y() > 2 && c.y() < 6;
      QCOMPARE(cut.faceLabels[static_cast<std::size_t>(f)], in ? 0 : kUnlabelled);
    }
    // Open, across the plate from its bottom boundary to its top at x = 4: the plate's faces left of it, and only
    // those, take the new label.
    r = runCli({"cut-label", mesh, tmp("cut.json"), "--through", vertex(4, 2) + "," + vertex(4, 6), "--at", inside,
                "--label", "left", "--out", tmp("cut2.json")});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("open path of 5 vertices") && r.err.isEmpty(), r.out.constData());
    const Labeling cut2 = readLabels(tmp("cut2.json").toStdString(), grid);
    const int left = cut2.findLabel("left");
    QCOMPARE(left, 1);
    for (int f = 0; f < grid.numFaces(); ++f) {
      const auto c = grid.faceCentroids().row(f);
      const bool leftHalf = cut.faceLabels[static_cast<std::size_t>(f)] == 0 && c.x() < 4;
      QCOMPARE(cut2.faceLabels[static_cast<std::size_t>(f)],
               leftHalf ? left : cut.faceLabels[static_cast<std::size_t>(f)]);
    }
    // The same open path on the unlabelled mesh separates nothing: every face, and a warning.
    r = runCli({"cut-label", mesh, "--through", vertex(3, 0) + "," + vertex(3, 2), "--at", "0", "--label", "all",
                "--out", tmp("cut3.json")});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.err.contains("does not separate"), r.err.constData());
    // Bad input: the reason, exit 1, nothing written.
    for (const QStringList& bad :
         {QStringList{"--through", square, "--at", inside}, QStringList{"--through", square, "--label", "a"},
          QStringList{"--at", inside, "--label", "a"}, QStringList{"--through", "1,x,3", "--at", "0", "--label", "a"},
          QStringList{"--through", "1,-2", "--at", "0", "--label", "a"},
          QStringList{"--through", "1,2,9999", "--at", "0", "--label", "a"},
          QStringList{"--through", "1,2", "--closed", "--at", "0", "--label", "a"},
          QStringList{"--through", square, "--at", "999", "--label", "a"},
          QStringList{"--through", square, "--at", "0", "--label", "a", "--concavity", "-1"}}) {
      r = runCli(QStringList{"cut-label", mesh, "--out", tmp("badcut.json")} + bad);
      QCOMPARE(r.code, 1);
      QVERIFY2(!r.err.isEmpty(), qPrintable(bad.join(' ')));
      QVERIFY(!QFile::exists(tmp("badcut.json")));
    }
    r = runCli({"cut-label", mesh, "--through", square, "--at", "0", "--label", "a", "--out", mesh});
    QCOMPARE(r.code, 1);
  }

  // consensus-labels: the truth with a label grown and shrunk by two rings votes back the truth (the edits move
  // the boundary apart); three labelings that differ on a band give disputed faces, written as such and filled
  // with --fill-disputed; the folder form; bad input refused with the reason and nothing written.
  void consensusOfLabelings() {
    const QString mesh = example("glasses/46.off"), truthFile = example("glasses/46_labels.txt");
    const Mesh m = readMesh(mesh.toStdString());
    const Labeling truth = readLabels(truthFile.toStdString(), m);
    CliRun r = runCli({"grow-label", mesh, truthFile, "--label", "lens", "--rings", "2", "--out", tmp("c_grown.json")});
    QCOMPARE(r.code, 0);
    r = runCli(
        {"grow-label", mesh, truthFile, "--label", "lens", "--shrink", "--rings", "2", "--out", tmp("c_shrunk.json")});
    QCOMPARE(r.code, 0);
    r = runCli({"consensus-labels", mesh, tmp("c_grown.json"), truthFile, tmp("c_shrunk.json"), "--out",
                tmp("c_vote.json"), "--json"});
    QCOMPARE(r.code, 0);
    QJsonObject j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["matching"].toString(), QString("names"));
    QCOMPARE(j["disputed_faces"].toInt(), 0);
    const QJsonArray sources = j["sources"].toArray();
    QCOMPARE(sources.size(), 3);
    QCOMPARE(sources[1].toObject()["agreement"].toDouble(), 100.0);
    QVERIFY(sources[0].toObject()["agreement"].toDouble() < 100.0);
    QVERIFY(j["kappa"].toDouble() > 0.5 && j["kappa"].toDouble() < 1.0);
    const Labeling vote = readLabels(tmp("c_vote.json").toStdString(), m);
    for (int f = 0; f < m.numFaces(); ++f)
      QCOMPARE(vote.names[static_cast<std::size_t>(vote.faceLabels[static_cast<std::size_t>(f)])],
               truth.names[static_cast<std::size_t>(truth.faceLabels[static_cast<std::size_t>(f)])]);
    // Grown, truth, shrunk with two of them needed in full: where the edits moved the boundary, one against two
    // is still a majority, so nothing is disputed; with --min-votes 3 those faces are.
    r = runCli({"consensus-labels", mesh, tmp("c_grown.json"), truthFile, tmp("c_shrunk.json"), "--min-votes", "3",
                "--out", tmp("c_all.json"), "--disputed-out", tmp("c_disputed.json")});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("disputed") && r.out.contains("kappa"), r.out.constData());
    const Labeling grown = readLabels(tmp("c_grown.json").toStdString(), m),
                   shrunk = readLabels(tmp("c_shrunk.json").toStdString(), m),
                   all = readLabels(tmp("c_all.json").toStdString(), m),
                   disputed = readLabels(tmp("c_disputed.json").toStdString(), m);
    int moved = 0;
    for (int f = 0; f < m.numFaces(); ++f) {
      const std::size_t i = static_cast<std::size_t>(f);
      const bool same = grown.faceLabels[i] == truth.faceLabels[i] && shrunk.faceLabels[i] == truth.faceLabels[i];
      moved += !same;
      QCOMPARE(all.faceLabels[i] == kUnlabelled, !same);
      QCOMPARE(disputed.names[static_cast<std::size_t>(disputed.faceLabels[i])],
               std::string(same ? "agreed" : "disputed"));
    }
    QVERIFY(moved > 0);
    r = runCli({"consensus-labels", mesh, tmp("c_grown.json"), truthFile, tmp("c_shrunk.json"), "--min-votes", "3",
                "--fill-disputed", "--out", tmp("c_filled.json"), "--json"});
    QCOMPARE(r.code, 0);
    j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["filled_faces"].toInt(), moved);
    QCOMPARE(j["unlabelled_faces"].toInt(), 0);
    // A folder: the truth beside the meshes, the grown and shrunk labels in two result folders.
    const QString shapes = tmp("c_shapes"), g = tmp("c_g"), sh = tmp("c_s");
    QVERIFY(QDir().mkpath(shapes) && QDir().mkpath(g) && QDir().mkpath(sh));
    QVERIFY(QFile::copy(mesh, shapes + "/46.off") && QFile::copy(truthFile, shapes + "/46_labels.txt"));
    QVERIFY(QFile::copy(example("glasses/47.off"), shapes + "/47.off"));
    QVERIFY(QFile::copy(tmp("c_grown.json"), g + "/46.json") && QFile::copy(tmp("c_shrunk.json"), sh + "/46.json"));
    r = runCli({"consensus-labels", shapes, shapes, g, sh, "--out", tmp("c_out"), "--json"});
    QCOMPARE(r.code, 0);
    j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["shapes"].toArray().size(), 1);
    QCOMPARE(j["skipped"].toArray().size(), 1);  // 47: no labeling in any folder
    QCOMPARE(readLabels(tmp("c_out/46.json").toStdString(), m).faceLabels, vote.faceLabels);
    r = runCli({"consensus-labels", shapes, shapes, g, sh, "--out", g});
    QCOMPARE(r.code, 1);
    QCOMPARE(readLabels((g + "/46.json").toStdString(), m).faceLabels, grown.faceLabels);
    // Bad input: the reason, exit 1, nothing written.
    {
      QFile shortFile(tmp("c_short.seg"));  // two faces' labels for a mesh of thousands
      QVERIFY(shortFile.open(QIODevice::WriteOnly));
      shortFile.write("0\n1\n");
    }
    for (const QStringList& bad :
         {QStringList{mesh, truthFile}, QStringList{mesh, truthFile, tmp("nowhere.json")},
          QStringList{mesh, truthFile, tmp("c_short.seg")}, QStringList{mesh, truthFile, truthFile, "--min-votes", "0"},
          QStringList{mesh, truthFile, truthFile, "--min-votes", "3"},
          QStringList{mesh, truthFile, truthFile, "--match", "colour"}, QStringList{shapes, g}}) {
      r = runCli(QStringList{"consensus-labels"} + bad + QStringList{"--out", tmp("c_bad.json")});
      QCOMPARE(r.code, 1);
      QVERIFY2(!r.err.isEmpty(), qPrintable(bad.join(' ')));
      QVERIFY(!QFile::exists(tmp("c_bad.json")));
    }
    r = runCli({"consensus-labels", mesh, truthFile, tmp("c_grown.json"), "--out", truthFile});
    QCOMPARE(r.code, 1);
  }

  // transfer-labels: the example's labels to a decimated copy (another tessellation) and back keep almost all
  // of the area; labels embedded in a PLY; a moved and scaled copy refused, then carried with --align bbox; the
  // folder form; bad input refused with the reason and nothing written.
  void transferLabelsBetweenMeshes() {
    const QString mesh = example("glasses/46.off"), truth = example("glasses/46_labels.txt");
    const Mesh m = readMesh(mesh.toStdString());
    const Mesh coarse = decimateByVertexClustering(m, m.numFaces() / 4).mesh;
    writeMesh(tmp("46_coarse.off").toStdString(), coarse);
    CliRun r = runCli({"transfer-labels", mesh, tmp("46_coarse.off"), "--out", tmp("46_coarse.json"), "--json"});
    QCOMPARE(r.code, 0);
    QJsonObject j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["faces"].toInt(), coarse.numFaces());
    QCOMPARE(j["far_faces"].toInt(), 0);
    QVERIFY(j["mixed_faces"].toInt() > 0);  // the coarse faces that straddle a lens's rim
    QVERIFY2(j["labels"].toString().endsWith("46_labels.txt"), qPrintable(j["labels"].toString()));
    QCOMPARE(j["label_names"].toArray().size(), 2);
    r = runCli({"transfer-labels", tmp("46_coarse.off"), mesh, "--labels", tmp("46_coarse.json"), "--out",
                tmp("46_back.json"), "--samples", "1"});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("lie across a boundary") && r.out.contains("46_back.json"), r.out.constData());
    r = runCli({"compare", mesh, tmp("46_back.json"), truth, "--match", "names", "--json"});
    QCOMPARE(r.code, 0);
    const double agreement = QJsonDocument::fromJson(r.out).object()["agreement"].toDouble();
    QVERIFY2(agreement > 97.0 && agreement < 100.0, qPrintable(QString::number(agreement)));
    // Labels embedded in the source (a PLY 'label' property) are found without --labels.
    QCOMPARE(runCli({"convert", mesh, tmp("46_labelled.ply"), "--labels", truth}).code, 0);
    r = runCli({"transfer-labels", tmp("46_labelled.ply"), mesh, "--out", tmp("46_same.json"), "--json"});
    QCOMPARE(r.code, 0);
    QVERIFY2(QJsonDocument::fromJson(r.out).object()["labels"].toString().contains("embedded"), r.out.constData());
    QCOMPARE(readLabels(tmp("46_same.json").toStdString(), m).faceLabels,
             readLabels(truth.toStdString(), m).faceLabels);
    // A copy scaled to a hundredth and moved: refused as not overlapping; --align bbox carries it.
    Mesh::Vertices V = m.vertices() * 0.01;
    V.col(0).array() += 50.0;
    writeMesh(tmp("46_small.off").toStdString(), Mesh(V, m.faces()));
    r = runCli({"transfer-labels", mesh, tmp("46_small.off"), "--out", tmp("46_small.json")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("46_small.off") && r.err.contains("do not overlap") && r.err.contains("--align bbox"),
             r.err.constData());
    QVERIFY(!QFile::exists(tmp("46_small.json")));
    r = runCli({"transfer-labels", mesh, tmp("46_small.off"), "--out", tmp("46_small.json"), "--align", "bbox"});
    QCOMPARE(r.code, 0);
    QCOMPARE(readLabels(tmp("46_small.json").toStdString(), m).faceLabels,
             readLabels(truth.toStdString(), m).faceLabels);
    // Turned a quarter about z as well: bbox is not enough (refused, naming --align rigid); rigid carries it.
    Mesh::Vertices T(V.rows(), 3);
    T.col(0) = -V.col(1);
    T.col(1) = V.col(0);
    T.col(2) = V.col(2);
    writeMesh(tmp("46_turned.off").toStdString(), Mesh(T, m.faces()));
    r = runCli({"transfer-labels", mesh, tmp("46_turned.off"), "--out", tmp("46_turned.json"), "--align", "bbox"});
    if (r.code == 1)
      QVERIFY2(r.err.contains("--align rigid"), r.err.constData());
    else  // accepted: then not the truth
      QVERIFY(readLabels(tmp("46_turned.json").toStdString(), m).faceLabels !=
              readLabels(truth.toStdString(), m).faceLabels);
    r = runCli({"transfer-labels", mesh, tmp("46_turned.off"), "--out", tmp("46_turned.json"), "--align", "rigid"});
    QCOMPARE(r.code, 0);
    QCOMPARE(readLabels(tmp("46_turned.json").toStdString(), m).faceLabels,
             readLabels(truth.toStdString(), m).faceLabels);
    // --align auto finds that it needs the rotation, and says so.
    r = runCli(
        {"transfer-labels", mesh, tmp("46_turned.off"), "--out", tmp("46_auto.json"), "--align", "auto", "--json"});
    QCOMPARE(r.code, 0);
    QCOMPARE(QJsonDocument::fromJson(r.out).object()["alignment"].toString(), QString("rigid"));
    QCOMPARE(readLabels(tmp("46_auto.json").toStdString(), m).faceLabels,
             readLabels(truth.toStdString(), m).faceLabels);
    // Folders: the examples' glasses to a folder with coarse copies of two of them.
    QVERIFY(QDir().mkpath(tmp("coarse")));
    writeMesh(tmp("coarse/46.off").toStdString(), coarse);
    const Mesh m47 = readMesh(example("glasses/47.off").toStdString());
    writeMesh(tmp("coarse/47.ply").toStdString(), decimateByVertexClustering(m47, m47.numFaces() / 4).mesh);
    r = runCli({"transfer-labels", example("glasses"), tmp("coarse"), "--out", tmp("coarse_labels")});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("carried the labels of 2 shapes"), r.out.constData());
    QVERIFY2(r.err.contains("52: skipped: no mesh named 52"), r.err.constData());
    QCOMPARE(readLabels(tmp("coarse_labels/46.json").toStdString(), coarse).faceLabels,
             readLabels(tmp("46_coarse.json").toStdString(), coarse).faceLabels);
    QVERIFY(QFile::exists(tmp("coarse_labels/47.json")));
    // Bad input.
    writeMesh(tmp("bare.off").toStdString(), coarse);  // no labels beside it or in it
    r = runCli({"transfer-labels", tmp("bare.off"), mesh, "--out", tmp("x.json")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("bare.off has no labels"), r.err.constData());
    r = runCli({"transfer-labels", mesh, tmp("46_coarse.off"), "--out", tmp("46_coarse.off")});
    QCOMPARE(r.code, 1);
    QCOMPARE(readMesh(tmp("46_coarse.off").toStdString()).numFaces(), coarse.numFaces());
    for (const QStringList& bad :
         {QStringList{"--samples", "0"}, QStringList{"--max-distance", "0"}, QStringList{"--align", "pca"}}) {
      r = runCli(QStringList{"transfer-labels", mesh, tmp("46_coarse.off"), "--out", tmp("x.json")} + bad);
      QCOMPARE(r.code, 1);
      QVERIFY2(r.err.contains(bad[0].toUtf8()), r.err.constData());
    }
    QVERIFY(!QFile::exists(tmp("x.json")));
    r = runCli({"transfer-labels", example("glasses"), tmp("coarse"), "--out", example("glasses")});
    QCOMPARE(r.code, 1);
    r = runCli({"transfer-labels", mesh, tmp("46_coarse.off")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--out"), r.err.constData());
  }

  void pointLabelsBothWays() {
    const QString mesh = example("octopus/125.off"), truth = example("octopus/125_labels.txt");
    const Mesh m = readMesh(mesh.toStdString());
    CliRun r = runCli(
        {"point-labels", mesh, truth, "--to-points", "--count", "5000", "--out", tmp("125_points.ply"), "--json"});
    QCOMPARE(r.code, 0);
    QJsonObject j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["points"].toInt(), 5000);
    QCOMPARE(j["labelled_points"].toInt(), 5000);
    r = runCli({"point-labels", mesh, tmp("125_points.ply"), "--out", tmp("125_from_points.json"), "--json"});
    QCOMPARE(r.code, 0);
    j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["far_faces"].toInt(), 0);
    QCOMPARE(j["labelled_faces"].toInt(), m.numFaces());
    const double median = j["median_distance_spacings"].toDouble();
    QVERIFY2(median > 0.3 && median < 0.7, qPrintable(QString::number(median)));  // 0.47 for uniform points
    r = runCli({"compare", mesh, tmp("125_from_points.json"), truth, "--match", "names", "--json"});
    QCOMPARE(r.code, 0);
    const double agreement = QJsonDocument::fromJson(r.out).object()["agreement"].toDouble();
    QVERIFY2(agreement > 97.0 && agreement < 100.0, qPrintable(QString::number(agreement)));
    // ShapeNet part's pair: ids only, the id -> name list printed.
    r = runCli({"point-labels", mesh, truth, "--to-points", "--out", tmp("125.pts"), "--seed", "3"});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("2048 points") && r.out.contains("125.seg") && r.out.contains("0 = "), r.out.constData());
    QCOMPARE(test::readWholeFile(tmp("125.pts")).count('\n'), 2048);
    r = runCli(
        {"point-labels", mesh, tmp("125.pts"), tmp("125.seg"), "--out", tmp("125_from_pts.seg"), "--neighbours", "1"});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("from the points of"), r.out.constData());
    // Bad input: points moved away (another frame), a .pts without its labels, options of the other direction,
    // an output over an input, no --out.
    QByteArray far;  // the points 1000 units along x, with a label column
    for (const QByteArray& line : test::readWholeFile(tmp("125.pts")).split('\n')) {
      const QList<QByteArray> v = line.split(' ');
      if (v.size() == 3) far += QByteArray::number(v[0].toDouble() + 1000.0) + " " + v[1] + " " + v[2] + " 0\n";
    }
    QFile f(tmp("far.txt"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(far);
    f.close();
    r = runCli({"point-labels", mesh, tmp("far.txt"), "--out", tmp("far.json")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("far.txt") && r.err.contains("do not lie on the mesh"), r.err.constData());
    QVERIFY(!QFile::exists(tmp("far.json")));
    r = runCli({"point-labels", mesh, tmp("125.pts"), "--out", tmp("125_from_pts.json")});  // finds 125.seg
    QCOMPARE(r.code, 0);
    QCOMPARE(readLabels(tmp("125_from_pts.json").toStdString(), m).numLabels(), 2);
    QVERIFY(QFile::copy(tmp("125.pts"), tmp("alone.pts")));
    r = runCli({"point-labels", mesh, tmp("alone.pts"), "--out", tmp("x.json")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("no label column"), r.err.constData());
    r = runCli({"point-labels", mesh, tmp("125_points.ply"), "--out", tmp("x.json"), "--count", "10"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--to-points"), r.err.constData());
    r = runCli({"point-labels", mesh, truth, "--to-points", "--out", tmp("x.ply"), "--neighbours", "3"});
    QCOMPARE(r.code, 1);
    r = runCli({"point-labels", mesh, tmp("125_points.ply"), "--out", tmp("x.json"), "--neighbours", "0"});
    QCOMPARE(r.code, 1);
    r = runCli({"point-labels", mesh, tmp("125_points.ply"), "--out", tmp("125_points.ply")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("is an input of this command"), r.err.constData());
    r = runCli({"point-labels", mesh, tmp("125_points.ply")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--out"), r.err.constData());
    QVERIFY(!QFile::exists(tmp("x.json")) && !QFile::exists(tmp("x.ply")));
    // Folders: both octopuses to points (.txt) and back; a folder without POINTSDIR, a format that is none.
    r = runCli({"point-labels", example("octopus"), "--to-points", "--format", "txt", "--out", tmp("oct_points")});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("sampled 2 shapes"), r.out.constData());
    QVERIFY(QFile::exists(tmp("oct_points/125.txt")));
    r = runCli({"point-labels", example("octopus"), tmp("oct_points"), "--out", tmp("oct_labels")});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("labelled 2 shapes"), r.out.constData());
    QCOMPARE(readLabels(tmp("oct_labels/125.json").toStdString(), m).numLabels(), 2);  // ids: "0", "1"
    r = runCli({"point-labels", example("octopus"), "--out", tmp("oct_none")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("POINTSDIR"), r.err.constData());
    r = runCli({"point-labels", example("octopus"), "--to-points", "--format", "xyz", "--out", tmp("oct_xyz")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--format must be ply, txt or pts"), r.err.constData());
    r = runCli({"point-labels", example("octopus"), tmp("empty_points_dir"), "--out", tmp("oct_none")});
    QCOMPARE(r.code, 1);
    QVERIFY(!QFileInfo::exists(tmp("oct_none")) && !QFileInfo::exists(tmp("oct_xyz")));
  }

  // split-label: the octopus's three pieces of leg become leg, leg 2, leg 3 (the same faces as leg before);
  // the order decides the names, not the faces; the folder mode; bad input.
  void splitLabelGivesEachPieceALabel() {
    const QString mesh = example("octopus/125.off"), truth = example("octopus/125_labels.txt");
    const Mesh m = readMesh(mesh.toStdString());
    const Labeling t = readLabels(truth.toStdString(), m);
    const int leg = t.findLabel("leg");
    QVERIFY(leg >= 0);
    CliRun r = runCli({"split-label", mesh, truth, "--label", "leg", "--out", tmp("split.json"), "--json"});
    QCOMPARE(r.code, 0);
    QCOMPARE(QJsonDocument::fromJson(r.out).object()["new_labels"].toArray().size(), 2);
    const Labeling s = readLabels(tmp("split.json").toStdString(), m);
    QCOMPARE(s.numLabels(), t.numLabels() + 2);
    QCOMPARE(s.names.back(), std::string("leg 3"));
    for (int f = 0; f < m.numFaces(); ++f) {
      const std::string& name = s.names[static_cast<std::size_t>(s.faceLabels[f])];
      QCOMPARE(name.rfind("leg", 0) == 0, t.faceLabels[f] == leg);
    }
    r = runCli({"split-label", mesh, truth, "--label", "leg", "--out", tmp("split_z.json"), "--order", "z"});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("leg -> leg, leg 2, leg 3"), r.out.constData());
    // The folder: both octopuses, their files in OUTDIR.
    r = runCli({"split-label", example("octopus"), "--label", "leg", "--out", tmp("split_dir")});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("split leg in 2 of 2 label files"), r.out.constData());
    QCOMPARE(readLabels(tmp("split_dir/125.json").toStdString(), m).faceLabels, s.faceLabels);
    // Bad input.
    r = runCli({"split-label", mesh, truth, "--out", tmp("x.json")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--label NAME is required"), r.err.constData());
    r = runCli({"split-label", mesh, truth, "--label", "wing", "--out", tmp("x.json")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("125_labels.txt") && r.err.contains("wing"), r.err.constData());
    r = runCli({"split-label", mesh, truth, "--label", "leg", "--out", tmp("x.json"), "--order", "w"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--order must be area, x, y or z"), r.err.constData());
    r = runCli({"split-label", mesh, truth, "--label", "leg", "--out", truth});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("is an input of this command"), r.err.constData());
    r = runCli({"split-label", example("octopus"), "--label", "leg", "--out", example("octopus")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("is the input folder"), r.err.constData());
    QVERIFY(!QFile::exists(tmp("x.json")));
  }

  void compareBadInput() {
    // Labels of another mesh: exit 1 naming the file; a bad --match; a missing reference.
    CliRun r = runCli(
        {"compare", example("octopus/125.off"), example("glasses/52_labels.txt"), example("octopus/125_labels.txt")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("52_labels.txt"), r.err.constData());
    r = runCli({"compare", example("octopus/125.off"), example("octopus/125_labels.txt"),
                example("octopus/125_labels.txt"), "--match", "fuzzy"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--match must be auto, names or best"), r.err.constData());
    r = runCli({"compare", example("octopus/125.off"), example("octopus/125_labels.txt"), tmp("missing.seg")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("missing.seg"), r.err.constData());
    QVERIFY(!QFile::exists(tmp("missing.seg")));
    // --differences-out the reference itself: refused before anything is written.
    const QString ref = tmp("ref_labels.txt");
    QVERIFY(QFile::copy(example("octopus/125_labels.txt"), ref));
    const QByteArray before = test::readWholeFile(ref);
    r = runCli(
        {"compare", example("octopus/125.off"), example("octopus/125_labels.txt"), ref, "--differences-out", ref});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--differences-out " + ref.toUtf8() + " is an input"), r.err.constData());
    QCOMPARE(test::readWholeFile(ref), before);
  }

  void unknownOptionSuggestsTheNearest() {
    CliRun r = runCli({"eval", "coseg", "somewhere", "--labels", "3", "--segment-feature", "both"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("unknown option --segment-feature (did you mean --segment-features?)"), r.err.constData());
    QVERIFY2(r.err.contains("the options are --json, --set-sizes"), r.err.constData());
    r = runCli({"info", example("octopus/125.off"), "--jsno=1"});  // a swap is two edits
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("unknown option --jsno (did you mean --json?); the options are --labels, --json"),
             r.err.constData());
    r = runCli({"info", example("octopus/125.off"), "--frobnicate=1"});  // nothing near: no suggestion
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("unknown option --frobnicate; the options are --labels, --json"), r.err.constData());
  }

  void importPartNetShapes() {
    // The example glasses cut into one OBJ per label (export --per-label), laid out as a PartNet shape folder
    // (objs/ and a part tree), imported back: the same faces, vertices (welded), areas and labels.
    const QString mesh = example("glasses/46.off"), truth = example("glasses/46_labels.txt");
    const QString shape = tmp("partnet/data/4601"), pieces = tmp("partnet/pieces");
    QVERIFY(QDir().mkpath(shape + "/objs"));
    CliRun r = runCli({"export", mesh, truth, "--out", pieces, "--per-label", "--format", "obj"});
    QCOMPARE(r.code, 0);
    QVERIFY(QFile::copy(pieces + "/46_lens.obj", shape + "/objs/new-0.obj"));
    QVERIFY(QFile::copy(pieces + "/46_skeleton.obj", shape + "/objs/original-1.obj"));
    QFile tree(shape + "/result_after_merging.json");
    QVERIFY(tree.open(QIODevice::WriteOnly));
    tree.write(R"([{"name": "glasses", "id": 0, "children": [{"name": "frame", "id": 1, "children": [
        {"name": "lens", "id": 2, "objs": ["new-0"]}, {"name": "skeleton", "id": 3, "objs": ["original-1"]}]}]}])");
    tree.close();
    r = runCli({"import-partnet", shape, "--out", tmp("partnet/4601.ply"), "--level", "2", "--json"});
    QCOMPARE(r.code, 0);
    const QJsonObject j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["labels"].toArray().size(), 2);
    QCOMPARE(j["labels"].toArray()[0].toString(), QString("frame/lens"));
    QCOMPARE(j["pieces"].toInt(), 2);
    QCOMPARE(j["category"].toString(), QString());
    auto info = [&](const QString& m, const QString& l) {
      const CliRun i = runCli({"info", m, "--labels", l, "--json"});
      return QJsonDocument::fromJson(i.out).object();
    };
    const QJsonObject before = info(mesh, truth), after = info(tmp("partnet/4601.ply"), tmp("partnet/4601.json"));
    QCOMPARE(after["faces"].toInt(), before["faces"].toInt());
    QCOMPARE(after["vertices"].toInt(), before["vertices"].toInt());  // the cut vertices welded back
    auto vertices = [&](const QString& m) {
      return QJsonDocument::fromJson(runCli({"info", m, "--json"}).out).object()["vertices"].toInt();
    };
    const int cut = vertices(pieces + "/46_lens.obj") + vertices(pieces + "/46_skeleton.obj");
    QVERIFY(cut > before["vertices"].toInt());  // the boundary's vertices are in both pieces
    QCOMPARE(j["welded_vertices"].toInt(), cut - before["vertices"].toInt());
    QCOMPARE(after["components"].toInt(), before["components"].toInt());
    for (int k = 0; k < 2; ++k) {
      const QJsonObject a = after["labels"].toArray()[k].toObject(), b = before["labels"].toArray()[k].toObject();
      QCOMPARE(a["name"].toString(), "frame/" + b["name"].toString());
      QCOMPARE(a["faces"].toInt(), b["faces"].toInt());
      QVERIFY(std::abs(a["area"].toDouble() - b["area"].toDouble()) < 1e-12);
    }
    // Instances: the two pieces are two parts of one name at depth 1 in this tree.
    QFile second(shape + "/result.json");
    QVERIFY(second.open(QIODevice::WriteOnly));
    second.write(R"([{"name": "glasses", "children": [{"name": "half", "objs": ["new-0"]},
        {"name": "half", "objs": ["original-1"]}]}])");
    second.close();
    r = runCli({"import-partnet", shape, "--hierarchy", shape + "/result.json", "--instances", "--out",
                tmp("partnet/4601_halves.ply"), "--json"});
    QCOMPARE(r.code, 0);
    const QJsonArray halves = QJsonDocument::fromJson(r.out).object()["labels"].toArray();
    QCOMPARE(halves.size(), 2);
    QCOMPARE(halves[1].toString(), QString("half 2"));
    // Level 1: one label; --no-weld: the pieces stay apart.
    r = runCli({"import-partnet", shape, "--out", tmp("partnet/4601_l1.off"), "--no-weld"});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("1 labels at level 1") && r.out.contains("(0 welded)"), r.out.constData());
    // A data folder: every shape folder to OUTDIR/<id>.ply + .json; the category filter counts the others.
    r = runCli({"import-partnet", tmp("partnet/data"), "--out", tmp("partnet/all"), "--format", "off"});
    QCOMPARE(r.code, 0);
    QVERIFY(QFile::exists(tmp("partnet/all/4601.off")) && QFile::exists(tmp("partnet/all/4601.json")));
    r = runCli({"import-partnet", tmp("partnet/data"), "--out", tmp("partnet/all_glb"), "--format", "glb"});
    QCOMPARE(r.code, 0);
    r = runCli({"info", tmp("partnet/all_glb/4601.glb")});  // the mesh, with the labels of the .json beside it
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("(glb)") && r.out.contains("labels from") && r.out.contains("4601.json"),
             r.out.constData());
    r = runCli({"import-partnet", tmp("partnet/data"), "--out", tmp("partnet/chairs"), "--category", "Chair"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("in category Chair"), r.err.constData());
    QVERIFY(!QDir(tmp("partnet/chairs")).exists());
    // Bad input: a missing piece (named), an option of the other form, an output over the tree, no --out.
    QVERIFY(QFile::remove(shape + "/objs/original-1.obj"));
    r = runCli({"import-partnet", shape, "--out", tmp("partnet/broken.ply")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("original-1.obj") && r.err.contains("missing"), r.err.constData());
    QVERIFY(!QFile::exists(tmp("partnet/broken.ply")));
    r = runCli({"import-partnet", shape, "--out", tmp("partnet/x.ply"), "--category", "Chair"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--category and --format are for a folder") && r.err.contains("usage:"), r.err.constData());
    r = runCli(
        {"import-partnet", shape, "--out", tmp("partnet/x.ply"), "--labels-out", shape + "/result_after_merging.json"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("is a file of the PartNet folder"), r.err.constData());
    QVERIFY(QFile(shape + "/result_after_merging.json").size() > 0);
    r = runCli({"import-partnet", shape});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--out is required"), r.err.constData());
  }

  void everyOptionIsInTheUsage() {
    // The usage line a command prints (`--help`, and after a usage error) names every option the command
    // takes: the options come from the command's own list (the unknown-option message), so an option added to
    // a command but not to its usage line fails here. Every command of `partscope-cli --help` is checked.
    const QStringList commands = {
        "clean-labels",     "compare",         "convert",     "correspond",     "coseg",
        "eval coseg",       "eval guided",     "eval labels", "eval partial",   "eval retrieval",
        "eval supervised",  "export",          "info",        "label",          "partial",
        "point-labels",     "rename-labels",   "split-label", "train",          "vertex-labels",
        "import-partnet",   "transfer-labels", "symmetry",    "mirror-labels",  "grow-label",
        "consensus-labels", "cut-label",       "segments",    "smooth-boundary"};
    const CliRun help = runCli({"--help"});
    QCOMPARE(help.code, 0);
    int listed = 0;  // one line per command: its name, then what it does
    for (const QByteArray& line : help.out.split('\n'))
      if (line.startsWith("  ")) {
        ++listed;
        const QString text = QString::fromUtf8(line.mid(2));
        QVERIFY2(
            std::any_of(commands.begin(), commands.end(), [&](const QString& c) { return text.startsWith(c + ' '); }),
            line.constData());
      }
    QCOMPARE(listed, static_cast<int>(commands.size()));  // a new command joins the list above
    const QRegularExpression optionName("--([a-z0-9-]+)");
    for (const QString& command : commands) {
      QStringList args = command.split(' ');
      const CliRun usage = runCli(args + QStringList{"--help"});
      QCOMPARE(usage.code, 0);
      // The usage is the block before the first blank line, wrapped at 100 columns outside brackets.
      const QString block = QString::fromUtf8(usage.out).section("\n\n", 0, 0);
      for (const QString& line : block.split('\n'))
        QVERIFY2(line.size() <= 100 || !line.trimmed().contains(' '), qPrintable(command + ": " + line));
      const QString usageLine = block.split('\n').replaceInStrings(QRegularExpression("^ +"), "").join(' ');
      QVERIFY2(usageLine.startsWith("usage: partscope-cli " + command), qPrintable(usageLine));
      const CliRun r = runCli(args + QStringList{"--zz-no-such-option=1"});
      QCOMPARE(r.code, 1);
      const QString err = QString::fromUtf8(r.err);
      const qsizetype from = err.indexOf("the options are ");
      QVERIFY2(from >= 0, qPrintable(command + ": " + err));
      const QString options = err.mid(from, err.indexOf('\n', from) - from);
      int checked = 0;
      for (auto m = optionName.globalMatch(options); m.hasNext(); ++checked) {
        const QString name = m.next().captured(1);
        const QRegularExpression inUsage("--" + QRegularExpression::escape(name) + "(?![a-z0-9-])");
        QVERIFY2(usageLine.contains(inUsage), qPrintable(command + ": --" + name + " is not in the usage line"));
      }
      QVERIFY2(checked > 0, qPrintable(command + ": " + options));
    }
  }
};

QTEST_GUILESS_MAIN(TestCliMesh)
#include "test_cli_mesh.moc"
