// Label vocabulary files: round trip, merge by name (ids and faces kept, colours updated, new
// names appended), malformed and foreign files rejected with IoError naming the file.
#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>
#include <fstream>

#include "mesh/label_vocabulary.h"
#include "util/errors.h"

using namespace partscope;
namespace fs = std::filesystem;

class TestLabelVocabulary : public QObject {
  Q_OBJECT
  QTemporaryDir m_dir;
  fs::path tmp(const std::string& name) const { return fs::path(m_dir.path().toStdString()) / name; }

 private slots:
  void roundTrip() {
    LabelVocabulary v;
    v.labels = {{"head", {230, 25, 75}}, {"left wing", {0, 130, 200}}, {"Schwanz \xc3\xa4", {1, 2, 3}}};
    const fs::path p = tmp("birds.vocabulary.json");
    writeLabelVocabulary(p, v);
    const LabelVocabulary back = readLabelVocabulary(p);
    QCOMPARE(back.labels.size(), v.labels.size());
    for (std::size_t i = 0; i < v.labels.size(); ++i) {
      QCOMPARE(back.labels[i].name, v.labels[i].name);
      QVERIFY(back.labels[i].colour == v.labels[i].colour);
    }
    // The documented layout: format tag first, colours as #rrggbb.
    const std::string text = labelVocabularyToJson(v);
    QVERIFY(text.find("\"format\": \"partscope-vocabulary\"") < text.find("\"labels\""));
    QVERIFY(text.find("\"color\": \"#e6194b\"") != std::string::npos);
    QVERIFY(text.find("\"color\": \"#010203\"") != std::string::npos);
    // Writing again gives the same bytes.
    QCOMPARE(labelVocabularyToJson(back), text);
    // Labeling -> vocabulary keeps id order.
    Labeling l = Labeling::unlabelled(3);
    l.labelId("a");
    l.labelId("b");
    const LabelVocabulary fromL = vocabularyFromLabeling(l);
    QCOMPARE(fromL.labels.size(), std::size_t(2));
    QCOMPARE(fromL.labels[1].name, std::string("b"));
    QVERIFY(fromL.labels[1].colour == defaultLabelColour(1));
  }

  void colourSpellingsAndDefault() {
    const LabelVocabulary v = parseLabelVocabulary(
        R"({"format":"partscope-vocabulary","version":1,"labels":[{"name":"a","colour":"#FF0000"},{"name":"b"}]})",
        "v.json");
    QCOMPARE(v.labels.size(), std::size_t(2));
    QVERIFY((v.labels[0].colour == Rgb{255, 0, 0}));
    QVERIFY(v.labels[1].colour == defaultLabelColour(1));
    QVERIFY(
        parseLabelVocabulary(R"({"format":"partscope-vocabulary","version":1,"labels":[]})", "e.json").labels.empty());
  }

  void mergeByName() {
    Labeling l = Labeling::unlabelled(6);
    const int body = l.labelId("body"), tail = l.labelId("tail"), extra = l.labelId("extra");
    l.faceLabels = {body, body, tail, kUnlabelled, extra, tail};
    const Rgb extraColour = l.colours[static_cast<std::size_t>(extra)];
    LabelVocabulary v;
    v.labels = {{"wing", {1, 1, 1}}, {"tail", {9, 9, 9}}, {"body", l.colours[0]}, {"head", {2, 2, 2}}};
    const VocabularyMergeResult r = mergeVocabulary(l, v);
    QCOMPARE(r.labels.faceLabels, l.faceLabels);  // faces untouched
    QCOMPARE(r.labels.numLabels(), 5);
    QCOMPARE(r.labels.names[0], std::string("body"));
    QCOMPARE(r.labels.names[1], std::string("tail"));
    QCOMPARE(r.labels.names[2], std::string("extra"));  // not in the vocabulary: kept
    QCOMPARE(r.labels.names[3], std::string("wing"));   // new: appended in vocabulary order
    QCOMPARE(r.labels.names[4], std::string("head"));
    QVERIFY((r.labels.colours[1] == Rgb{9, 9, 9}));
    QVERIFY(r.labels.colours[2] == extraColour);
    QVERIFY((r.labels.colours[3] == Rgb{1, 1, 1}));
    QCOMPARE(r.added, 2);
    QCOMPARE(r.recoloured, 1);  // body had the same colour already
    // Merging the same vocabulary again changes nothing.
    const VocabularyMergeResult again = mergeVocabulary(r.labels, v);
    QCOMPARE(again.added, 0);
    QCOMPARE(again.recoloured, 0);
    QCOMPARE(again.labels.names, r.labels.names);
  }

