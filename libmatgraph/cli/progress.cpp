// The shared progress line.
#include "cli/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>

namespace matgraph::cli {

std::atomic<bool> g_interrupted{false};

namespace {
extern "C" void on_interrupt(int) { g_interrupted = true; }
}  // namespace

void install_interrupt_handler() { std::signal(SIGINT, on_interrupt); }

std::string hms(double s) {
  if (!(s >= 0) || s > 1e7) return "?";
  const long t = static_cast<long>(s + 0.5);
  return t >= 3600 ? fmt::format("{}h{:02d}m", t / 3600, (t % 3600) / 60) : fmt::format("{}m{:02d}s", t / 60, t % 60);
}

std::string bar(double f, int width) {
  const int filled = static_cast<int>(width * std::clamp(f, 0.0, 1.0));
  return "[" + std::string(static_cast<std::size_t>(filled), '#') +
         std::string(static_cast<std::size_t>(width - filled), '-') + "]";
}

ProgressLine::ProgressLine(bool quiet) : quiet_(quiet), tty_(isatty(fileno(stderr)) != 0) {}

bool ProgressLine::show(const std::string& text, bool force) {
  if (quiet_) return false;
  const auto now = std::chrono::steady_clock::now();
  if (!force && drawn_ && now - shown_ < std::chrono::milliseconds(tty_ ? 250 : 10000)) return false;
  shown_ = now;
  std::fprintf(stderr, "%s%s%s", tty_ ? "\r" : "", text.c_str(), tty_ ? "   " : "\n");
  std::fflush(stderr);
  drawn_ = true;
  return true;
}

void ProgressLine::finish() {
  if (drawn_ && tty_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace matgraph::cli
