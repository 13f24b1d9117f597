// partscope-cli coseg / eval coseg, run as a subprocess on examples/glasses (6 shapes): exit codes,
// report.json, the .seg files (one label per face, labels in [0, L)), and the eval JSON keys;
// eval labels scores coseg's files exactly as eval coseg scores the run.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>
#include <cmath>
#include <filesystem>
#include <map>

#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "methods/coseg/shape_segments.h"
#include "cli_test_support.h"
#include "test_support.h"

using namespace partscope;

namespace {
using test::CliRun;
using test::runCli;
QString glasses() { return QString::fromStdString((test::examples() / "glasses").string()); }
bool haveGlasses() { return std::filesystem::is_regular_file(test::examples() / "glasses" / "46.off"); }
}  // namespace

class TestCliCoseg : public QObject {
  Q_OBJECT
  QTemporaryDir m_dir;

 private slots:
  void cosegWritesReportAndSegFiles() {
    if (!haveGlasses()) QSKIP("examples/glasses not found");
    const QString out = m_dir.filePath("out");
    const CliRun r = runCli({"coseg", glasses(), "--labels", "3", "--out", out, "--cache", m_dir.filePath("cache")});
    QVERIFY2(r.code == 0, r.err.constData());
    QFile rep(out + "/report.json");
    QVERIFY(rep.open(QIODevice::ReadOnly));
    QJsonParseError perr;
    const QJsonObject j = QJsonDocument::fromJson(rep.readAll(), &perr).object();
    QCOMPARE(perr.error, QJsonParseError::NoError);
    const QJsonArray shapes = j["shapes"].toArray();
    QCOMPARE(shapes.size(), 6);
    const int L = j["labels"].toInt();
    QVERIFY(L >= 1 && L <= 3);
    std::map<int, int> used;  // label -> faces over the set
    for (const auto& sv : shapes) {
      const QJsonObject s = sv.toObject();
      QVERIFY2(s["used"].toBool(), qPrintable(s["status"].toString()));
      const std::string name = s["name"].toString().toStdString();
      const Mesh mesh = readMesh(test::examples() / "glasses" / (name + ".off"));
      QCOMPARE(s["faces"].toInt(), mesh.numFaces());
      QFile seg(out + "/" + QString::fromStdString(name) + ".seg");
      QVERIFY2(seg.open(QIODevice::ReadOnly | QIODevice::Text), qPrintable(seg.fileName()));
      int lines = 0;
      while (!seg.atEnd()) {
        const QByteArray line = seg.readLine().trimmed();
        if (line.isEmpty()) continue;
        bool ok = false;
        const int label = line.toInt(&ok);
        QVERIFY2(ok && label >= 0 && label < L, line.constData());
        ++used[label];
        ++lines;
      }
      QCOMPARE(lines, mesh.numFaces());
      QVERIFY(QFile::exists(out + "/" + QString::fromStdString(name) + "_initial.seg"));
    }
    // A co-segmentation that put every face of every shape into one class would be broken.
    QVERIFY2(used.size() >= 2, "all faces got the same label");
  }

