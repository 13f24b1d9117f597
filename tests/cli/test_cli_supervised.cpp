// partscope-cli train / label / correspond / eval supervised (thesis chapter 3), run as a
// subprocess on examples/glasses (6 small labelled shapes, 3.1K-5K faces) with reduced boosting
// (--rounds 30, --faces-per-shape 300) so the whole file runs in well under a minute: the files
// each command writes (model, one label per face, probability rows summing to 1, correspondence
// report), the eval JSON keys and ranges, grid-search weights inside the grid, --seed
// determinism, and bad input (broken training labels, corrupt / truncated / tampered / foreign
// model files, missing meshes) with the exit codes of app/cli/cli.h.
#include <QDir>
#include <QRegularExpression>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "cli_test_support.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "mesh/shape_set.h"
#include "methods/supervised/supervised.h"
#include "grid_search_values.h"
#include "test_support.h"

using namespace partscope;
namespace fs = std::filesystem;
using test::CliRun;
using test::runCli;

namespace {
const char* const kShapes[] = {"46", "47", "52", "53", "58", "60"};
const char* const kHeldOut = "60";  // not in the training folder; labelled by the trained model

fs::path glassesDir() { return test::examples() / "glasses"; }
bool haveGlasses() {
  for (const char* s : kShapes)
    if (!fs::is_regular_file(glassesDir() / (std::string(s) + ".off"))) return false;
  return true;
}
QString q(const fs::path& p) { return QString::fromStdString(p.string()); }
QString glassesMesh(const char* id) { return q(glassesDir() / (std::string(id) + ".off")); }

using partscope::test::gridSearchReachable;
bool inGrid(double x, const std::vector<double>& values) {
  return std::any_of(values.begin(), values.end(),
                     [x](double g) { return std::abs(x - g) <= 1e-9 * std::max(1.0, std::abs(g)); });
}
// w_theta and w_l on their grids; w_eta on its grid, or the untouched default when fewer than two
// validation shapes leave no pair to search it on.
QString weightsProblem(double theta, double length, double eta, int validationShapes) {
  const GridSearchOptions g;
  if (!inGrid(theta, gridSearchReachable(g.thetaGrid, g.refineFactor)))
    return QString("w_theta %1 not in grid").arg(theta);
  if (!inGrid(length, gridSearchReachable(g.lengthGrid, g.refineFactor)))
    return QString("w_l %1 not in grid").arg(length);
  if (validationShapes < 2) {
    if (eta != JointWeights{}.eta) return QString("w_eta %1 changed without validation pairs").arg(eta);
  } else if (!inGrid(eta, gridSearchReachable(g.etaGrid, g.refineFactor))) {
    return QString("w_eta %1 not in grid").arg(eta);
  }
  return {};
}

// Labels of a label file read against its mesh: one per face, all labelled, ids in [0, K).
QString labelFileProblem(const QString& labels, const Mesh& mesh, const std::vector<std::string>& vocabulary) {
  Labeling l;
  try {
    l = readLabels(labels.toStdString(), mesh);
  } catch (const std::exception& e) {
    return QString("cannot read %1: %2").arg(labels, e.what());
  }
  if (static_cast<int>(l.faceLabels.size()) != mesh.numFaces()) return "not one label per face in " + labels;
  for (int id : l.faceLabels)
    if (id < 0 || id >= static_cast<int>(l.names.size())) return "unlabelled or out-of-range face in " + labels;
  for (const auto& n : l.names)
    if (std::find(vocabulary.begin(), vocabulary.end(), n) == vocabulary.end())
      return QString("label '%1' of %2 is not in the model").arg(QString::fromStdString(n), labels);
  return {};
}

QJsonObject parseJson(const QByteArray& bytes, QString* error) {
  QJsonParseError perr;
  const QJsonDocument d = QJsonDocument::fromJson(bytes, &perr);
  if (perr.error != QJsonParseError::NoError || !d.isObject()) *error = "not a JSON object: " + perr.errorString();
  return d.object();
}
}  // namespace

