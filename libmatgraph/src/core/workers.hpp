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
