#include "oto/apps/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace oto::apps {

namespace {
constexpr double kTerminalPeriodS = 0.25;
}

ProgressLine::ProgressLine(std::string program, bool quiet, double log_period_s)
    : program_(std::move(program)),
      quiet_(quiet),
      terminal_(::isatty(STDERR_FILENO) == 1),
      period_s_(terminal_ ? kTerminalPeriodS : log_period_s),
      start_(Clock::now()),
      last_(start_) {}

double ProgressLine::elapsed_s() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

bool ProgressLine::due() const {
  return !quiet_ && (!shown_ || std::chrono::duration<double>(Clock::now() - last_).count() >= period_s_);
}

void ProgressLine::update(const std::string& text, bool force) {
  if (quiet_ || (!force && !due())) return;
  if (terminal_)
    std::fprintf(stderr, "\r%s: %s\033[K", program_.c_str(), text.c_str());
  else
    std::fprintf(stderr, "%s: %s\n", program_.c_str(), text.c_str());
  std::fflush(stderr);
  last_ = Clock::now();
  shown_ = true;
  open_ = terminal_;
}

void ProgressLine::finish() {
  if (open_) std::fputc('\n', stderr);
  open_ = false;
}

}  // namespace oto::apps