  void labelRangeRunsEveryL() {
    // --labels 2-3: one folder per L, each the same as a run with that single L; a table on stdout and in
    // sweep.json to choose L by.
    if (!haveGlasses()) QSKIP("examples/glasses not found");
    const QString sweep = m_dir.filePath("sweep"), single = m_dir.filePath("single3"), cache = m_dir.filePath("cache");
    CliRun r = runCli({"coseg", glasses(), "--labels", "2-3", "--out", sweep, "--cache", cache});
    QVERIFY2(r.code == 0, r.err.constData());
    QVERIFY2(r.out.contains("log-likelihood") && r.out.contains("L = 2..3"), r.out.constData());
    r = runCli({"coseg", glasses(), "--labels", "3", "--out", single, "--cache", cache});
    QVERIFY2(r.code == 0, r.err.constData());
    auto readAll = [](const QString& path) {
      QFile f(path);
      return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    };
    for (const char* id : {"46", "47", "52", "53", "58", "60"}) {
      const QByteArray a = readAll(sweep + "/L3/" + id + ".seg");
      QVERIFY2(!a.isEmpty(), id);
      QCOMPARE(a, readAll(single + "/" + id + ".seg"));
      QVERIFY(!readAll(sweep + "/L2/" + id + ".seg").isEmpty());
    }
    const QJsonObject j = QJsonDocument::fromJson(readAll(sweep + "/sweep.json")).object();
    const QJsonArray runs = j["runs"].toArray();
    QCOMPARE(runs.size(), 2);
    for (int k = 0; k < 2; ++k) {
      const QJsonObject run = runs[k].toObject();
      QCOMPARE(run["labels_requested"].toInt(), 2 + k);
      const QJsonObject rep = QJsonDocument::fromJson(readAll(sweep + QString("/L%1/report.json").arg(2 + k))).object();
      QCOMPARE(run["labels"].toInt(), rep["labels"].toInt());
      QCOMPARE(run["cluster_sizes"].toArray(), rep["cluster_sizes"].toArray());
      QVERIFY(run.contains("model_log_likelihood") && run.contains("clusters_in_fewer_than_half_the_shapes"));
    }
    // Bad ranges and a guided range: exit 1 with the reason, nothing written.
    for (const QString& bad : {QString("3-2"), QString("2-x"), QString("0-3"), QString("1-30")}) {
      r = runCli({"coseg", glasses(), "--labels", bad, "--out", m_dir.filePath("badsweep"), "--cache", cache});
      QCOMPARE(r.code, 1);
      QVERIFY2(r.err.contains("--labels A-B needs"), r.err.constData());
    }
    r = runCli({"coseg", glasses(), "--labels", "2-3", "--guided", "--out", m_dir.filePath("badsweep")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("not a range"), r.err.constData());
    QVERIFY(!QFileInfo::exists(m_dir.filePath("badsweep")));
  }

  void evalJsonHasDocumentedKeys() {
    if (!haveGlasses()) QSKIP("examples/glasses not found");
    for (const char* set : {"thesis", "intrinsic"}) {
      const CliRun r = runCli({"eval", "coseg", glasses(), "--labels", "3", "--json", "--descriptors", set, "--cache",
                               m_dir.filePath("cache")});
      QVERIFY2(r.code == 0, r.err.constData());
      QJsonParseError perr;
      const QJsonObject j = QJsonDocument::fromJson(r.out, &perr).object();
      QCOMPARE(perr.error, QJsonParseError::NoError);
      for (const char* key :
           {"folder", "labels", "labels_requested", "segments", "sigma", "cluster_sizes", "cluster_shapes",
            "initial_mean", "refined_mean", "matching", "shapes", "truth_labels", "timings", "options", "seconds"})
        QVERIFY2(j.contains(key), key);
      QCOMPARE(j["options"].toObject()["descriptors"].toString(), QString(set));
      QCOMPARE(j["shapes"].toArray().size(), 6);
      const double init = j["initial_mean"].toDouble(), ref = j["refined_mean"].toDouble();
      QVERIFY(init >= 0.0 && init <= 100.0 && ref >= 0.0 && ref <= 100.0);
      QCOMPARE(j["truth_labels"].toArray().size(), 3);
      // Per cluster, the shapes that have it: 1..6, and a cluster in fewer than 3 of the 6 is noted.
      const QJsonArray clusterShapes = j["cluster_shapes"].toArray();
      QCOMPARE(clusterShapes.size(), j["labels"].toInt());
      for (int c = 0; c < clusterShapes.size(); ++c) {
        const int k = clusterShapes[c].toInt();
        QVERIFY(k >= 1 && k <= 6);
        bool noted = false;
        for (const auto& nv : j["notes"].toArray())
          noted |= nv.toString().startsWith(QString("cluster %1 is in only").arg(c));
        QCOMPARE(noted, 2 * k < 6);
      }
      for (const auto& sv : j["shapes"].toArray()) {
        const QJsonObject s = sv.toObject();
        QVERIFY(s.contains("initial") && s.contains("refined"));
      }
    }
  }

  // eval labels reads coseg's label files and gives the refined score eval coseg reports (one
  // matching for the set); a missing result scores 0; the truth folder itself is refused.
  void evalLabelsScoresFilesAsEvalCosegDoes() {
    if (!haveGlasses()) QSKIP("examples/glasses not found");
    const QString out = m_dir.filePath("eval-labels"), cache = m_dir.filePath("cache");
    QCOMPARE(runCli({"coseg", glasses(), "--labels", "3", "--out", out, "--cache", cache}).code, 0);
    const CliRun ev = runCli({"eval", "coseg", glasses(), "--labels", "3", "--json", "--cache", cache});
    QVERIFY2(ev.code == 0, ev.err.constData());
    const QJsonObject e = QJsonDocument::fromJson(ev.out).object();
    CliRun r = runCli({"eval", "labels", out, glasses(), "--json"});
    QVERIFY2(r.code == 0, r.err.constData());
    QJsonObject j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["matching"].toString(), QString("set"));
    QCOMPARE(j["evaluated"].toInt(), 6);
    QVERIFY2(std::abs(j["mean"].toDouble() - e["refined_mean"].toDouble()) < 1e-9,
             qPrintable(QString("%1 vs %2").arg(j["mean"].toDouble()).arg(e["refined_mean"].toDouble())));
    const QJsonArray shapes = j["shapes"].toArray(), evShapes = e["shapes"].toArray();
    for (int k = 0; k < 6; ++k) {
      QCOMPARE(shapes[k].toObject()["name"].toString(), evShapes[k].toObject()["name"].toString());
      QVERIFY(std::abs(shapes[k].toObject()["accuracy"].toDouble() - evShapes[k].toObject()["refined"].toDouble()) <
              1e-9);
      QVERIFY(shapes[k].toObject()["result"].toString().endsWith(".json"));
    }
    // Per-shape matching can only score each shape as high or higher than one matching for all.
    r = runCli({"eval", "labels", out, glasses(), "--json", "--match", "shape"});
    QCOMPARE(r.code, 0);
    const QJsonArray perShape = QJsonDocument::fromJson(r.out).object()["shapes"].toArray();
    for (int k = 0; k < 6; ++k)
      QVERIFY(perShape[k].toObject()["accuracy"].toDouble() >= shapes[k].toObject()["accuracy"].toDouble() - 1e-9);
    // The benchmark's measures per shape are compare's on that shape (they match no labels). (The mean IoU is not:
    // eval labels averages over the set's vocabulary, compare over the shape's own labels.)
    const QString name = perShape[1].toObject()["name"].toString();
    const CliRun c = runCli({"compare", glasses() + "/" + name + ".off", out + "/" + name + ".json",
                             glasses() + "/" + name + "_labels.txt", "--json", "--match", "best"});
    QVERIFY2(c.code == 0, c.err.constData());
    const QJsonObject cj = QJsonDocument::fromJson(c.out).object();
    QVERIFY(perShape[1].toObject()["iou"].toDouble() > 0.0);
    QCOMPARE(perShape[1].toObject()["segmentation"].toObject(), [&] {
      QJsonObject o = cj["segmentation"].toObject();
      o.remove("segments_from");
      return o;
    }());
    const QJsonObject means = j["segmentation_means"].toObject();
    double ri = 0.0;
    for (const auto& sv : shapes) ri += sv.toObject()["segmentation"].toObject()["rand_index_error"].toDouble();
    QVERIFY(std::abs(means["rand_index_error"].toDouble() - ri / 6) < 1e-12);
    QVERIFY(j["mean_iou"].toDouble() > 0.0 && j["mean_iou"].toDouble() <= 100.0);
    QVERIFY2(std::abs(j["mean_iou"].toDouble() - e["refined_mean_iou"].toDouble()) < 1e-9,  // the same set matching
             qPrintable(QString("%1 vs %2").arg(j["mean_iou"].toDouble()).arg(e["refined_mean_iou"].toDouble())));
    // A shape without a result file scores 0 and says why.
    const QString first = shapes[0].toObject()["name"].toString();
    QVERIFY(QFile::remove(out + "/" + first + ".json"));
    QVERIFY(QFile::remove(out + "/" + first + ".seg"));  // else the .seg is read
    r = runCli({"eval", "labels", out, glasses(), "--json"});
    QCOMPARE(r.code, 0);
    j = QJsonDocument::fromJson(r.out).object();
    const QJsonObject missing = j["shapes"].toArray()[0].toObject();
    QCOMPARE(missing["accuracy"].toDouble(), 0.0);
    QVERIFY2(missing["problem"].toString().contains("no result file"), qPrintable(missing["problem"].toString()));
    // The ground truth is not a result; a bad --match is a usage error.
    r = runCli({"eval", "labels", glasses(), glasses()});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("same folder"), r.err.constData());
    r = runCli({"eval", "labels", out, glasses(), "--match", "cluster"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--match must be set, shape or names"), r.err.constData());
  }

  void baggingReachesTheReport() {
    if (!haveGlasses()) QSKIP("examples/glasses not found");
    CliRun r = runCli(
        {"eval", "coseg", glasses(), "--labels", "3", "--json", "--bagging", "5", "--cache", m_dir.filePath("cache")});
    QVERIFY2(r.code == 0, r.err.constData());
    const QJsonObject j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["options"].toObject()["bagging_rounds"].toInt(), 5);
    QVERIFY2(j["notes"].toArray().contains(
                 QString("stage 3: consensus of 5 of 5 bags of the shapes (average linkage on 1 - co-association)")),
             r.out.constData());
    r = runCli({"eval", "coseg", glasses(), "--labels", "3", "--bagging", "-1"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--bagging N must be >= 0"), r.err.constData());
  }

  void ensembleReachesTheReport() {
    if (!haveGlasses()) QSKIP("examples/glasses not found");
    CliRun r = runCli(
        {"eval", "coseg", glasses(), "--labels", "3", "--json", "--ensemble", "3", "--cache", m_dir.filePath("cache")});
    QVERIFY2(r.code == 0, r.err.constData());
    const QJsonObject j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["options"].toObject()["ensemble_runs"].toInt(), 3);
    const QJsonArray agreement = j["ensemble_agreement"].toArray();
    QCOMPARE(agreement.size(), 2);  // the runs with seeds 2 and 3 against seed 1's
    for (const auto& a : agreement) QVERIFY(a.toDouble() > 0.0 && a.toDouble() <= 1.0 + 1e-12);
    QVERIFY(j["timings"].toObject().contains("ensemble: runs with seeds 2..3 and the vote"));
    QCOMPARE(j["ensemble_seed"].toInt(), 1);  // the vote is written over the reference run
    r = runCli({"eval", "coseg", glasses(), "--labels", "3", "--json", "--ensemble", "3", "--ensemble-mode", "medoid",
                "--cache", m_dir.filePath("cache")});
    QVERIFY2(r.code == 0, r.err.constData());
    const QJsonObject m = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(m["options"].toObject()["ensemble_mode"].toString(), QString("medoid"));
    QCOMPARE(m["ensemble_agreement"].toArray().size(), 3);
    QVERIFY(m["ensemble_seed"].toInt() >= 1 && m["ensemble_seed"].toInt() <= 3);
    r = runCli({"eval", "coseg", glasses(), "--labels", "3", "--ensemble", "3", "--ensemble-mode", "mean"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--ensemble-mode"), r.err.constData());
    r = runCli({"eval", "coseg", glasses(), "--labels", "3", "--ensemble", "0"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--ensemble N must be >= 1"), r.err.constData());
  }

  void mapDrawAndSeedReachTheReport() {
    if (!haveGlasses()) QSKIP("examples/glasses not found");
    const QString cache = m_dir.filePath("map_cache");
    auto run = [&](QStringList extra) {
      CliRun r = runCli(
          QStringList{"eval", "coseg", glasses(), "--labels", "3", "--json", "--map-affinity", "--cache", cache} +
          extra);
      if (r.code != 0) qWarning("%s", r.err.constData());
      return QJsonDocument::fromJson(r.out).object();
    };
    auto fromCache = [](const QJsonObject& j) { return j["map_affinity"].toObject()["from_cache"].toBool(); };
    // The even draw has no seed: a run at another seed reads the maps the first one wrote.
    const QJsonObject even1 = run({"--map-draw", "even", "--seed", "1"});
    QCOMPARE(even1["options"].toObject()["map_draw"].toString(), QString("even"));
    QVERIFY(!fromCache(even1));
    QVERIFY(fromCache(run({"--map-draw", "even", "--seed", "2"})));
    // The random draw follows the seed, or --map-seed when given.
    const QJsonObject random1 = run({"--seed", "1"});
    QCOMPARE(random1["options"].toObject()["map_draw"].toString(), QString("random"));
    QVERIFY(!fromCache(random1));  // not the even draw's maps
    QVERIFY(!fromCache(run({"--seed", "2"})));
    const QJsonObject mapSeed1 = run({"--seed", "3", "--map-seed", "1"});
    QVERIFY(fromCache(mapSeed1));
    QCOMPARE(mapSeed1["options"].toObject()["map_seed"].toInt(), 1);
    CliRun r = runCli({"eval", "coseg", glasses(), "--labels", "3", "--map-affinity", "--map-draw", "grid"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--map-draw"), r.err.constData());
    r = runCli({"eval", "coseg", glasses(), "--labels", "3", "--map-affinity", "--map-seed", "-1"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--map-seed N must be >= 0"), r.err.constData());
    r = runCli({"eval", "coseg", glasses(), "--labels", "3", "--map-affinity", "--map-samples", "59"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--map-samples N must be >= 60"), r.err.constData());
    r = runCli(
        {"eval", "coseg", glasses(), "--labels", "3", "--map-affinity", "--map-draw", "even", "--map-seed", "2"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--map-seed has no effect with --map-draw even"), r.err.constData());
    r = runCli({"coseg", glasses(), "--labels", "3", "--out", m_dir.filePath("no_maps"), "--map-draw", "even"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("need --map-affinity"), r.err.constData());
    QVERIFY(!QFileInfo::exists(m_dir.filePath("no_maps")));
  }

  void segmentsCsvListsEverySegment() {
    if (!haveGlasses()) QSKIP("examples/glasses not found");
    const QString csvPath = m_dir.filePath("segments.csv");
    const CliRun r = runCli({"eval",
                             "coseg",
                             glasses(),
                             "--labels",
                             "3",
                             "--json",
                             "--segments-csv",
                             csvPath,
                             "--refine-rounds",
                             "2",
                             "--gaussian-components",
                             "3",
                             "--rich-model-dims",
                             "3",
                             "--merge-opposite-sides",
                             "--segment-context",
                             "--min-cluster-coverage",
                             "0.5",
                             "--segment-features",
                             "supervised",
                             "--clustering",
                             "matches",
                             "--synchronize-labels",
                             "--position-features",
                             "--refine-segments",
                             "--cache",
                             m_dir.filePath("cache")});
    QVERIFY2(r.code == 0, r.err.constData());
    const QJsonObject j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j["options"].toObject()["refine_rounds"].toInt(), 2);
    QCOMPARE(j["options"].toObject()["gaussian_components"].toInt(), 3);
    QCOMPARE(j["options"].toObject()["rich_model_dims"].toInt(), 3);
    bool richNote = false;
    for (const QJsonValue& n : j["notes"].toArray())
      richNote |= n.toString().startsWith("stages 4-5 (rich class models): 3 principal components of 70 supervised");
    QVERIFY2(richNote, QJsonDocument(j["notes"].toArray()).toJson().constData());
    QVERIFY(j["options"].toObject()["merge_opposite_sides"].toBool());
    QVERIFY(j["options"].toObject()["segment_context"].toBool());
    QCOMPARE(j["options"].toObject()["min_cluster_coverage"].toDouble(), 0.5);
    QCOMPARE(j["options"].toObject()["segment_features"].toString(), QString("supervised"));
    QCOMPARE(j["options"].toObject()["clustering"].toString(), QString("matches"));
    QVERIFY(j["options"].toObject()["synchronize_labels"].toBool());
    QVERIFY(j["options"].toObject()["position_features"].toBool());
    QCOMPARE(j["options"].toObject()["refine_unit"].toString(), QString("segments"));
    const QJsonObject sync = j["label_sync"].toObject();
    QVERIFY(sync["sweeps"].toInt() >= 1);
    QVERIFY(sync["agreement_after"].toDouble() >= sync["agreement_before"].toDouble());
    QCOMPARE(j["dissimilarity_term_medians"].toArray().size(), 5);
    QFile f(csvPath);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
    QVERIFY(lines[0].startsWith("shape,segment,area_fraction,cluster,truth,truth_share,nearest,x0"));
    QVERIFY(lines[0].endsWith(",refined,refined_share"));
    // One row per candidate segment; per shape the area fractions sum to 1; clusters in [0, L).
    QCOMPARE(lines.size() - 1, j["segments"].toInt());
    QMap<QByteArray, double> areaPerShape;
    for (int k = 1; k < lines.size(); ++k) {
      const QList<QByteArray> c = lines[k].split(',');
      QVERIFY(c.size() >= 8);
      QVERIFY(c[6].toInt() >= 0 && c[6].toInt() < lines.size() - 1 && c[6].toInt() != k - 1);
      areaPerShape[c[0]] += c[2].toDouble();
      const int cluster = c[3].toInt();
      QVERIFY(cluster >= 0 && cluster < j["labels"].toInt());
      QVERIFY(c[5].toDouble() > 0.0 && c[5].toDouble() <= 1.0);
      // Last two columns: the segment's majority refined label and its share (a majority of L labels).
      const int refined = c[c.size() - 2].toInt();
      const double share = c[c.size() - 1].toDouble();
      QVERIFY(refined >= 0 && refined < j["labels"].toInt());
      QVERIFY(share >= 1.0 / j["labels"].toInt() - 1e-9 && share <= 1.0 + 1e-12);
    }
    QCOMPARE(areaPerShape.size(), 6);
    for (double a : areaPerShape) QVERIFY(std::abs(a - 1.0) < 1e-6);
    const CliRun bad = runCli({"eval", "coseg", glasses(), "--labels", "3", "--refine-rounds", "0", "--no-cache"});
    QCOMPARE(bad.code, 1);
    QVERIFY(bad.err.contains("--refine-rounds"));
    const CliRun badComponents =
        runCli({"eval", "coseg", glasses(), "--labels", "3", "--gaussian-components", "0", "--no-cache"});
    QCOMPARE(badComponents.code, 1);
    QVERIFY(badComponents.err.contains("--gaussian-components"));
    const CliRun badDims =
        runCli({"eval", "coseg", glasses(), "--labels", "3", "--rich-model-dims", "-1", "--no-cache"});
    QCOMPARE(badDims.code, 1);
    QVERIFY2(badDims.err.contains("--rich-model-dims K must be >= 0"), badDims.err.constData());
    // More components than the supervised columns have: refused before any descriptor is computed.
    const CliRun tooMany = runCli(
        {"eval", "coseg", glasses(), "--labels", "3", "--rich-model-dims", "71", "--cache", m_dir.filePath("cache")});
    QCOMPARE(tooMany.code, 1);
    QVERIFY2(tooMany.err.contains("ask for 71 principal components of the 70 supervised descriptor columns"),
             tooMany.err.constData());
    // An integer beyond int is refused, not wrapped (4294967298 would have become L = 2).
    const CliRun wide = runCli({"eval", "coseg", glasses(), "--labels", "4294967298", "--no-cache"});
    QCOMPARE(wide.code, 1);
    QVERIFY2(wide.err.contains("--labels expects an integer between"), wide.err.constData());
    const CliRun badFeatures =
        runCli({"eval", "coseg", glasses(), "--labels", "3", "--segment-features", "deep", "--no-cache"});
    QCOMPARE(badFeatures.code, 1);
    QVERIFY(badFeatures.err.contains("--segment-features"));
    const CliRun badTerm = runCli({"eval", "coseg", glasses(), "--labels", "3", "--data-term", "svm", "--no-cache"});
    QCOMPARE(badTerm.code, 1);
    QVERIFY(badTerm.err.contains("--data-term"));
  }

  // --segment-features both (candidate RSB) reaches the options and keeps the thesis's five eq. 4.3
  // terms (supervised replaces the three histogram terms by one: two medians are then 0).
  void segmentFeaturesBothKeepsTheThesisTerms() {
    if (!haveGlasses()) QSKIP("examples/glasses not found");
    const QString cache = m_dir.filePath("cache");
    const CliRun both =
        runCli({"eval", "coseg", glasses(), "--labels", "3", "--json", "--segment-features", "both", "--cache", cache});
    QVERIFY2(both.code == 0, both.err.constData());
    const QJsonObject j = QJsonDocument::fromJson(both.out).object();
    QCOMPARE(j["options"].toObject()["segment_features"].toString(), QString("both"));
    const QJsonArray medians = j["dissimilarity_term_medians"].toArray();
    QCOMPARE(medians.size(), 5);
    for (const QJsonValue& m : medians) QVERIFY2(m.toDouble() > 0.0, both.out.constData());
  }

  // --oracle-stage3 (diagnostic): every segment's cluster is its majority ground-truth label, so the
  // initial labeling IS the segment oracle, per shape; stages 4-5 still run on every shape (the
  // refined scores move); too few labels is a usage error naming the folder.
  void oracleStage3StartsFromTheSegmentOracle() {
    if (!haveGlasses()) QSKIP("examples/glasses not found");
    const CliRun r = runCli(
        {"eval", "coseg", glasses(), "--labels", "3", "--json", "--oracle-stage3", "--cache", m_dir.filePath("cache")});
    QVERIFY2(r.code == 0, r.err.constData());
    const QJsonObject j = QJsonDocument::fromJson(r.out).object();
    QVERIFY(j["options"].toObject()["example_segments_only"].toBool());
    QVERIFY(std::abs(j["initial_mean"].toDouble() - j["segment_oracle_mean"].toDouble()) < 1e-6);
    bool refinedMoved = false;
    for (const auto& sv : j["shapes"].toArray()) {
      const QJsonObject s = sv.toObject();
      QVERIFY(std::abs(s["initial"].toDouble() - s["segment_oracle"].toDouble()) < 1e-6);
      QVERIFY(s["segment_oracle"].toDouble() < 100.0);  // segments mix parts: not the truth itself
      refinedMoved |= std::abs(s["refined"].toDouble() - s["initial"].toDouble()) > 1e-6;
    }
    QVERIFY(refinedMoved);
    const CliRun few = runCli({"eval", "coseg", glasses(), "--labels", "2", "--oracle-stage3", "--no-cache"});
    QCOMPARE(few.code, 1);
    QVERIFY(few.err.contains("--oracle-stage3") && few.err.contains("glasses"));
  }

  // --guided: one labelled glasses shape and two without labels; the two get the example's label
  // names. eval guided: JSON keys, accuracies in range, bad --examples.
  void guidedCosegCarriesTheExampleLabels() {
    if (!haveGlasses()) QSKIP("examples/glasses not found");
    namespace fs = std::filesystem;
    const fs::path in = m_dir.filePath("guided-in").toStdString();
    fs::create_directories(in);
    const fs::path src = test::examples() / "glasses";
    for (const char* f : {"46.off", "46_labels.txt", "47.off", "52.off"}) fs::copy_file(src / f, in / f);
    const QString out = m_dir.filePath("guided-out");
    const CliRun r = runCli({"coseg", QString::fromStdString(in.string()), "--guided", "--out", out, "--no-cache"});
    QVERIFY2(r.code == 0, r.err.constData());
    QVERIFY(r.out.contains("guided by 1 labelled shapes"));
    QFile rep(out + "/report.json");
    QVERIFY(rep.open(QIODevice::ReadOnly));
    const QJsonObject j = QJsonDocument::fromJson(rep.readAll()).object();
    QVERIFY(j["guided"].toBool());
    const QJsonArray names = j["label_names"].toArray();
    QCOMPARE(j["labels"].toInt(), names.size());
    QCOMPARE(j["shapes"].toArray()[0].toObject()["example"].toBool(), true);
    QCOMPARE(j["shapes"].toArray()[1].toObject()["example"].toBool(), false);
    QFile lab(out + "/47.json");
    QVERIFY(lab.open(QIODevice::ReadOnly));
    const QByteArray text = lab.readAll();
    for (const auto& n : names) QVERIFY2(text.contains(n.toString().toUtf8()), qPrintable(n.toString()));
    // --labels below the examples' vocabulary, and a folder without any label file.
    const CliRun few =
        runCli({"coseg", QString::fromStdString(in.string()), "--guided", "--labels", "1", "--out", out, "--no-cache"});
    QCOMPARE(few.code, 1);
    QVERIFY(few.err.contains("fewer than"));
    fs::remove(in / "46_labels.txt");
    const CliRun none = runCli({"coseg", QString::fromStdString(in.string()), "--guided", "--out", out, "--no-cache"});
    QCOMPARE(none.code, 1);
    QVERIFY(none.err.contains("labelled shape"));

    const CliRun ev = runCli({"eval", "guided", glasses(), "--examples", "1", "--runs", "2", "--json", "--no-cache"});
    QVERIFY2(ev.code == 0, ev.err.constData());
    const QJsonObject e = QJsonDocument::fromJson(ev.out).object();
    QCOMPARE(e["runs"].toArray().size(), 2);
    QCOMPARE(e["runs"].toArray()[0].toObject()["shapes"].toArray().size(), 5);
    QVERIFY(e["supervised_mean"].isNull());
    for (const char* k : {"initial_mean", "refined_mean"}) QVERIFY(e[k].toDouble() >= 0.0 && e[k].toDouble() <= 100.0);
    const CliRun zero = runCli({"eval", "guided", glasses(), "--examples", "0", "--no-cache"});
    QCOMPARE(zero.code, 1);
    const CliRun all = runCli({"eval", "guided", glasses(), "--examples", "6", "--no-cache"});
    QCOMPARE(all.code, 1);
    QVERIFY(all.err.contains("leaves none"));
  }

  // segments: one shape's candidate segments as a label file (one label per segment, the same segments as core
  // segmentShape, the app's Segments tool); --json lists their areas; bad input is named and nothing is written.
  void segmentsOfOneShape() {
    if (!haveGlasses()) QSKIP("examples/glasses not found");
    const QString mesh = glasses() + "/46.off", out = m_dir.filePath("46_segments.json");
    CliRun r = runCli({"segments", mesh, "--out", out, "--json"});
    QVERIFY2(r.code == 0, r.err.constData());
    const QJsonObject j = QJsonDocument::fromJson(r.out).object();
    const Mesh m = readMesh(mesh.toStdString());
    const ShapeSegments expected = segmentShape(m);
    QCOMPARE(j["segments"].toInt(), expected.count);
    QCOMPARE(j["area_percent"].toArray().size(), static_cast<qsizetype>(expected.count));
    double sum = 0.0;
    for (const auto v : j["area_percent"].toArray()) {
      QVERIFY(v.toDouble() >= 3.0 - 1e-9);  // the smallest segment, 3% by default
      sum += v.toDouble();
    }
    QVERIFY(std::abs(sum - 100.0) < 1e-6);
    const Labeling written = readLabels(out.toStdString(), m);
    QCOMPARE(written.faceLabels, expected.segments);
    QCOMPARE(QString::fromStdString(written.names.front()), QString("segment 1"));
    // The segments like each one: core's similarSegments at the default threshold, 1-based; a larger threshold
    // finds at least as many.
    const std::vector<std::vector<int>> like = similarSegments(m, expected);
    QCOMPARE(j["like"].toArray().size(), static_cast<qsizetype>(expected.count));
    QCOMPARE(j["like_threshold"].toDouble(), SimilarSegmentOptions{}.maxDissimilarity);
    std::size_t pairs = 0;
    for (int s = 0; s < expected.count; ++s) {
      const QJsonArray ids = j["like"].toArray()[s].toArray();
      QCOMPARE(ids.size(), static_cast<qsizetype>(like[static_cast<std::size_t>(s)].size()));
      for (qsizetype k = 0; k < ids.size(); ++k)
        QCOMPARE(ids[k].toInt(), like[static_cast<std::size_t>(s)][static_cast<std::size_t>(k)] + 1);
      pairs += like[static_cast<std::size_t>(s)].size();
    }
    r = runCli({"segments", mesh, "--out", out, "--like-threshold", "10", "--json"});
    QVERIFY2(r.code == 0, r.err.constData());
    std::size_t widerPairs = 0;
    for (const auto v : QJsonDocument::fromJson(r.out).object()["like"].toArray()) widerPairs += v.toArray().size();
    QCOMPARE(widerPairs, static_cast<std::size_t>(expected.count * (expected.count - 1)));  // eq. 4.3 is under 10
    QVERIFY(widerPairs >= pairs);
    // A coarser setting: fewer segments, each at least 10%.
    r = runCli({"segments", mesh, "--out", out, "--min-area", "10", "--bandwidth", "0.12", "--json"});
    QVERIFY2(r.code == 0, r.err.constData());
    QVERIFY(QJsonDocument::fromJson(r.out).object()["segments"].toInt() < expected.count);
    // --split N, twice: core's splitSegment of segment N, in order (the second numbers count the first's pieces).
    r = runCli({"segments", mesh, "--out", out, "--split", "1", "--split", "2", "--json"});
    QVERIFY2(r.code == 0, r.err.constData());
    const ShapeSegments split = splitSegment(m, splitSegment(m, expected, 0), 1);
    QCOMPARE(readLabels(out.toStdString(), m).faceLabels, split.segments);
    QCOMPARE(QJsonDocument::fromJson(r.out).object()["segments"].toInt(), split.count);
    // Bad input: named, exit 1, nothing written.
    const QString none = m_dir.filePath("none.json");
    for (const char* n : {"0", "99", "one"}) {
      r = runCli({"segments", mesh, "--out", none, "--split", n});
      QCOMPARE(r.code, 1);
      QVERIFY2(r.err.contains("--split") && r.err.contains("46.off"), r.err.constData());
    }
    r = runCli({"segments", glasses(), "--out", m_dir.filePath("split_folder"), "--split", "1"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--split"), r.err.constData());
    r = runCli({"segments", mesh, "--out", none, "--like-threshold", "-1"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--like-threshold"), r.err.constData());
    r = runCli({"segments", mesh, "--out", none, "--bandwidth", "0"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--bandwidth"), r.err.constData());
    r = runCli({"segments", mesh, "--out", none, "--min-area", "100"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--min-area"), r.err.constData());
    r = runCli({"segments", mesh});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--out"), r.err.constData());
    r = runCli({"segments", mesh, "--out", mesh});
    QCOMPARE(r.code, 1);
    const QString broken = m_dir.filePath("broken.off");
    QVERIFY(test::writeWholeFile(broken, "OFF\n3 1 0\n0 0 0\n1 0 0\n"));
    r = runCli({"segments", broken, "--out", none});
    QVERIFY(r.code != 0);
    QVERIFY2(r.err.contains("broken.off"), r.err.constData());
    QVERIFY(!QFileInfo::exists(none));
    // A folder: every mesh to OUTDIR/NAME.json, the same segments as one by one.
    const QString outDir = m_dir.filePath("glasses_segments");
    r = runCli({"segments", glasses(), "--out", outDir, "--json"});
    QVERIFY2(r.code == 0, r.err.constData());
    const QJsonArray shapes = QJsonDocument::fromJson(r.out).object()["shapes"].toArray();
    QCOMPARE(shapes.size(), 6);
    QCOMPARE(readLabels((outDir + "/46.json").toStdString(), m).faceLabels, expected.segments);
    r = runCli({"segments", glasses(), "--out", glasses()});  // beside the meshes: would shadow their label files
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("the segments"), r.err.constData());
  }

  void badArgumentsExitOne() {
    if (!haveGlasses()) QSKIP("examples/glasses not found");
    CliRun r = runCli({"coseg", glasses(), "--labels", "3"});  // no --out
    QCOMPARE(r.code, 1);
    QVERIFY(r.err.contains("--out"));
    r = runCli({"eval", "coseg", glasses(), "--labels", "3", "--descriptors", "bogus", "--no-cache"});
    QCOMPARE(r.code, 1);
    QVERIFY(r.err.contains("--descriptors"));
    r = runCli({"coseg", glasses(), "--labels", "3", "--out", m_dir.filePath("c"), "--clustering", "bogus"});
    QCOMPARE(r.code, 1);
    QVERIFY(r.err.contains("--clustering"));
    // --out the shapes folder itself: <name>.json would overwrite or shadow the shapes' label files.
    const QString copy = m_dir.filePath("in_place");
    QVERIFY(QDir().mkpath(copy));
    for (const QString& f : QDir(glasses()).entryList(QDir::Files))
      QVERIFY(QFile::copy(glasses() + "/" + f, copy + "/" + f));
    const QStringList before = QDir(copy).entryList(QDir::Files);
    r = runCli({"coseg", copy, "--labels", "3", "--out", copy + "/.", "--no-cache"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("is the input folder"), r.err.constData());
    QCOMPARE(QDir(copy).entryList(QDir::Files), before);
    // --guidance only means something to a guided run: elsewhere it is refused, not ignored.
    r = runCli({"coseg", glasses(), "--labels", "3", "--out", m_dir.filePath("g"), "--guidance", "nearest"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("this run is not --guided"), r.err.constData());
    QVERIFY(!QFileInfo::exists(m_dir.filePath("g")));
    r = runCli({"coseg", glasses(), "--labels", "2-3", "--out", m_dir.filePath("g"), "--guidance", "nearest"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("this run is not --guided"), r.err.constData());
    r = runCli({"eval", "coseg", glasses(), "--labels", "3", "--guidance", "nearest"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("unknown option --guidance"), r.err.constData());
    // Every method flag is accepted by both commands (they share one list).
    const QString variantOut = m_dir.filePath("variants");
    r = runCli({"coseg", glasses(), "--labels", "3", "--out", variantOut, "--local-scaling", "7", "--clustering",
                "ward", "--diffusion-time", "0", "--balance-terms", "--refine-rounds", "2", "--cache",
                m_dir.filePath("cache")});
    QVERIFY2(r.code == 0, r.err.constData());
    QFile report(variantOut + "/report.json");
    QVERIFY(report.open(QIODevice::ReadOnly));
    const QJsonObject opts = QJsonDocument::fromJson(report.readAll()).object()["options"].toObject();
    QCOMPARE(opts["clustering"].toString(), QString("ward"));
    QCOMPARE(opts["local_scaling"].toInt(), 7);
    QCOMPARE(opts["refine_rounds"].toInt(), 2);
    QCOMPARE(opts["balance_terms"].toBool(), true);
    // --clustering subspace (candidate LRR) reaches the report, with the rank it used (L).
    r = runCli({"eval", "coseg", glasses(), "--labels", "3", "--json", "--clustering", "subspace", "--cache",
                m_dir.filePath("cache")});
    QVERIFY2(r.code == 0, r.err.constData());
    const QJsonObject sub = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(sub["options"].toObject()["clustering"].toString(), QString("subspace"));
    bool noted = false;
    for (const auto& note : sub["notes"].toArray())
      noted = noted || note.toString().startsWith("stage 3 (subspace): rank 3 of ");
    QVERIFY2(noted, r.out.constData());
  }
};

QTEST_GUILESS_MAIN(TestCliCoseg)
#include "test_cli_coseg.moc"
