#include <ATen/Parallel.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <dlfcn.h>
#include <malloc.h>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>

#include "matgraph/core.hpp"

namespace matgraph {
namespace {

int default_threads() {
  if (const char* env = std::getenv("MATGRAPH_NUM_THREADS")) {
    int n = std::atoi(env);
    if (n > 0) return n;
  }
  unsigned hw = std::thread::hardware_concurrency();
  return hw > 0 ? static_cast<int>(hw) : 1;
}

std::atomic<bool> g_configured{false};

// Evaluation allocates and frees many image-sized tensors. With glibc's defaults each one above the
// mmap threshold is a fresh mmap whose pages fault in again on first touch, and freed heap top is
// trimmed back to the OS: measured 3-7x slower at 512-1024 px (docs/performance.md). Keep such
// memory in the heap instead. Process wide, so applications can opt out: MATGRAPH_MALLOC_TUNING=0.
void tune_malloc() {
  const char* env = std::getenv("MATGRAPH_MALLOC_TUNING");
  if (env && std::strcmp(env, "0") == 0) return;
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);  // glibc's maximum on 64-bit
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
  mallopt(M_TOP_PAD, 64 * 1024 * 1024);
}

std::once_flag g_malloc_once;

// OpenBLAS (Debian's libopenblas0-pthread behind torch's matrix products) keeps its own pool of
// one thread per core, whose idle threads spin in sched_yield: with the library's workers each on
// one intra-op thread, they took ~40 % of the CPU in sampling (perf). Its thread count follows the
// intra-op count. Looked up at run time: other BLAS builds have no such function.
void set_blas_threads(int n) {
  using Setter = void (*)(int);
  static const auto setter = reinterpret_cast<Setter>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (setter && n > 0) setter(n);
}

void set_all_threads(int n) {
  at::set_num_threads(n);
  set_blas_threads(n);
}

}  // namespace

void set_num_threads(int n) {
  // Debian's torch starts with one intra-op thread whatever the machine: always set it explicitly.
  g_configured = true;
  std::call_once(g_malloc_once, tune_malloc);  // (training measured a third faster with it)
  set_all_threads(n > 0 ? n : default_threads());
}

int num_threads() {
  ensure_runtime();
  return at::get_num_threads();
}

ScopedNumThreads::ScopedNumThreads(int n) {
  if (n <= 0) return;
  ensure_runtime();  // so that the count restored later is the configured one, not ATen's initial one
  previous_ = at::get_num_threads();
  if (previous_ != n) set_all_threads(n);
}

ScopedNumThreads::~ScopedNumThreads() {
  if (previous_ > 0 && at::get_num_threads() != previous_) set_all_threads(previous_);
}

void ensure_runtime() {
  std::call_once(g_malloc_once, tune_malloc);
  if (!g_configured.exchange(true)) set_all_threads(default_threads());
}

std::shared_ptr<spdlog::logger> logger() {
  static std::shared_ptr<spdlog::logger> log = [] {
    auto existing = spdlog::get("matgraph");
    if (existing) return existing;
    auto l = spdlog::stderr_color_mt("matgraph");
    l->set_level(spdlog::level::warn);
    l->set_pattern("matgraph: %l: %v");
    return l;
  }();
  return log;
}

}  // namespace matgraph
