#pragma once
// Progress lines on stderr for long programs. On a terminal one line is
// rewritten in place a few times a second; otherwise (CI logs, a bench's
// trial logs) one line is written per update, at most one every period_s.
// Quiet: nothing. Reads the wall clock only to pace the lines.

#include <chrono>
#include <string>

namespace oto::apps {

class ProgressLine {
 public:
  ProgressLine(std::string program, bool quiet, double log_period_s = 10.0);
  ~ProgressLine() { finish(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // Whether an update would be shown now (build the text only then).
  bool due() const;
  // Shows text (if due, or at once with force).
  void update(const std::string& text, bool force = false);
  // Ends the line on a terminal; the next update starts a new one (after a period).
  void finish();
  // Wall seconds since construction.
  double elapsed_s() const;

 private:
  using Clock = std::chrono::steady_clock;
  std::string program_;
  bool quiet_, terminal_;
  double period_s_;
  Clock::time_point start_, last_;
  bool shown_ = false, open_ = false;
};

}  // namespace oto::apps
