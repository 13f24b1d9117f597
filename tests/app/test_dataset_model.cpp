// DatasetModel: rows match the folder's meshes, label files are found by name, and the model
// passes QAbstractItemModelTester.
#include <QAbstractItemModelTester>
#include <QTemporaryDir>
#include <QtTest>

#include "dataset_model.h"
#include "gui_test_support.h"
#include "mesh/mesh_io.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/errors.h"

using namespace partscope;
using partscope::app::DatasetModel;

class TestDatasetModel : public QObject {
  Q_OBJECT
 private slots:
  void listsMeshesWithLabels() {
    QTemporaryDir tmp;
    const Mesh m = test::icosphere(0);
    for (const char* n : {"b.off", "a.off", "c.off"}) writeMesh((tmp.path() + "/" + n).toStdString(), m);
    writeTextFileAtomically((tmp.path() + "/notes.txt").toStdString(), "not a mesh");
    std::string seg;
    for (int f = 0; f < m.numFaces(); ++f) seg += "0\n";
    writeTextFileAtomically((tmp.path() + "/a.seg").toStdString(), seg);
    DatasetModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setFolder(tmp.path());
    QCOMPARE(model.rowCount(), 3);
    QCOMPARE(model.columnCount(), 3);
    QCOMPARE(model.index(0, 0).data().toString(), QString("a"));
    QVERIFY(model.index(0, 0).data(DatasetModel::LabelPathRole).toString().endsWith("a.seg"));
    QVERIFY(model.index(1, 0).data(DatasetModel::LabelPathRole).toString().isEmpty());
    QCOMPARE(model.index(1, 1).data().toString(), QString("none"));
    QCOMPARE(model.rowOfPath(tmp.path() + "/c.off"), 2);
    QCOMPARE(model.rowOfPath(tmp.path() + "/zzz.off"), -1);
    QVERIFY(model.meshPath(0).endsWith("a.off"));
    QVERIFY(model.meshPath(7).isEmpty());
    QVERIFY_THROWS_EXCEPTION(IoError, model.setFolder(tmp.path() + "/nope"));
    QCOMPARE(model.rowCount(), 0);
  }
  void realFolder() {
    PARTSCOPE_REQUIRE_SHARED_DATA();
    DatasetModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setFolder(QString::fromStdString((test::sharedData() / "labeledDb/Octopus").string()));
    QCOMPARE(model.rowCount(), 20);
    for (int r = 0; r < model.rowCount(); ++r)
      QVERIFY(model.index(r, 0).data(DatasetModel::LabelPathRole).toString().endsWith("_labels.txt"));
  }
};

QTEST_GUILESS_MAIN(TestDatasetModel)
#include "test_dataset_model.moc"
