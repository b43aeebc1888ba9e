#pragma once
// Progress of a bench on stdout: on a terminal, one status line rewritten in
// place (done/total, running, failed, ETA) with finished failures and notes
// printed above it; otherwise one plain line per finished trial.

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "bench_layout.hpp"

namespace oto::bench {

class Progress {
 public:
  // total: trials of this bench (or shard); done: those already finished.
  Progress(size_t total, size_t done, int jobs, bool tty);

  void started(const TrialKey& key);
  // A trial ended; text describes it (its status line, or why it failed).
  void finished(const TrialKey& key, bool ok, const std::string& text);
  // A trial that was finished before (resume) or will not run (failed).
  void skipped(bool ok);
  void note(const std::string& text);  // a line of its own
  void tick();                         // redraws the status line (terminal only)
  void close();                        // ends the status line

 private:
  using Clock = std::chrono::steady_clock;
  std::string status_line() const;
  void print_line(const std::string& text);

  size_t total_;
  size_t done_;
  size_t failed_ = 0;
  int jobs_;
  bool tty_;
  bool open_ = false;
  Clock::time_point start_ = Clock::now();
  std::map<std::string, Clock::time_point> running_;   // by trial name
  std::map<std::string, std::vector<double>> wall_s_;  // finished durations by world
  std::vector<double> all_wall_s_;
};

}  // namespace oto::bench
