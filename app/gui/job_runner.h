#pragma once
// JobRunner: runs core computations on the global thread pool (QtConcurrent) with progress and
// cancellation through RunControl. A newer job of the same kind supersedes the older one (its
// result is discarded: generation counter); cancel() reports at once. Results and worker exceptions
// (std::exception_ptr) come back to the GUI thread by queued call. The destructor cancels every job and waits.
#include <QFuture>
#include <QHash>
#include <QObject>
#include <QSet>
#include <QString>
#include <any>
#include <exception>
#include <functional>
#include <memory>

#include "util/run_control.h"

namespace partscope::app {

class JobRunner : public QObject {
  Q_OBJECT
 public:
  using Work = std::function<std::any(const RunControl&)>;  // runs on a worker thread
  using Done = std::function<void(std::any)>;               // GUI thread
  using Failed = std::function<void(std::exception_ptr)>;   // GUI thread

  explicit JobRunner(QObject* parent = nullptr);
  ~JobRunner() override;

  // Starts work as a job of `kind`, superseding a running job of the same kind (that job's
  // cancelled() comes when its worker returns, while the new one is running). Returns the job's
  // generation number.
  int start(const QString& kind, Work work, Done onDone, Failed onError = {});
  // Cancels the job of `kind` (or every job): cancelled() and, if nothing runs any more,
  // busyChanged(false) are emitted before these return; the worker stops at its next checkpoint
  // and its result is dropped without a signal.
  void cancel(const QString& kind);
  void cancelAll();
  bool isRunning(const QString& kind) const;
  bool isBusy() const;
  // Blocks until every job finished (tests; the destructor).
  void waitForAll();

 signals:
  void started(const QString& kind);
  void progress(const QString& kind, double fraction, const QString& stage);
  void finished(const QString& kind);   // result delivered
  void cancelled(const QString& kind);  // cancelled or superseded
  void failed(const QString& kind, const QString& message);
  void busyChanged(bool busy);

 private:
  struct Job {
    int generation = 0;
    std::shared_ptr<CancelToken> token;
    QFuture<void> future;
  };
  QHash<QString, Job> m_jobs;
  QSet<int> m_reported;        // generations cancel() has reported: their delivery is dropped silently
  QList<QFuture<void>> m_all;  // every future ever started and not yet reaped
  int m_generation = 0;
};

}  // namespace partscope::app
