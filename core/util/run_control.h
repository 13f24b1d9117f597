#pragma once
// RunControl: progress reporting and cooperative cancellation for long core computations
// (OpenMesh's observer model). Cheap to copy; copies share the cancel token.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

namespace partscope {

class CancelToken {
 public:
  void cancel() { m_flag.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return m_flag.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> m_flag{false};
};

class RunControl {
 public:
  // fraction in [0, 1], stage a short human-readable name ("shape diameter").
  using ProgressFn = std::function<void(double fraction, std::string_view stage)>;

  RunControl() = default;
  RunControl(ProgressFn progress, std::shared_ptr<CancelToken> token = nullptr,
             std::chrono::milliseconds throttle = std::chrono::milliseconds(50));

  // Reports progress (throttled) and throws Cancelled when cancellation was requested.
  // Thread-safe: may be called from worker threads of a parallel loop.
  void checkpoint(std::size_t done, std::size_t total, std::string_view stage) const;
  // Throws Cancelled when cancellation was requested; never reports progress.
  void throwIfCancelled() const;
  bool cancelled() const { return m_token && m_token->cancelled(); }

  // A control for a sub-range [begin, end] of this one's progress (for pipelines of stages).
  RunControl sub(double begin, double end) const;

  const std::shared_ptr<CancelToken>& token() const { return m_token; }

 private:
  struct Throttle {
    std::mutex mutex;
    std::chrono::steady_clock::time_point last{};
  };
  ProgressFn m_progress;
  std::shared_ptr<CancelToken> m_token;
  std::shared_ptr<Throttle> m_throttle;
  std::chrono::milliseconds m_interval{50};
  double m_begin = 0.0;
  double m_end = 1.0;
};

}  // namespace partscope
