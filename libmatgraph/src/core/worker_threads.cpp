// The library's persistent worker threads (core/workers.hpp, run_on_workers).
#include <ATen/Parallel.h>

#include <dlfcn.h>

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "core/workers.hpp"

namespace matgraph::core_detail {
namespace {

// ATen's intra-op threads are OpenMP's, whose count is a per-thread setting; at::set_num_threads
// changes it for the calling thread and the process default, and resets ATen's oneDNN caches. The
// workers set only their own count, once, through OpenMP itself (looked up at run time).
using OmpSet = void (*)(int);
using OmpGet = int (*)();
OmpSet omp_set() {
  static const auto f = reinterpret_cast<OmpSet>(dlsym(RTLD_DEFAULT, "omp_set_num_threads"));
  return f;
}
OmpGet omp_get() {
  static const auto f = reinterpret_cast<OmpGet>(dlsym(RTLD_DEFAULT, "omp_get_max_threads"));
  return f;
}

class Pool {
 public:
  int run(int n, const std::function<void(int)>& job) {
    std::unique_lock<std::mutex> busy(busy_, std::try_to_lock);
    if (!busy.owns_lock() || n <= 1 || !omp_set() || !omp_get()) {  // another job is running: alone
      job(0);
      return 1;
    }
    {
      std::lock_guard<std::mutex> lock(mu_);
      while (static_cast<int>(started_) < n - 1) start(static_cast<int>(started_++) + 1);
      job_ = &job;
      wanted_ = n;
      running_ = n - 1;
      failure_ = nullptr;
      ++generation_;
    }
    wake_.notify_all();
    // The calling thread is worker 0, with one intra-op thread while it works.
    const int previous = omp_get()();
    omp_set()(1);
    std::exception_ptr mine;
    try {
      job(0);
    } catch (...) {
      mine = std::current_exception();
    }
    omp_set()(previous);
    std::unique_lock<std::mutex> lock(mu_);
    done_.wait(lock, [&] { return running_ == 0; });
    job_ = nullptr;
    if (mine) std::rethrow_exception(mine);
    if (failure_) std::rethrow_exception(failure_);
    return n;
  }

 private:
  void start(int index) {
    std::thread([this, index] {
      at::get_num_threads();  // ATen's one-time per-thread set-up first (it sets the count)...
      omp_set()(1);           // ...then one intra-op thread for good
      std::uint64_t seen = 0;
      std::unique_lock<std::mutex> lock(mu_);
      for (;;) {
        wake_.wait(lock, [&] { return generation_ != seen; });
        seen = generation_;
        if (index >= wanted_) continue;
        const std::function<void(int)>* job = job_;
        lock.unlock();
        std::exception_ptr err;
        try {
          (*job)(index);
        } catch (...) {
          err = std::current_exception();
        }
        lock.lock();
        if (err && !failure_) failure_ = err;
        if (--running_ == 0) done_.notify_all();
      }
    }).detach();
  }

  std::mutex busy_;  // one job at a time
  std::mutex mu_;
  std::condition_variable wake_, done_;
  std::size_t started_ = 0;
  std::uint64_t generation_ = 0;
  int wanted_ = 0, running_ = 0;
  const std::function<void(int)>* job_ = nullptr;
  std::exception_ptr failure_;
};

}  // namespace

int run_on_workers(int n, const std::function<void(int)>& job) {
  static Pool* pool = new Pool();  // never destroyed: its detached threads outlive static destruction
  return pool->run(n, job);
}

}  // namespace matgraph::core_detail
