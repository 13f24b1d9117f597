#include "util/run_control.h"

#include "util/errors.h"

namespace partscope {

RunControl::RunControl(ProgressFn progress, std::shared_ptr<CancelToken> token, std::chrono::milliseconds throttle)
    : m_progress(std::move(progress)),
      m_token(std::move(token)),
      m_throttle(std::make_shared<Throttle>()),
      m_interval(throttle) {}

void RunControl::throwIfCancelled() const {
  if (cancelled()) throw Cancelled();
}

void RunControl::checkpoint(std::size_t done, std::size_t total, std::string_view stage) const {
  throwIfCancelled();
  if (!m_progress) return;
  const auto now = std::chrono::steady_clock::now();
  {
    std::lock_guard lock(m_throttle->mutex);
    const bool last = total > 0 && done >= total;
    if (!last && now - m_throttle->last < m_interval) return;
    m_throttle->last = now;
  }
  const double f = total == 0 ? 1.0 : static_cast<double>(done) / static_cast<double>(total);
  m_progress(m_begin + (m_end - m_begin) * (f > 1.0 ? 1.0 : f), stage);
}

RunControl RunControl::sub(double begin, double end) const {
  RunControl r = *this;
  r.m_begin = m_begin + (m_end - m_begin) * begin;
  r.m_end = m_begin + (m_end - m_begin) * end;
  return r;
}

}  // namespace partscope
