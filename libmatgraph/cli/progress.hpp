#pragma once
// One progress line on stderr for the long-running commands: redrawn in place on a terminal
// (at most 4 times a second), one line every 10 s into a log; Ctrl-C sets a flag the commands'
// progress callbacks read so that the library stops cleanly.
#include <atomic>
#include <chrono>
#include <string>

namespace matgraph::cli {

/// Set by SIGINT once install_interrupt_handler() ran.
extern std::atomic<bool> g_interrupted;
void install_interrupt_handler();

/// "1m05s" / "2h03m"; "?" for negative or absurd values.
std::string hms(double seconds);
/// "[#####-----]" of `width` characters for a fraction in [0, 1].
std::string bar(double fraction, int width = 24);

class ProgressLine {
 public:
  explicit ProgressLine(bool quiet);
  /// Shows `text` if due (or `force`); returns whether it was drawn.
  bool show(const std::string& text, bool force = false);
  /// Ends the line (a newline after in-place redraws).
  void finish();
  ~ProgressLine() { finish(); }

 private:
  bool quiet_, tty_, drawn_ = false;
  std::chrono::steady_clock::time_point shown_{};
};

}  // namespace matgraph::cli
