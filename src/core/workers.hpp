// SPDX-License-Identifier: LGPL-3.0-or-later
// Persistent worker threads: threads - 1 workers and the calling thread run
// a job over the indices 0 .. n-1, each index once (an atomic counter hands
// them out), as often as the caller asks. The workers sleep between jobs,
// so their allocator caches and scratch stay warm and no job pays for a
// thread's start. Used by batch (one job per chunk of lines) and by the
// exact method (one job per batch of a node's children).
#ifndef PONYX_INTERNAL_WORKERS_HPP
#define PONYX_INTERNAL_WORKERS_HPP

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace ponyx::internal {

class Workers {
 public:
  explicit Workers(unsigned threads) : threads_(threads) {}
  Workers(const Workers&) = delete;
  Workers& operator=(const Workers&) = delete;
  /// Stops the workers and joins them; a job under way is finished first.
  ~Workers() {
    {
      std::lock_guard<std::mutex> lock(m_);
      stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : pool_) t.join();
  }

  /// Starts the threads - 1 workers, once; returns how many run. A thread
  /// the system does not give ends the starting: with `require_all` its
  /// std::system_error propagates (those started are joined at the end),
  /// otherwise fewer workers share the jobs.
  std::size_t start(bool require_all = false) {
    if (tried_) return pool_.size();
    tried_ = true;
    for (unsigned t = 1; t < threads_; ++t) {
      try {
        // a worker starts at the generation of its start: a stale one would
        // run an empty pass and count itself done twice
        pool_.emplace_back([this, started = generation_] {
          for (std::size_t seen = started;;) {
            {
              std::unique_lock<std::mutex> lock(m_);
              wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
              if (stop_) return;
              seen = generation_;
            }
            work();
            std::lock_guard<std::mutex> lock(m_);
            if (--busy_ == 0) done_.notify_one();
          }
        });
      } catch (const std::system_error&) {
        if (require_all) throw;
        break;
      }
    }
    return pool_.size();
  }

  /// Hands job(0 .. n-1) to the workers; the caller may do other work, then
  /// must call finish().
  void begin(std::size_t n, std::function<void(std::size_t)> job) {
    {
      std::lock_guard<std::mutex> lock(m_);
      job_ = std::move(job);
      n_ = n;
      next_ = 0;
      busy_ = pool_.size();
      ++generation_;
    }
    wake_.notify_all();
  }
  /// The calling thread's share of the job, then the wait for the workers'.
  void finish() {
    work();
    std::unique_lock<std::mutex> lock(m_);
    done_.wait(lock, [&] { return busy_ == 0; });
  }
  void run(std::size_t n, std::function<void(std::size_t)> job) {
    begin(n, std::move(job));
    finish();
  }

 private:
  void work() {
    for (std::size_t i; (i = next_.fetch_add(1)) < n_;) job_(i);
  }

  unsigned threads_;
  bool tried_ = false;
  std::vector<std::thread> pool_;
  std::mutex m_;
  std::condition_variable wake_, done_;
  std::size_t generation_ = 0, busy_ = 0, n_ = 0;
  std::atomic<std::size_t> next_{0};
  std::function<void(std::size_t)> job_;
  bool stop_ = false;
};

}  // namespace ponyx::internal

#endif
