#pragma once
// matgraph core: the error hierarchy, library version, threading and logging settings.
// Every other area builds on this header; it pulls in nothing heavy.

#include <memory>
#include <stdexcept>
#include <string>

#include "matgraph/version.hpp"

// MATGRAPH_API marks the library's public classes and functions (it is built with hidden visibility).
// MATGRAPH_STATIC: the static library (its CMake target defines it for consumers too);
// matgraph_EXPORTS: building the shared library (CMake's DEFINE_SYMBOL of the target `matgraph`).
#if defined(MATGRAPH_STATIC)
#define MATGRAPH_API
#elif defined(_WIN32)
#if defined(matgraph_EXPORTS)
#define MATGRAPH_API __declspec(dllexport)
#else
#define MATGRAPH_API __declspec(dllimport)
#endif
#elif defined(__GNUC__) || defined(__clang__)
#define MATGRAPH_API __attribute__((visibility("default")))
#else
#define MATGRAPH_API
#endif

namespace spdlog {
class logger;
}

namespace matgraph {

/// Root of every exception the library throws.
class MATGRAPH_API Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
/// A file or string could not be parsed (malformed JSON, wrong format version, ...).
class MATGRAPH_API ParseError : public Error {
 public:
  using Error::Error;
};
/// A graph breaks a structural rule (cycle, unknown type, bad parameter value, ...).
class MATGRAPH_API ValidationError : public Error {
 public:
  using Error::Error;
};
/// Reading or writing a file failed.
class MATGRAPH_API IoError : public Error {
 public:
  using Error::Error;
};
/// Evaluation of a graph failed (bad resolution, inconsistent parameter batch, ...).
class MATGRAPH_API EvalError : public Error {
 public:
  using Error::Error;
};
/// A Substance graph uses node types or parameters matgraph does not implement (strict import).
class MATGRAPH_API ImportError : public Error {
 public:
  using Error::Error;
};
/// A model file is missing, corrupt or of the wrong version.
class MATGRAPH_API ModelError : public Error {
 public:
  using Error::Error;
};

/// The library's version string ("MAJOR.MINOR.PATCH") as compiled into the shared library.
MATGRAPH_API const char* version();

/// Sets the number of intra-op threads used by evaluation and rendering. Process wide: this is
/// ATen's one intra-op pool, shared by every thread and every library in the process that uses
/// torch. n <= 0 restores the default: MATGRAPH_NUM_THREADS if set, else the hardware concurrency.
/// To change it for one piece of work only, use ScopedNumThreads.
MATGRAPH_API void set_num_threads(int n);
/// The number of intra-op threads currently in use.
MATGRAPH_API int num_threads();

/// Sets the intra-op thread count for its own lifetime and restores the previous count when
/// destroyed (also when an exception unwinds the scope). n <= 0 changes nothing. The count is still
/// ATen's process-wide setting while the object lives: two threads holding scopes with different
/// counts at the same time see whichever was set last. Not copyable or movable.
class MATGRAPH_API ScopedNumThreads {
 public:
  explicit ScopedNumThreads(int n);
  ~ScopedNumThreads();
  ScopedNumThreads(const ScopedNumThreads&) = delete;
  ScopedNumThreads& operator=(const ScopedNumThreads&) = delete;

 private:
  int previous_ = 0;  // 0: nothing to restore
};
/// Applies the default thread setting and glibc malloc tuning (large blocks stay in the heap;
/// opt out with MATGRAPH_MALLOC_TUNING=0) once; called by every entry point that computes.
MATGRAPH_API void ensure_runtime();

/// The library's logger (named "matgraph"); applications may change its level or sinks.
MATGRAPH_API std::shared_ptr<spdlog::logger> logger();

}  // namespace matgraph