class TestCliSupervised : public QObject {
  Q_OBJECT
  QTemporaryDir m_dir;
  QString m_model;  // trained once in initTestCase on the 5 shapes other than kHeldOut
  QString m_trainStdout;
  QString tmp(const QString& n) const { return m_dir.filePath(n); }
  QStringList cache() const { return {"--cache", tmp("cache")}; }
  // Copies the given glasses shapes (mesh + labels) into a fresh folder of the temp dir.
  QString shapeFolder(const QString& name, const std::vector<std::string>& ids) const {
    const fs::path d = tmp(name).toStdString();
    fs::remove_all(d);
    fs::create_directories(d);
    for (const auto& id : ids)
      for (const std::string& f : {id + ".off", id + "_labels.txt"}) fs::copy_file(glassesDir() / f, d / f);
    return q(d);
  }

 private slots:
  void initTestCase() {
    if (!haveGlasses()) QSKIP("examples/glasses not found");
    QVERIFY(m_dir.isValid());
    std::vector<std::string> train;
    for (const char* s : kShapes)
      if (std::string(s) != kHeldOut) train.push_back(s);
    const QString folder = shapeFolder("train", train);
    m_model = tmp("glasses.model");
    const CliRun r = runCli(QStringList{"train", folder, "--out", m_model, "--seed", "3", "--quiet", "--rounds", "30",
                                        "--faces-per-shape", "300"} +
                            cache());
    QVERIFY2(r.code == 0, r.err.constData());
    m_trainStdout = QString::fromUtf8(r.out);
  }

  void trainWritesModel() {
    QVERIFY(QFileInfo(m_model).size() > 0);
    QVERIFY2(m_trainStdout.contains("trained on 5 shapes (4 learn, 1 grid search)"), qPrintable(m_trainStdout));
    // One grid-search shape: no validation pair, and the report says w_eta was not searched.
    QVERIFY2(m_trainStdout.contains("w_eta not searched"), qPrintable(m_trainStdout));
    // The file is a model the library reads back, with the training folder's label vocabulary.
    const SupervisedModel m = readSupervisedModel(m_model.toStdString());
    const ShapeSet set = loadShapeSet(tmp("train").toStdString());
    QCOMPARE(set.numLoaded(), 5);
    std::set<std::string> expected(set.vocabulary.begin(), set.vocabulary.end()), got(m.labels.begin(), m.labels.end());
    QVERIFY(expected == got);
    QCOMPARE(static_cast<int>(m.labelClassifiers.size()), static_cast<int>(m.labels.size()));
    QVERIFY(!m.pairClassifier.stumps.empty());
    QCOMPARE(m.trainingShapes, 4);
    // --rounds reached the label classifiers (at most 30 stumps each).
    for (const auto& c : m.labelClassifiers) QVERIFY(!c.stumps.empty() && c.stumps.size() <= 30);
    // The weights the grid search chose (1 validation shape: w_eta keeps its default).
    const QString problem = weightsProblem(m.weights.theta, m.weights.length, m.weights.eta, 1);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
  }

  void labelWritesLabelsAndProbabilities() {
    const SupervisedModel m = readSupervisedModel(m_model.toStdString());
    const QString mesh = glassesMesh(kHeldOut);
    const Mesh shape = readMesh(mesh.toStdString());
    const QString labels = tmp("held_out_labels.txt"), prob = tmp("held_out_prob.txt");
    const QString truth = q(glassesDir() / (std::string(kHeldOut) + "_labels.txt"));
    const CliRun r = runCli(
        QStringList{"label", m_model, mesh, "--out", labels, "--probabilities", prob, "--truth", truth, "--quiet"} +
        cache());
    QVERIFY2(r.code == 0, r.err.constData());
    const QString problem = labelFileProblem(labels, shape, m.labels);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    // Probabilities: a header naming the model's labels, then one row per face summing to 1.
    const QList<QByteArray> lines = test::readWholeFile(prob).split('\n');
    QVERIFY(lines.size() > 1 && lines[0].startsWith('#'));
    for (const auto& name : m.labels) QVERIFY(lines[0].contains(QByteArray::fromStdString(name)));
    int rows = 0;
    for (int i = 1; i < lines.size(); ++i) {
      const QByteArray line = lines[i].trimmed();
      if (line.isEmpty()) continue;
      const QList<QByteArray> cols = line.split(' ');
      QCOMPARE(cols.size(), static_cast<qsizetype>(m.labels.size()));
      double sum = 0;
      for (const auto& c : cols) {
        bool ok = false;
        const double p = c.toDouble(&ok);
        QVERIFY2(ok && p >= 0.0 && p <= 1.0, line.constData());
        sum += p;
      }
      QVERIFY2(std::abs(sum - 1.0) < 1e-4, line.constData());  // printed with 6 significant digits
      ++rows;
    }
    QCOMPARE(rows, shape.numFaces());
    // The held-out shape against its ground truth: the report line is there, and a model that
    // learnt nothing (one label everywhere, ~60% here) would not reach 80%.
    const QString out = QString::fromUtf8(r.out);
    const QRegularExpressionMatch acc =
        QRegularExpression(R"(labeling accuracy \(eq. 4.12\) against .*: ([0-9.]+)%)").match(out);
    QVERIFY2(acc.hasMatch(), qPrintable(out));
    QVERIFY2(acc.captured(1).toDouble() > 80.0, qPrintable(out));
  }

