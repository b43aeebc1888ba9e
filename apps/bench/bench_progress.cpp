#include "bench_progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "bench_common.hpp"

namespace oto::bench {

namespace {

std::string duration(double s) {
  const long t = std::lround(std::max(0.0, s));
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof(buf), "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof(buf), "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof(buf), "%lds", t);
  return buf;
}

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}

}  // namespace

Progress::Progress(size_t total, size_t done, int jobs, bool tty)
    : total_(total), done_(done), jobs_(jobs), tty_(tty) {}

void Progress::started(const TrialKey& key) { running_[trial_name(key)] = Clock::now(); }

void Progress::finished(const TrialKey& key, bool ok, const std::string& text) {
  const auto it = running_.find(trial_name(key));
  if (it != running_.end()) {
    const double s = std::chrono::duration<double>(Clock::now() - it->second).count();
    if (ok) {
      wall_s_[key.world].push_back(s);
      all_wall_s_.push_back(s);
    }
    running_.erase(it);
  }
  ok ? ++done_ : ++failed_;
  // On a terminal the status line already counts successes; failures stay visible.
  if (!tty_ || !ok) {
    std::string line = "[";
    line += std::to_string(done_ + failed_) + "/" + std::to_string(total_) + "] " +
            trial_name(key) + ": " + text;
    print_line(line);
  }
  tick();
}

void Progress::skipped(bool ok) { ok ? ++done_ : ++failed_; }

void Progress::note(const std::string& text) {
  print_line(text);
  tick();
}

void Progress::print_line(const std::string& text) {
  if (tty_ && open_) std::fputs("\r\033[K", stdout);
  std::fputs((text + "\n").c_str(), stdout);
  open_ = false;
  std::fflush(stdout);
}

std::string Progress::status_line() const {
  std::string line = "oto_bench: " + std::to_string(done_) + "/" + std::to_string(total_) +
                     " done, " + std::to_string(running_.size()) + " running";
  if (failed_) line += ", " + std::to_string(failed_) + " failed";
  line += ", elapsed " + duration(std::chrono::duration<double>(Clock::now() - start_).count());
  // ETA: each left trial takes the mean duration of this world's finished
  // trials (or of all of them), jobs at a time.
  if (all_wall_s_.empty()) return line + ", ETA --";
  const size_t settled = done_ + failed_ + running_.size();
  const size_t pending = total_ > settled ? total_ - settled : 0;
  double work = 0.0;
  for (const auto& [name, t0] : running_) {
    const auto w = wall_s_.find(name.substr(0, name.find('/')));
    const double est = w != wall_s_.end() ? mean(w->second) : mean(all_wall_s_);
    work += std::max(0.0, est - std::chrono::duration<double>(Clock::now() - t0).count());
  }
  work += static_cast<double>(pending) * mean(all_wall_s_);
  return line + ", ETA " + duration(work / jobs_);
}

void Progress::tick() {
  if (!tty_) return;
  std::fputs(("\r\033[K" + status_line()).c_str(), stdout);
  open_ = true;
  std::fflush(stdout);
}

void Progress::close() {
  if (tty_ && open_) std::fputs("\n", stdout);
  open_ = false;
  std::fflush(stdout);
}

}  // namespace oto::bench