  void malformedInputsThrow_data() {
    QTest::addColumn<QString>("json");
    QTest::addColumn<QString>("problem");
    QTest::newRow("not json") << "{\"format\": "
                              << "invalid JSON";
    QTest::newRow("empty") << ""
                           << "invalid JSON";
    QTest::newRow("array") << "[1,2]"
                           << "not a PartScope label vocabulary";
    QTest::newRow("no format") << R"({"version":1,"labels":[]})"
                               << "not a PartScope label vocabulary";
    QTest::newRow("label file") << R"({"format":"partscope-labels","version":1,"labels":[],"face_labels":[]})"
                                << "is a PartScope label file";
    QTest::newRow("newer") << R"({"format":"partscope-vocabulary","version":2,"labels":[]})"
                           << "newer";
    QTest::newRow("version string") << R"({"format":"partscope-vocabulary","version":"1","labels":[]})"
                                    << "version";
    // 2^64 - 1 read as int64 used to wrap to -1 ("invalid vocabulary version -1").
    QTest::newRow("version beyond int")
        << R"({"format":"partscope-vocabulary","version":18446744073709551615,"labels":[]})"
        << "must be an integer (found 18446744073709551615)";
    QTest::newRow("no labels") << R"({"format":"partscope-vocabulary","version":1})"
                               << "\"labels\" must be an array";
    QTest::newRow("labels object") << R"({"format":"partscope-vocabulary","version":1,"labels":{}})"
                                   << "\"labels\" must be an array";
    QTest::newRow("entry not object") << R"({"format":"partscope-vocabulary","version":1,"labels":["a"]})"
                                      << "label 1 is not an object";
    QTest::newRow("no name") << R"({"format":"partscope-vocabulary","version":1,"labels":[{"color":"#000000"}]})"
                             << "label 1 has no name";
    QTest::newRow("empty name") << R"({"format":"partscope-vocabulary","version":1,"labels":[{"name":""}]})"
                                << "has no name";
    QTest::newRow("numeric name") << R"({"format":"partscope-vocabulary","version":1,"labels":[{"name":3}]})"
                                  << "has no name";
    QTest::newRow("bad colour")
        << R"({"format":"partscope-vocabulary","version":1,"labels":[{"name":"a","color":"red"}]})"
        << "'red' is not #rrggbb";
    QTest::newRow("colour number")
        << R"({"format":"partscope-vocabulary","version":1,"labels":[{"name":"a","color":7}]})"
        << "colour must be";
    QTest::newRow("duplicate")
        << R"({"format":"partscope-vocabulary","version":1,"labels":[{"name":"a"},{"name":"a"}]})"
        << "listed twice";
    QTest::newRow("overflow") << R"({"format":"partscope-vocabulary","version":1e999,"labels":[]})"
                              << "invalid JSON";
  }
  void malformedInputsThrow() {
    QFETCH(QString, json);
    QFETCH(QString, problem);
    const fs::path p = tmp("bad.json");
    std::ofstream(p, std::ios::binary) << json.toStdString();
    try {
      readLabelVocabulary(p);
      QFAIL("no IoError");
    } catch (const IoError& e) {
      QCOMPARE(e.file(), p.string());
      QVERIFY2(QString::fromStdString(e.problem()).contains(problem), e.what());
    }
  }

  void missingFileAndUnwritableFolder() {
    QVERIFY_THROWS_EXCEPTION(IoError, readLabelVocabulary(tmp("absent.json")));
    LabelVocabulary v;
    v.labels = {{"a", {1, 2, 3}}};
    QVERIFY_THROWS_EXCEPTION(IoError, writeLabelVocabulary(tmp("no/such/folder/v.json"), v));
    v.labels.push_back({"a", {0, 0, 0}});
    QVERIFY_THROWS_EXCEPTION(InvalidInput, labelVocabularyToJson(v));
    v.labels = {{"", {0, 0, 0}}};
    QVERIFY_THROWS_EXCEPTION(InvalidInput, labelVocabularyToJson(v));
    // A failed write leaves the previous file as it was.
    const fs::path p = tmp("keep.json");
    LabelVocabulary good;
    good.labels = {{"kept", {4, 5, 6}}};
    writeLabelVocabulary(p, good);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, writeLabelVocabulary(p, v));
    QCOMPARE(readLabelVocabulary(p).labels.at(0).name, std::string("kept"));
  }
};

QTEST_GUILESS_MAIN(TestLabelVocabulary)
#include "test_label_vocabulary.moc"
