#pragma once
// Internal to the library (torch-free): the one worker pool. The areas that run independent items
// on several threads (dataset units, sampling chunks, training-data linearisation) use it instead of
// spawning threads and setting ATen's thread count by hand.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "matgraph/core.hpp"

namespace matgraph::core_detail {

/// Runs job(w) for w = 0 .. n - 1 at the same time: w = 0 on the calling thread, the others on the
/// library's persistent worker threads, each with one intra-op thread (set for that thread only:
/// the process-wide count and ATen's caches are not touched, so work after it runs as before).
/// Returns once every call has returned, rethrowing the first exception. While another thread's job
/// holds the workers, runs job(0) alone. Returns the number of calls made (n or 1). The job shares
/// its work out itself (a queue the calls take from).
int run_on_workers(int n, const std::function<void(int)>& job);

/// Calls `item(i)` for every i in [0, count) on up to `workers` threads (the calling thread is one
/// of them), each thread taking the next unclaimed index. Every worker runs with one ATen intra-op
/// thread (a ScopedNumThreads(1) around the whole pool), so results do not depend on the number of
/// workers; the caller's thread count is restored afterwards. `item` returning false stops the pool:
/// no new index is claimed, items already running finish. An exception from an item stops the pool
/// the same way; once every thread has joined, the first exception thrown is rethrown.
inline void for_each_parallel(std::size_t count, int workers, const std::function<bool(std::size_t)>& item) {
  const int n = std::max(1, std::min<int>(workers, static_cast<int>(std::max<std::size_t>(count, 1))));
  ScopedNumThreads one(1);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mu;
  std::exception_ptr failure;
  auto work = [&]() {
    while (!stop) {
      const std::size_t i = next.fetch_add(1);
      if (i >= count) return;
      try {
        if (!item(i)) stop = true;
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!failure) failure = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> pool;
  try {
    for (int w = 1; w < n; ++w) pool.emplace_back(work);
  } catch (...) {  // could not start a thread: let the ones running finish, then report it
    stop = true;
    for (auto& t : pool) t.join();
    throw;
  }
  work();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace matgraph::core_detail
