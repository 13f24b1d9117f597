// Autosave recovery across a real crash: runs the real `partscope` program on a copy of an
// examples/ mesh (isolated settings, 1 s autosave), makes an edit (hidden --test-paint), waits for
// the autosave side file, kills the process with SIGKILL, restarts it with --recover yes and
// checks the recovered labels are exactly the labels with the edit (--test-write-labels). A second
// restart with --recover no discards the side file. Needs an X display (xvfb-run).
#include <QElapsedTimer>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "util/errors.h"

using namespace partscope;

class TestCrashRecovery : public QObject {
  Q_OBJECT
  QTemporaryDir m_dir;

  QProcessEnvironment environment() const {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    // Settings, app data and caches of the program under test stay in the temp folder.
    env.insert("XDG_CONFIG_HOME", m_dir.path() + "/config");
    env.insert("XDG_DATA_HOME", m_dir.path() + "/data");
    env.insert("XDG_CACHE_HOME", m_dir.path() + "/cache");
    env.insert("XDG_RUNTIME_DIR", m_dir.path() + "/runtime");
    env.insert("PARTSCOPE_NO_DIALOGS", "1");  // nothing may wait for a click
    return env;
  }
  void startApp(QProcess& p, const QStringList& args) const {
    p.setProcessEnvironment(environment());
    p.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    p.start(QStringLiteral(PARTSCOPE_GUI_EXE), args);
  }

 private slots:
  void initTestCase() {
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
      QSKIP("needs a display: run under xvfb-run");
    QVERIFY(QFileInfo::exists(PARTSCOPE_GUI_EXE));
    QVERIFY(QDir().mkpath(m_dir.path() + "/runtime"));
    QFile::setPermissions(m_dir.path() + "/runtime", QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
  }

  void recoversAfterKill() {
    const QString src = QString(PARTSCOPE_EXAMPLES) + "/octopus/125";
    const QString mesh = m_dir.path() + "/125.off";
    QVERIFY(QFile::copy(src + ".off", mesh));
    QVERIFY(QFile::copy(src + "_labels.txt", m_dir.path() + "/125_labels.txt"));
    const Mesh m = readMesh(mesh.toStdString());
    const Labeling original = readLabels((m_dir.path() + "/125_labels.txt").toStdString(), m);
    QVERIFY(original.numLabels() > 1);
    const QString autosave = mesh + ".autosave.json";
    QVERIFY(!QFileInfo::exists(autosave));

    // Run 1: edit, wait for the autosave, crash.
    QProcess first;
    startApp(first, {"--autosave-seconds", "1", "--test-paint", "0-99=crash test", mesh});
    QVERIFY2(first.waitForStarted(20000), qPrintable(first.errorString()));
    QElapsedTimer clock;
    clock.start();
    QByteArray said;
    while (!QFileInfo::exists(autosave) && clock.elapsed() < 60000 && first.state() == QProcess::Running) {
      QTest::qWait(50);
      said += first.readAllStandardOutput();
    }
    QVERIFY2(QFileInfo::exists(autosave), qPrintable("no autosave file; output: " + said));
    said += first.readAllStandardOutput();
    QVERIFY2(said.contains("painted 100 faces"), said.constData());
    first.kill();  // SIGKILL: no destructor, no close event, no save
    QVERIFY(first.waitForFinished(20000));
    QCOMPARE(first.exitStatus(), QProcess::CrashExit);
    QVERIFY(QFileInfo::exists(autosave));
    // The label file was never written to; no temporary file was left behind.
    QCOMPARE(readLabels((m_dir.path() + "/125_labels.txt").toStdString(), m).faceLabels, original.faceLabels);
    for (const QString& f : QDir(m_dir.path()).entryList(QDir::Files)) QVERIFY2(!f.contains(".tmp"), qPrintable(f));

    // Expected: the original labels plus the new label on faces 0..99.
    Labeling expected = original;
    const int id = expected.labelId("crash test");
    QCOMPARE(id, original.numLabels());
    for (int f = 0; f <= 99; ++f) expected.faceLabels[static_cast<std::size_t>(f)] = id;

    // Run 2: restart, recover without asking, write what the document holds.
    const QString out = m_dir.path() + "/recovered.json";
    QProcess second;
    startApp(second, {"--recover", "yes", "--test-write-labels", out, mesh});
    QVERIFY(second.waitForFinished(60000));
    QCOMPARE(second.exitStatus(), QProcess::NormalExit);
    QCOMPARE(second.exitCode(), 0);
    const Labeling recovered = readLabels(out.toStdString(), m);
    QCOMPARE(recovered.names, expected.names);
    QCOMPARE(recovered.faceLabels, expected.faceLabels);
    QVERIFY(QFileInfo::exists(autosave));  // kept until the labels are saved

    // Run 3: --recover no discards the side file and shows the saved labels.
    const QString out3 = m_dir.path() + "/discarded.json";
    QProcess third;
    startApp(third, {"--recover", "no", "--test-write-labels", out3, mesh});
    QVERIFY(third.waitForFinished(60000));
    QCOMPARE(third.exitCode(), 0);
    QCOMPARE(readLabels(out3.toStdString(), m).faceLabels, original.faceLabels);
    QVERIFY(!QFileInfo::exists(autosave));
  }

  void rejectsBadOptions() {
    for (const QStringList& args : {QStringList{"--autosave-seconds", "0"}, QStringList{"--recover", "maybe"},
                                    QStringList{"--test-paint", "5=x"}}) {
      QProcess p;
      startApp(p, args);
      QVERIFY(p.waitForFinished(30000));
      QCOMPARE(p.exitCode(), 2);
    }
  }
};

QTEST_GUILESS_MAIN(TestCrashRecovery)
#include "test_crash_recovery.moc"