  // label MODEL DIR --out OUTDIR: one JSON label file per mesh, each scored against the label file
  // beside it, and the mean; an unreadable mesh is skipped and named; OUTDIR = DIR is refused.
  void labelFolderWritesOneFilePerMesh() {
    const QString in = shapeFolder("label_folder", {"47", "52", "58"});
    QVERIFY(test::writeWholeFile(in + "/broken.off", "OFF\n3 1 0\n0 0 0\n"));
    QVERIFY(test::writeWholeFile(in + "/58.json", "{\"format\": "));  // found first: 58 is labelled, not scored
    const QString out = tmp("label_folder_out");
    CliRun r = runCli(QStringList{"label", m_model, in, "--out", out} + cache());
    QVERIFY2(r.code == 0, r.err.constData());
    QVERIFY2(r.out.contains("labelled 3 of 4 meshes") && r.out.contains("mean accuracy"), r.out.constData());
    QVERIFY2(r.err.contains("broken.off"), r.err.constData());
    QVERIFY2(r.err.contains("not scored") && r.err.contains("58.json"), r.err.constData());
    QVERIFY2(r.out.contains("over the 2 with a label file"), r.out.constData());
    // stderr is a pipe here: progress comes as whole lines, without carriage returns.
    QVERIFY2(!r.err.contains(char(13)) && r.err.contains("% alpha-beta swap\n"), r.err.constData());
    for (const char* id : {"47", "52", "58"}) {
      const Mesh mesh = readMesh(glassesMesh(id).toStdString());
      const Labeling l = readLabels((out + "/" + id + ".json").toStdString(), mesh);
      QCOMPARE(static_cast<int>(l.faceLabels.size()), mesh.numFaces());
      QVERIFY(std::none_of(l.faceLabels.begin(), l.faceLabels.end(), [](int x) { return x < 0; }));
    }
    QVERIFY(!QFile::exists(out + "/broken.json"));
    r = runCli(QStringList{"label", m_model, in, "--out", in} + cache());
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("input folder"), r.err.constData());
    r = runCli(QStringList{"label", m_model, in, "--out", out, "--truth", in + "/47_labels.txt"} + cache());
    QCOMPARE(r.code, 1);
    // 47.obj beside 47.off: both would write 47.json, so both are skipped, each line naming both files.
    QVERIFY(QFile::copy(in + "/47.off", in + "/47.obj"));
    const QString out2 = tmp("label_folder_out2");
    r = runCli(QStringList{"label", m_model, in, "--out", out2} + cache());
    QVERIFY2(r.code == 0, r.err.constData());
    QVERIFY2(r.out.contains("labelled 2 of 5 meshes"), r.out.constData());
    QVERIFY2(r.err.count("47.obj and 47.off have the same name") == 2, r.err.constData());
    QVERIFY(!QFile::exists(out2 + "/47.json"));
  }
  void labelRefusesToReplaceItsInputs() {
    // --out = --truth would score the labels against themselves (it printed 100%); --out = the mesh
    // would replace it. Both are usage errors, and the files stay as they were.
    const QString truth = tmp("own_truth.txt");
    QVERIFY(QFile::copy(q(glassesDir() / "46_labels.txt"), truth));
    const QByteArray before = test::readWholeFile(truth);
    CliRun r = runCli(QStringList{"label", m_model, glassesMesh("46"), "--out", truth, "--truth", truth} + cache());
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--out " + truth.toUtf8() + " is an input"), r.err.constData());
    QCOMPARE(test::readWholeFile(truth), before);
    const QString mesh = tmp("own_mesh.off");
    QVERIFY(QFile::copy(glassesMesh("46"), mesh));
    r = runCli(QStringList{"label", m_model, mesh, "--out", mesh} + cache());
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("is an input of this command (" + mesh.toUtf8() + ")"), r.err.constData());
    QCOMPARE(readMesh(mesh.toStdString()).numFaces(), readMesh(glassesMesh("46").toStdString()).numFaces());
    // train --out onto a label file of the training folder.
    const QString in = shapeFolder("train_over_labels", {"47", "52"});
    const QByteArray labels = test::readWholeFile(in + "/47_labels.txt");
    r = runCli(QStringList{"train", in, "--out", in + "/47_labels.txt", "--no-grid-search", "--quiet"} + cache());
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("is an input of this command"), r.err.constData());
    QCOMPARE(test::readWholeFile(in + "/47_labels.txt"), labels);
  }
  void labelReportsForeignTruthVocabulary() {
    // A ground truth with a label the model does not know: a warning naming it, not a failure.
    const QString truth = tmp("foreign_truth.txt");
    QByteArray bytes = test::readWholeFile(q(glassesDir() / "46_labels.txt"));
    QVERIFY(bytes.startsWith("lens\n"));
    bytes.replace(0, 4, "wheel");
    QVERIFY(test::writeWholeFile(truth, bytes));
    const CliRun r =
        runCli(QStringList{"label", m_model, glassesMesh("46"), "--out", tmp("46.txt"), "--truth", truth, "--quiet"} +
               cache());
    QVERIFY2(r.code == 0, r.err.constData());
    QVERIFY2(r.err.contains("'wheel' is not in the model"), r.err.constData());
  }

  void correspondWritesBothLabelsAndReport() {
    const SupervisedModel m = readSupervisedModel(m_model.toStdString());
    const Mesh a = readMesh(glassesMesh("46").toStdString()), b = readMesh(glassesMesh(kHeldOut).toStdString());
    for (const bool content : {true, false}) {
      const QString out = tmp(content ? "corr" : "corr_nocontent");
      QStringList args{"correspond", m_model, glassesMesh("46"), glassesMesh(kHeldOut), "--out", out, "--json"};
      if (!content) args << "--no-content";
      const CliRun r = runCli(args + cache());
      QVERIFY2(r.code == 0, r.err.constData());
      const QString la = out + "/46_labels.json", lb = out + "/" + kHeldOut + "_labels.json";
      QString problem = labelFileProblem(la, a, m.labels);
      QVERIFY2(problem.isEmpty(), qPrintable(problem));
      problem = labelFileProblem(lb, b, m.labels);
      QVERIFY2(problem.isEmpty(), qPrintable(problem));
      QString error;
      const QJsonObject rep = parseJson(test::readWholeFile(out + "/correspondence.json"), &error);
      QVERIFY2(error.isEmpty(), qPrintable(error));
      QCOMPARE(parseJson(r.out, &error), rep);  // --json prints the report it wrote
      QCOMPARE(rep["content"].toBool(), content);
      QCOMPARE(rep["labels_a"].toString(), la);
      QCOMPARE(rep["labels_b"].toString(), lb);
      if (content)
        QVERIFY(rep["inter_mesh_arcs"].toInt() > 0);
      else
        QCOMPARE(rep["inter_mesh_arcs"].toInt(), 0);
      // Parts: every label used on either shape, area fractions summing to 1 on each shape,
      // "matched" exactly when the label has segments on both; the labels agree with the files.
      const Labeling fa = readLabels(la.toStdString(), a), fb = readLabels(lb.toStdString(), b);
      std::set<std::string> usedA, usedB;
      for (int id : fa.faceLabels) usedA.insert(fa.names[id]);
      for (int id : fb.faceLabels) usedB.insert(fb.names[id]);
      double areaA = 0, areaB = 0;
      std::set<std::string> reported;
      for (const auto& pv : rep["parts"].toArray()) {
        const QJsonObject p = pv.toObject();
        const std::string name = p["label"].toString().toStdString();
        reported.insert(name);
        const int sa = p["segments_a"].toInt(), sb = p["segments_b"].toInt();
        QCOMPARE(sa > 0, usedA.count(name) == 1);
        QCOMPARE(sb > 0, usedB.count(name) == 1);
        QCOMPARE(p["matched"].toBool(), sa > 0 && sb > 0);
        areaA += p["area_a"].toDouble();
        areaB += p["area_b"].toDouble();
      }
      std::set<std::string> used = usedA;
      used.insert(usedB.begin(), usedB.end());
      QVERIFY(reported == used);
      QVERIFY(std::abs(areaA - 1.0) < 1e-9 && std::abs(areaB - 1.0) < 1e-9);
    }
    // Two meshes with the same file name: both label files are kept (_a / _b).
    const QString copy = shapeFolder("same_name", {"46"}) + "/46.off";
    const CliRun r = runCli(QStringList{"correspond", m_model, glassesMesh("46"), copy, "--out", tmp("corr_same"),
                                        "--quiet", "--no-content"} +
                            cache());
    QVERIFY2(r.code == 0, r.err.constData());
    QVERIFY(QFile::exists(tmp("corr_same/46_a_labels.json")) && QFile::exists(tmp("corr_same/46_b_labels.json")));
  }

  void evalJsonKeysGridAndSeed() {
    const QStringList args =
        QStringList{"eval", "supervised", q(glassesDir()), "--runs", "2", "--seed", "7", "--rounds", "30", "--json"} +
        cache();
    const CliRun r = runCli(args);
    QVERIFY2(r.code == 0, r.err.constData());
    QString error;
    const QJsonObject j = parseJson(r.out, &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    for (const char* key : {"correspondence_mean", "labeling_mean", "knowledge_only_correspondence_mean",
                            "knowledge_only_labeling_mean"}) {
      QVERIFY2(j[key].isDouble(), key);
      QVERIFY2(j[key].toDouble() >= 0.0 && j[key].toDouble() <= 100.0, key);
    }
    QVERIFY(j["seconds"].isDouble() && j["seconds"].toDouble() >= 0.0);
    QVERIFY(j["grid_search"].toBool());
    const QJsonArray runs = j["runs"].toArray();
    QCOMPARE(runs.size(), 2);
    double corr = 0;
    for (const auto& rv : runs) {
      const QJsonObject run = rv.toObject();
      for (const char* key : {"correspondence_mean", "labeling_mean", "knowledge_only_correspondence_mean"})
        QVERIFY2(run[key].toDouble() >= 0.0 && run[key].toDouble() <= 100.0, key);
      corr += run["correspondence_mean"].toDouble();
      // The split covers the 6 shapes once: 60% train (3 learn + 1 grid search), 40% test.
      std::multiset<QString> names;
      for (const char* part : {"train", "validation", "test"})
        for (const auto& n : run[part].toArray()) names.insert(n.toString());
      QCOMPARE(names.size(), std::size(kShapes));
      for (const char* s : kShapes) QCOMPARE(names.count(s), std::size_t(1));
      QCOMPARE(run["test"].toArray().size(), 2);
      QCOMPARE(run["pairs"].toInt(), 1);
      const QJsonObject w = run["weights"].toObject();
      const QString problem = weightsProblem(w["theta"].toDouble(), w["length"].toDouble(), w["eta"].toDouble(),
                                             run["validation"].toArray().size());
      QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }
    QVERIFY(std::abs(corr / 2 - j["correspondence_mean"].toDouble()) < 1e-9);
    // Same seed again: the same splits, weights and accuracies to the last digit (the descriptors
    // now come from the cache, so this also checks cached == computed).
    const CliRun again = runCli(args);
    QVERIFY2(again.code == 0, again.err.constData());
    QJsonObject j2 = parseJson(again.out, &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    for (const char* key :
         {"correspondence_mean", "labeling_mean", "knowledge_only_correspondence_mean", "knowledge_only_labeling_mean"})
      QCOMPARE(j2[key].toDouble(), j[key].toDouble());
    const QJsonArray runs2 = j2["runs"].toArray();
    QCOMPARE(runs2.size(), runs.size());
    for (int i = 0; i < runs.size(); ++i) {
      QJsonObject a = runs[i].toObject(), b = runs2[i].toObject();
      a.remove("seconds");
      b.remove("seconds");
      QCOMPARE(b, a);
    }
  }

  void gridFlagsReachTheSearch() {
    // --theta-grid 0.5 --length-grid 0: w_theta can only be 0.5 or its level-2 neighbours
    // 0.5 / 1.7, 0.5 * 1.7; w_l only 0 (a grid without a positive value refines to {0}).
    const CliRun r = runCli(QStringList{"eval", "supervised", q(glassesDir()), "--runs", "2", "--rounds", "20",
                                        "--theta-grid", "0.5", "--length-grid", "0", "--json"} +
                            cache());
    QVERIFY2(r.code == 0, r.err.constData());
    QString error;
    const QJsonObject j = parseJson(r.out, &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QCOMPARE(j["runs"].toArray().size(), 2);
    const double f = GridSearchOptions{}.refineFactor;
    for (const auto& rv : j["runs"].toArray()) {
      const QJsonObject w = rv.toObject()["weights"].toObject();
      QVERIFY2(inGrid(w["theta"].toDouble(), {0.5 / f, 0.5, 0.5 * f}),
               qPrintable(QString::number(w["theta"].toDouble())));
      QCOMPARE(w["length"].toDouble(), 0.0);
    }
    // train takes the same flags: with single-value grids of 0 the model gets w_theta = w_l = 0.
    const QString model = tmp("zero_grid.model");
    CliRun t = runCli(QStringList{"train", tmp("train"), "--out", model, "--quiet", "--rounds", "10",
                                  "--faces-per-shape", "200", "--theta-grid", "0", "--length-grid", "0"} +
                      cache());
    QVERIFY2(t.code == 0, t.err.constData());
    const SupervisedModel m = readSupervisedModel(model.toStdString());
    QCOMPARE(m.weights.theta, 0.0);
    QCOMPARE(m.weights.length, 0.0);
    // Malformed lists are usage errors naming the option.
    for (const char* bad : {"1,x", "-1", "1,,2", ""}) {
      t = runCli({"eval", "supervised", q(glassesDir()), "--eta-grid", bad, "--no-cache"});
      QCOMPARE(t.code, 1);
      QVERIFY2(t.err.contains("--eta-grid"), t.err.constData());
    }
  }

  void spinImagesFlag() {
    // train --spin-images: the model records the spin-image block (95 descriptor columns), and
    // label uses it from the model file without any flag; label does not take the flag.
    const QString model = tmp("spin.model");
    CliRun t = runCli(QStringList{"train", tmp("train"), "--out", model, "--quiet", "--rounds", "10",
                                  "--faces-per-shape", "200", "--no-grid-search", "--spin-images"} +
                      cache());
    QVERIFY2(t.code == 0, t.err.constData());
    QVERIFY2(QString::fromUtf8(t.out).contains(" spin "), t.out.constData());  // per-block seconds include spin
    const SupervisedModel m = readSupervisedModel(model.toStdString());
    QVERIFY(m.descriptors.spinImages);
    QCOMPARE(m.descriptorDims, 95);
    const QString mesh = glassesMesh(kHeldOut);
    CliRun l = runCli(QStringList{"label", model, mesh, "--out", tmp("spin_labels.txt"), "--quiet"} + cache());
    QVERIFY2(l.code == 0, l.err.constData());
    const QString problem = labelFileProblem(tmp("spin_labels.txt"), readMesh(mesh.toStdString()), m.labels);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    l = runCli(QStringList{"label", model, mesh, "--out", tmp("spin_labels2.txt"), "--spin-images"} + cache());
    QCOMPARE(l.code, 1);
    QVERIFY2(l.err.contains("spin-images"), l.err.constData());
    // eval supervised --spin-images says so in its JSON; the default says false.
    const CliRun e =
        runCli(QStringList{"eval", "supervised", q(glassesDir()), "--runs", "1", "--rounds", "10", "--faces-per-shape",
                           "200", "--fixed-weights", "--max-pairs", "1", "--spin-images", "--json"} +
               cache());
    QVERIFY2(e.code == 0, e.err.constData());
    QString error;
    const QJsonObject j = parseJson(e.out, &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QCOMPARE(j["spin_images"].toBool(), true);
    QCOMPARE(j["runs"].toArray().size(), 1);
  }

  void labelContextFlag() {
    // train: by default the model (file version 3) has the label-context stage and prints its
    // time; label uses it from the model file; --no-label-context gives the single-stage model
    // (version 1). eval supervised says which in its JSON.
    const QString model = tmp("context.model"), single = tmp("single.model");
    CliRun t = runCli(QStringList{"train", tmp("train"), "--out", model, "--quiet", "--rounds", "10",
                                  "--faces-per-shape", "200", "--no-grid-search"} +
                      cache());
    QVERIFY2(t.code == 0, t.err.constData());
    QVERIFY2(QString::fromUtf8(t.out).contains("label context "), t.out.constData());
    const SupervisedModel m = readSupervisedModel(model.toStdString());
    QVERIFY(m.labelContext);
    QCOMPARE(m.contextClassifiers.size(), m.labels.size());
    QVERIFY(test::readWholeFile(model).contains("\"version\": 3"));
    t = runCli(QStringList{"train", tmp("train"), "--out", single, "--quiet", "--rounds", "10", "--faces-per-shape",
                           "200", "--no-grid-search", "--no-label-context"} +
               cache());
    QVERIFY2(t.code == 0, t.err.constData());
    QVERIFY(!readSupervisedModel(single.toStdString()).labelContext);
    QVERIFY(test::readWholeFile(single).contains("\"version\": 1"));
    const QString mesh = glassesMesh(kHeldOut);
    CliRun l = runCli(QStringList{"label", model, mesh, "--out", tmp("context_labels.txt"), "--quiet"} + cache());
    QVERIFY2(l.code == 0, l.err.constData());
    const QString problem = labelFileProblem(tmp("context_labels.txt"), readMesh(mesh.toStdString()), m.labels);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    for (const bool off : {false, true}) {
      QStringList args{"eval",  "supervised",        q(glassesDir()), "--runs",          "1",           "--rounds",
                       "10",    "--faces-per-shape", "200",           "--fixed-weights", "--max-pairs", "1",
                       "--json"};
      if (off) args << "--no-label-context";
      const CliRun e = runCli(args + cache());
      QVERIFY2(e.code == 0, e.err.constData());
      QString error;
      const QJsonObject j = parseJson(e.out, &error);
      QVERIFY2(error.isEmpty(), qPrintable(error));
      QCOMPARE(j["label_context"].toBool(), !off);
      QVERIFY(j["correspondence_mean"].toDouble() > 50.0);
    }
  }

  void badTrainingLabels() {
    // One mesh whose label file names a face the mesh does not have: reported, skipped, and the
    // model is trained on the other five.
    const QString folder = shapeFolder("bad_train", {"46", "47", "52", "53", "58", "60"});
    QByteArray bytes = test::readWholeFile(folder + "/60_labels.txt");
    QVERIFY(test::writeWholeFile(folder + "/60_labels.txt", bytes.trimmed() + " 99999\n"));
    CliRun r = runCli(QStringList{"train", folder, "--out", tmp("bad_train.model"), "--quiet", "--rounds", "10",
                                  "--faces-per-shape", "200", "--no-grid-search"} +
                      cache());
    QVERIFY2(r.code == 0, r.err.constData());
    QVERIFY2(r.err.contains("skipped") && r.err.contains("60_labels.txt"), r.err.constData());
    QVERIFY2(r.out.contains("trained on 5 shapes"), r.out.constData());
    QCOMPARE(readSupervisedModel(tmp("bad_train.model").toStdString()).trainingShapes, 5);
    // A .seg file with one label too few (label count != face count), beside one good shape: the
    // model is trained on the good one alone (single stage, with a warning). Without the good
    // shape's labels nothing usable is left: exit 1, the bad file named, and no model file.
    const QString two = shapeFolder("bad_two", {"46", "47"});
    QVERIFY(QFile::remove(two + "/47_labels.txt"));
    const Mesh m47 = readMesh(glassesMesh("47").toStdString());
    QVERIFY(test::writeWholeFile(two + "/47.seg", QByteArray("0\n").repeated(m47.numFaces() - 1)));
    const QString model = tmp("bad_two.model");
    r = runCli(QStringList{"train", two, "--out", model, "--quiet", "--rounds", "10", "--faces-per-shape", "200"} +
               cache());
    QVERIFY2(r.code == 0, r.err.constData());
    QVERIFY2(r.out.contains("trained on 1 shape (") && r.err.contains("one training shape"), r.err.constData());
    const SupervisedModel one = readSupervisedModel(model.toStdString());
    QCOMPARE(one.trainingShapes, 1);
    QVERIFY(!one.labelContext && one.pairClassifier.stumps.empty());
    QVERIFY(QFile::remove(model));
    QVERIFY(QFile::remove(two + "/46_labels.txt"));
    r = runCli(QStringList{"train", two, "--out", model, "--quiet"} + cache());
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("47.seg") && r.err.contains("no labelled shape"), r.err.constData());
    QVERIFY(!QFile::exists(model));
    // A folder that is not there.
    r = runCli({"train", tmp("no_such_folder"), "--out", model, "--quiet", "--no-cache"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("no_such_folder"), r.err.constData());
  }

  void badModelFiles() {
    const QByteArray good = test::readWholeFile(m_model);
    QVERIFY(good.size() > 100);
    QByteArray tampered = good;  // one digit of a stump changed: the checksum must notice
    const qsizetype at = tampered.indexOf("\"label_classifiers\"");
    QVERIFY(at > 0);
    qsizetype digit = at;
    while (digit < tampered.size() && !(tampered[digit] >= '1' && tampered[digit] <= '8')) ++digit;
    QVERIFY(digit < tampered.size());
    tampered[digit] = static_cast<char>(tampered[digit] + 1);
    struct Case {
      const char* file;
      QByteArray bytes;
      const char* says;  // part of the message, besides the file name
    };
    const Case cases[] = {
        {"garbage.model", QByteArray("\x7f\x45\x4c\x46 not a model at all \x01\x02", 26), "not a PartScope"},
        {"truncated.model", good.left(good.size() / 2), "not a PartScope"},
        {"tampered.model", tampered, "checksum"},
        {"foreign.model", test::readWholeFile(glassesMesh("46")), "not a PartScope"},
        {"empty.model", QByteArray(), ""},
    };
    for (const Case& c : cases) {
      const QString path = tmp(c.file);
      QVERIFY(test::writeWholeFile(path, c.bytes));
      for (const QStringList& args :
           {QStringList{"label", path, glassesMesh("46"), "--out", tmp("x.txt"), "--quiet"},
            QStringList{"correspond", path, glassesMesh("46"), glassesMesh("47"), "--out", tmp("x"), "--quiet"}}) {
        const CliRun r = runCli(args + cache());
        QVERIFY2(r.code == 1, qPrintable(QString("%1: exit %2, %3").arg(c.file).arg(r.code).arg(r.err)));
        QVERIFY2(r.err.contains(c.file) && r.err.contains(c.says), r.err.constData());
      }
    }
    const CliRun r = runCli({"label", tmp("missing.model"), glassesMesh("46"), "--out", tmp("x.txt"), "--quiet"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("missing.model"), r.err.constData());
  }

  void missingOrBadQueries() {
    const QString missing = tmp("no_such_mesh.off");
    CliRun r = runCli(QStringList{"label", m_model, missing, "--out", tmp("y.txt"), "--quiet"} + cache());
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("no_such_mesh.off"), r.err.constData());
    QVERIFY(!QFile::exists(tmp("y.txt")));
    r = runCli(QStringList{"correspond", m_model, glassesMesh("46"), missing, "--out", tmp("y"), "--quiet"} + cache());
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("no_such_mesh.off"), r.err.constData());
    // Usage errors: exit 1 with the usage line.
    r = runCli({"label", m_model, glassesMesh("46")});  // no --out
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--out") && r.err.contains("usage"), r.err.constData());
    r = runCli({"train", "--out", tmp("z.model")});  // no folder
    QCOMPARE(r.code, 1);
    r = runCli({"eval", "supervised", q(glassesDir()), "--bogus", "1"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("--bogus"), r.err.constData());
    r = runCli({"eval", "supervised", tmp("no_such_class"), "--json", "--no-cache"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("no_such_class"), r.err.constData());
    // The reduced options this test relies on are documented in the usage lines.
    r = runCli({"train", "--help"});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("--rounds N") && r.out.contains("--faces-per-shape N"), r.out.constData());
  }
};

QTEST_GUILESS_MAIN(TestCliSupervised)
#include "test_cli_supervised.moc"
