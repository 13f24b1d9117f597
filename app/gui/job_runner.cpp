#include "job_runner.h"

#include <QPointer>
#include <QStringList>
#include <QtConcurrent/QtConcurrent>

#include "util/errors.h"

namespace partscope::app {

JobRunner::JobRunner(QObject* parent) : QObject(parent) {}

JobRunner::~JobRunner() {
  // Silently: no signal reaches an owner that is being destroyed.
  for (auto& j : m_jobs) j.token->cancel();
  m_jobs.clear();
  waitForAll();  // workers may read data owned by our owner: join them before it goes away
}

int JobRunner::start(const QString& kind, Work work, Done onDone, Failed onError) {
  // Supersede a running job of this kind: it is told to stop and its result, whenever it comes, is
  // reported as cancelled (the new job is then running, which the receivers can tell).
  if (auto it = m_jobs.find(kind); it != m_jobs.end()) {
    it->token->cancel();
    m_jobs.erase(it);
  }
  m_all.erase(std::remove_if(m_all.begin(), m_all.end(), [](const QFuture<void>& f) { return f.isFinished(); }),
              m_all.end());
  const int gen = ++m_generation;
  auto token = std::make_shared<CancelToken>();
  QPointer<JobRunner> self(this);
  RunControl control(
      [self, kind, gen](double fraction, std::string_view stage) {
        const QString s = QString::fromUtf8(stage.data(), static_cast<qsizetype>(stage.size()));
        QMetaObject::invokeMethod(
            self.data(),
            [self, kind, gen, fraction, s] {
              if (self && self->m_jobs.value(kind).generation == gen) emit self->progress(kind, fraction, s);
            },
            Qt::QueuedConnection);
      },
      token);
  const bool wasBusy = isBusy();
  Job job;
  job.generation = gen;
  job.token = token;
  job.future = QtConcurrent::run([this, kind, gen, control, work = std::move(work), onDone = std::move(onDone),
                                  onError = std::move(onError)]() mutable {
    std::any result;
    std::exception_ptr error;
    bool wasCancelled = false;
    try {
      result = work(control);
    } catch (const Cancelled&) {
      wasCancelled = true;
    } catch (...) {
      error = std::current_exception();
    }
    // Deliver on the GUI thread; dropped if the runner is gone (context object destroyed).
    QMetaObject::invokeMethod(
        this,
        [this, kind, gen, result = std::move(result), error, wasCancelled, onDone, onError]() mutable {
          if (m_reported.remove(gen)) return;  // cancel() reported it when it was asked
          const bool current = m_jobs.value(kind).generation == gen;
          if (current) m_jobs.remove(kind);
          if (!current || wasCancelled) {
            emit cancelled(kind);
          } else if (error) {
            QString msg = tr("unknown error");
            try {
              std::rethrow_exception(error);
            } catch (const std::exception& ex) {
              msg = QString::fromUtf8(ex.what());
            } catch (...) {
            }
            if (onError) onError(error);
            emit failed(kind, msg);
          } else {
            if (onDone) onDone(std::move(result));
            emit finished(kind);
          }
          if (!isBusy()) emit busyChanged(false);
        },
        Qt::QueuedConnection);
  });
  m_all.append(job.future);
  m_jobs.insert(kind, job);
  emit started(kind);
  if (!wasBusy) emit busyChanged(true);
  return gen;
}

void JobRunner::cancel(const QString& kind) {
  auto it = m_jobs.find(kind);
  if (it == m_jobs.end()) return;
  it->token->cancel();
  // Reported now, not when the worker reaches its next checkpoint (seconds later on a loaded
  // machine): the window reverts at once, and the worker's late result is dropped unseen.
  m_reported.insert(it->generation);
  m_jobs.erase(it);
  emit cancelled(kind);
  if (!isBusy()) emit busyChanged(false);
}

void JobRunner::cancelAll() {
  // cancel() reports each; busyChanged(false) comes once, after the last.
  const QStringList kinds = m_jobs.keys();
  for (const QString& kind : kinds) cancel(kind);
}

bool JobRunner::isRunning(const QString& kind) const { return m_jobs.contains(kind); }
bool JobRunner::isBusy() const { return !m_jobs.isEmpty(); }

void JobRunner::waitForAll() {
  for (auto& f : m_all) f.waitForFinished();
  m_all.clear();
}

}  // namespace partscope::app
