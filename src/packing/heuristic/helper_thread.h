// A second thread that runs one job per start() while the caller goes on: gravity's
// room floors of the sources a placement dirtied, computed on the idle core during the
// next walk (which uses their old keys), and density's source pairs (heuristic_impl.h).
// The job and the caller share the work item by item (each item claimed by one of them),
// so the results do not depend on the timing; the caller waits for the job before it
// changes anything the job reads.
// Included only by heuristic_impl.h.
#pragma once
#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace afpack::detail {

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

class Helper_thread {
 public:
  explicit Helper_thread(std::function<void()> job) : m_job(std::move(job)), m_thread([this] { loop(); }) {}
  ~Helper_thread() {
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_quit = true;
    }
    m_wake.notify_one();
    m_thread.join();
  }
  Helper_thread(const Helper_thread&) = delete;
  Helper_thread& operator=(const Helper_thread&) = delete;

  /// Runs the job once more; the run before must have been waited for.
  void start() {
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_gen.fetch_add(1, std::memory_order_release);
    }
    m_wake.notify_one();
  }
  /// Until the run start() began has returned (the caller has claimed every item left,
  /// so that is at most the item the helper holds).
  void wait() const {
    const unsigned g = m_gen.load(std::memory_order_relaxed);
    while (m_done.load(std::memory_order_acquire) != g) cpu_relax();
  }

 private:
  void loop() {
    unsigned seen = 0;
    for (;;) {
      // Polygons come every few tens of microseconds while packing: spin that long
      // before sleeping, so that a start() is seen without a wake-up's latency.
      for (int i = 0; i < 4096 && m_gen.load(std::memory_order_acquire) == seen; ++i) cpu_relax();
      {
        std::unique_lock<std::mutex> lock(m_mutex);
        m_wake.wait(lock, [&] { return m_quit || m_gen.load(std::memory_order_acquire) != seen; });
        if (m_quit) return;
        seen = m_gen.load(std::memory_order_acquire);
      }
      m_job();
      m_done.store(seen, std::memory_order_release);
    }
  }

  std::function<void()> m_job;
  std::atomic<unsigned> m_gen{0}, m_done{0};
  std::mutex m_mutex;
  std::condition_variable m_wake;
  bool m_quit = false;
  std::thread m_thread;  // last: started once the rest is set up
};

}  // namespace afpack::detail
