// JobRunner: results arrive on the GUI thread, progress is reported, cancel and supersede
// discard results, worker exceptions become failed(), the destructor waits.
#include <QThread>
#include <QtTest>
#include <atomic>

#include "job_runner.h"
#include "util/errors.h"

using namespace partscope;
using partscope::app::JobRunner;

namespace {
// Counts to n with checkpoints, sleeping a little per step (cancellable).
std::any countTo(int n, const RunControl& c) {
  for (int i = 0; i < n; ++i) {
    c.checkpoint(static_cast<std::size_t>(i), static_cast<std::size_t>(n), "count");
    QThread::msleep(2);
  }
  return std::any(n);
}
}  // namespace

class TestJobRunner : public QObject {
  Q_OBJECT
 private slots:
  void deliversResultOnGuiThread() {
    JobRunner jobs;
    QSignalSpy finished(&jobs, &JobRunner::finished);
    QSignalSpy progress(&jobs, &JobRunner::progress);
    int result = 0;
    QThread* deliveredOn = nullptr;
    jobs.start(
        "count", [](const RunControl& c) { return countTo(60, c); },
        [&](std::any r) {
          result = std::any_cast<int>(r);
          deliveredOn = QThread::currentThread();
        });
    QVERIFY(jobs.isRunning("count"));
    QVERIFY(finished.wait(30000));
    QCOMPARE(result, 60);
    QCOMPARE(deliveredOn, QThread::currentThread());
    QVERIFY(progress.count() >= 1);
    QVERIFY(!jobs.isBusy());
  }
  void cancelDiscardsResult() {
    JobRunner jobs;
    QSignalSpy cancelled(&jobs, &JobRunner::cancelled);
    QSignalSpy busy(&jobs, &JobRunner::busyChanged);
    bool delivered = false;
    jobs.start(
        "long", [](const RunControl& c) { return countTo(100000, c); }, [&](std::any) { delivered = true; });
    QThread::msleep(20);
    QCOMPARE(busy.count(), 1);
    jobs.cancel("long");
    // Reported before cancel() returns, whatever the worker is doing (a loaded machine may take
    // seconds to reach the next checkpoint); the worker's own return adds no second report.
    QCOMPARE(cancelled.count(), 1);
    QCOMPARE(cancelled.first().at(0).toString(), QString("long"));
    QVERIFY(!jobs.isBusy());
    QCOMPARE(busy.count(), 2);
    QCOMPARE(busy.last().at(0).toBool(), false);
    jobs.waitForAll();
    QCoreApplication::processEvents();
    QCOMPARE(cancelled.count(), 1);
    QCOMPARE(busy.count(), 2);
    QVERIFY(!delivered);
    jobs.cancel("long");  // nothing left to cancel: no signal
    QCOMPARE(cancelled.count(), 1);
  }
  void cancelAllReportsEveryJob() {
    JobRunner jobs;
    QSignalSpy cancelled(&jobs, &JobRunner::cancelled);
    QSignalSpy busy(&jobs, &JobRunner::busyChanged);
    int delivered = 0;
    for (const char* kind : {"a", "b"})
      jobs.start(
          kind, [](const RunControl& c) { return countTo(100000, c); }, [&](std::any) { ++delivered; });
    jobs.cancelAll();
    QCOMPARE(cancelled.count(), 2);
    QStringList kinds{cancelled.at(0).at(0).toString(), cancelled.at(1).at(0).toString()};
    kinds.sort();
    QCOMPARE(kinds, (QStringList{"a", "b"}));
    QCOMPARE(busy.count(), 2);  // busy once, idle once
    QCOMPARE(busy.last().at(0).toBool(), false);
    jobs.waitForAll();
    QCoreApplication::processEvents();
    QCOMPARE(cancelled.count(), 2);
    QCOMPARE(delivered, 0);
  }
  void newerJobSupersedesOlder() {
    JobRunner jobs;
    QSignalSpy finished(&jobs, &JobRunner::finished);
    QSignalSpy cancelled(&jobs, &JobRunner::cancelled);
    std::vector<int> results;
    jobs.start(
        "k", [](const RunControl& c) { return countTo(200, c); },
        [&](std::any r) { results.push_back(std::any_cast<int>(r)); });
    jobs.start(
        "k", [](const RunControl& c) { return countTo(5, c); },
        [&](std::any r) { results.push_back(std::any_cast<int>(r)); });
    QVERIFY(finished.wait(30000));
    jobs.waitForAll();
    QCoreApplication::processEvents();
    QCOMPARE(results, std::vector<int>{5});
    QCOMPARE(cancelled.count(), 1);  // the superseded job, reported when its worker returned
  }
  void exceptionBecomesFailed() {
    JobRunner jobs;
    QSignalSpy failed(&jobs, &JobRunner::failed);
    bool gotError = false;
    jobs.start(
        "bad", [](const RunControl&) -> std::any { throw InvalidInput("broken input"); }, {},
        [&](std::exception_ptr e) {
          try {
            std::rethrow_exception(e);
          } catch (const InvalidInput&) {
            gotError = true;
          }
        });
    QVERIFY(failed.wait(30000));
    QCOMPARE(failed.first().at(1).toString(), QString("broken input"));
    QVERIFY(gotError);
  }
  void destructorCancelsAndWaits() {
    auto done = std::make_shared<std::atomic<int>>(0);
    {
      JobRunner jobs;
      jobs.start("long",
                 [done](const RunControl& c) {
                   try {
                     countTo(100000, c);
                   } catch (...) {
                     done->store(1);
                     throw;
                   }
                   return std::any(0);
                 },
                 {});
      QThread::msleep(10);
    }
    QCOMPARE(done->load(), 1);  // the worker saw the cancel and finished before ~JobRunner returned
  }
};

QTEST_GUILESS_MAIN(TestJobRunner)
#include "test_job_runner.moc"
