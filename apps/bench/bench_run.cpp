#include "bench_run.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>

#include "bench_cap.hpp"
#include "bench_common.hpp"
#include "bench_process.hpp"
#include "bench_progress.hpp"
#include "oto/apps/app_common.hpp"

namespace oto::bench {

namespace {

enum class CapState {
  kWaiting,   // oto trials of the world still to run here
  kCapped,    // others run with the world's cap
  kUncapped,  // no oto in the bench, or a shard that cannot know the cap
  kBlocked,   // an oto trial failed: the cap is unknown, others do not run
};

struct WorldState {
  CapState state = CapState::kWaiting;
  std::optional<WorldCap> cap;
};

struct Running {
  TrialKey key;
  std::chrono::steady_clock::time_point start;
};

fs::path log_file(const fs::path& out, const TrialKey& key) {
  return out / "logs" / key.world / key.method / ("seed-" + std::to_string(key.seed) + ".log");
}

std::string last_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

std::string describe(const TrialSummary& s, double wall_s) {
  return s.status + ", " + fixed(s.exploration_time_s, 1) + " s, " + fixed(s.distance_m, 1) +
         " m, coverage " + fixed(s.coverage, 4) + ", " + std::to_string(s.collisions) +
         " collisions (wall " + fixed(wall_s, 1) + " s)";
}

class Bench {
 public:
  ~Bench() {
    if (lock_ >= 0) ::close(lock_);
  }

  Bench(const BenchSpec& spec, const std::map<std::string, World>& worlds,
        const std::map<std::string, Variant>& variants, const RunOptions& options)
      : spec_(spec), worlds_(worlds), variants_(variants), opt_(options) {
    const auto keys = all_trials(spec);
    for (size_t i = 0; i < keys.size(); ++i)
      if (!spec.shard || in_shard(i, *spec.shard)) selection_.push_back(keys[i]);
    cap_dirs_.push_back(opt_.out);
    cap_dirs_.insert(cap_dirs_.end(), opt_.caps_from.begin(), opt_.caps_from.end());
    capped_ = !opt_.caps_from.empty() ||
              std::any_of(spec.methods.begin(), spec.methods.end(),
                          [](const std::string& m) { return m == kCapMethod; });
  }

  int run() {
    // One bench per folder at a time (shards get folders of their own).
    lock_ = ::open((opt_.out / ".oto_bench.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock_ < 0 || ::flock(lock_, LOCK_EX | LOCK_NB) != 0)
      throw apps::UsageError("--out: another oto_bench is running in " + opt_.out.string());
    size_t finished = 0;
    for (const auto& k : selection_) finished += is_finished(opt_.out, k) ? 1 : 0;
    if (finished > 0 && !opt_.resume)
      throw apps::UsageError("--out: " + opt_.out.string() +
                             " already holds finished trials of this bench (" +
                             std::to_string(finished) + "; pass --resume to continue it)");
    write_manifest(opt_.out, spec_);

    // Oto trials first (in trial order), then the others as their world's cap is known,
    // method by method in --methods order: the first method named after oto (tare, for
    // the paper's comparison) is done on every world before the next one starts; within
    // a method, next_ready() takes the longest world first.
    for (const auto& k : selection_)
      if (k.method == kCapMethod) {
        if (is_finished(opt_.out, k))
          ++done_before_;
        else
          queue_.push_back(k);
      }
    const size_t others_begin = queue_.size();
    for (const auto& k : selection_)
      if (k.method != kCapMethod) queue_.push_back(k);
    std::stable_sort(queue_.begin() + static_cast<std::ptrdiff_t>(others_begin), queue_.end(),
                     [&](const TrialKey& a, const TrialKey& b) {
                       return method_rank(a.method) < method_rank(b.method);
                     });

    progress_.emplace(selection_.size(), done_before_, opt_.jobs, ::isatty(STDOUT_FILENO) == 1);
    std::string head = "oto_bench: " + std::to_string(selection_.size()) + " trials";
    if (spec_.shard)
      head += " (shard " + std::to_string(spec_.shard->index) + "/" +
              std::to_string(spec_.shard->count) + ")";
    progress_->note(head + ", " + std::to_string(opt_.jobs) + " at a time, into " +
                    opt_.out.string());

    for (const auto& [name, world] : worlds_) resolve(name, true);
    ChildPool pool;
    while (!pool.interrupted()) {
      while (pool.running() < static_cast<size_t>(opt_.jobs) && launch_next(pool)) {
      }
      if (pool.running() == 0) break;
      const auto ended_now = pool.wait(std::chrono::milliseconds(1000));
      stopping_ = pool.interrupted() != 0;
      for (const auto& e : ended_now) ended(e);
      progress_->tick();
    }
    while (pool.running() > 0) {
      for (const auto& e : pool.wait(std::chrono::milliseconds(1000))) ended(e);
      progress_->tick();
    }
    progress_->close();
    if (pool.interrupted()) {
      std::printf(
          "oto_bench: interrupted (signal %d): finished trials are kept; continue with --resume\n",
          pool.interrupted());
      return 128 + pool.interrupted();
    }
    return failed_ > 0 ? 1 : 0;
  }

 private:
  bool ready(const TrialKey& k) const {
    if (k.method == kCapMethod) return true;
    const CapState s = state_.at(k.world).state;
    return s == CapState::kCapped || s == CapState::kUncapped;
  }

  bool oto_left(const std::string& world) const {
    const auto pred = [&](const TrialKey& k) { return k.world == world && k.method == kCapMethod; };
    return std::any_of(queue_.begin(), queue_.end(), pred) ||
           std::any_of(running_.begin(), running_.end(),
                       [&](const auto& r) { return pred(r.second.key); });
  }

  // Decides the world's cap once none of its oto trials is left to run here.
  void resolve(const std::string& world, bool initial) {
    WorldState& w = state_[world];
    if (w.state != CapState::kWaiting || oto_left(world)) return;
    w.cap = find_cap(cap_dirs_, world, seeds(spec_), spec_.cap_factor);
    if (w.cap) {
      w.state = CapState::kCapped;
      write_cap_file(opt_.out, world, *w.cap, spec_.cap_factor);
      if (has_others(world))
        progress_->note(world + ": others capped at " + fixed(w.cap->cap_s, 1) + " s (" +
                        fixed(spec_.cap_factor, 2) + " x oto's " + fixed(w.cap->max_oto_time_s, 1) +
                        " s, seed " + std::to_string(w.cap->max_seed) + ")");
    } else if (!capped_) {
      w.state = CapState::kUncapped;
    } else if (spec_.shard) {
      w.state = CapState::kUncapped;
      if (has_others(world))
        progress_->note(
            world +
            ": its oto trials are in other shards; others run with the default cap, merge "
            "keeps those that end before the real cap");
    } else {
      w.state = CapState::kBlocked;
      if (has_others(world))
        progress_->note(world + ": oto trials " + (initial ? "missing" : "failed") +
                        ", so the cap is unknown: other methods not run");
    }
    release(world);
  }

  size_t method_rank(const std::string& label) const {
    for (size_t i = 0; i < spec_.methods.size(); ++i)
      if (variant_label(spec_.methods[i]) == label) return i;
    return spec_.methods.size();
  }

  bool has_others(const std::string& world) const {
    return std::any_of(queue_.begin(), queue_.end(), [&](const TrialKey& k) {
      return k.world == world && k.method != kCapMethod;
    });
  }

  // The world's cap is decided: skip what is finished (and valid), drop what cannot run.
  void release(const std::string& world) {
    const WorldState& w = state_.at(world);
    std::vector<TrialKey> keep;
    for (const auto& k : queue_) {
      if (k.world != world || k.method == kCapMethod) {
        keep.push_back(k);
        continue;
      }
      if (w.state == CapState::kBlocked) {
        progress_->skipped(false);
        ++failed_;
        continue;
      }
      if (is_finished(opt_.out, k)) {
        bool valid = true;
        if (w.cap) {
          try {
            valid = within_cap(read_summary(opt_.out, k), w.cap->cap_s);
          } catch (const InputError&) {
            valid = false;
          }
        }
        if (valid) {
          progress_->skipped(true);
          continue;
        }
        progress_->note(trial_name(k) + ": not run with the cap of " + fixed(w.cap->cap_s, 1) +
                        " s: running it again");
      }
      keep.push_back(k);
    }
    queue_ = keep;
  }

  // The next trial to start: oto's in queue order; then, method by method,
  // the world where oto explored longest first (the cap's source, known once
  // the world is released), so the bench does not end on one long trial
  // running alone. Worlds without a cap (sharded runs) come after those with
  // one; ties keep the queue's order.
  std::vector<TrialKey>::iterator next_ready() {
    auto best = queue_.end();
    std::pair<size_t, double> best_rank;
    for (auto it = queue_.begin(); it != queue_.end(); ++it) {
      if (!ready(*it)) continue;
      if (it->method == kCapMethod) return it;
      const auto& cap = state_.at(it->world).cap;
      const std::pair<size_t, double> rank{method_rank(it->method), cap ? -cap->max_oto_time_s : 0.0};
      if (best == queue_.end() || rank < best_rank) {
        best = it;
        best_rank = rank;
      }
    }
    return best;
  }

  bool launch_next(ChildPool& pool) {
    const auto it = next_ready();
    if (it == queue_.end()) return false;
    const TrialKey key = *it;
    queue_.erase(it);
    const World& world = worlds_.at(key.world);
    const Variant& variant = variants_.at(key.method);
    std::vector<std::string> argv = {opt_.oto_explore.string(),
                                     "--world",
                                     world.yaml.string(),
                                     "--method",
                                     variant.method,
                                     "--seed",
                                     std::to_string(key.seed),
                                     "--out",
                                     trial_dir(opt_.out, key).string(),
                                     "--replace"};
    for (const auto& c : spec_.configs) argv.insert(argv.end(), {"--config", c});
    if (!variant.config.empty()) argv.insert(argv.end(), {"--config", variant.config.string()});
    if (key.method != kCapMethod && state_.at(key.world).cap)
      argv.insert(argv.end(), {"--config", cap_file(opt_.out, key.world).string()});
    argv.insert(argv.end(), spec_.explore_args.begin(), spec_.explore_args.end());
    if (!renders_seed(spec_, key.seed)) argv.push_back("--no-render");

    remove_staging(opt_.out, key);
    const fs::path log = log_file(opt_.out, key);
    std::error_code ec;
    fs::create_directories(log.parent_path(), ec);
    try {
      const pid_t pid = pool.spawn(argv, log);
      running_[pid] = {key, std::chrono::steady_clock::now()};
      progress_->started(key);
    } catch (const std::exception& e) {
      ++failed_;
      progress_->started(key);
      progress_->finished(key, false, std::string("failed to start: ") + e.what());
      if (key.method == kCapMethod) resolve(key.world, false);
    }
    return true;
  }

  void ended(const ChildPool::Ended& e) {
    const auto it = running_.find(e.pid);
    if (it == running_.end()) return;
    const Running r = it->second;
    running_.erase(it);
    remove_staging(opt_.out, r.key);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count();
    const fs::path log = log_file(opt_.out, r.key);
    std::string text;
    bool ok = e.exit_code == 0 && is_finished(opt_.out, r.key);
    if (ok) {
      try {
        text = describe(read_summary(opt_.out, r.key), wall);
      } catch (const InputError& err) {
        ok = false;
        text = err.what();
      }
    } else {
      text = e.signal ? "killed by signal " + std::to_string(e.signal)
                      : "failed (exit " + std::to_string(e.exit_code) + ")";
      const std::string last = last_line(log);
      if (!last.empty()) text += ": " + last;
      text += " [log " + log.string() + "]";
    }
    if (!ok) ++failed_;
    progress_->finished(r.key, ok, text);
    // Once interrupted no cap is decided: the oto trials did not all end.
    if (r.key.method == kCapMethod && !stopping_) resolve(r.key.world, false);
  }

  const BenchSpec& spec_;
  const std::map<std::string, World>& worlds_;
  const std::map<std::string, Variant>& variants_;
  const RunOptions& opt_;
  std::vector<TrialKey> selection_;
  std::vector<fs::path> cap_dirs_;
  bool capped_ = false;
  std::vector<TrialKey> queue_;
  std::map<pid_t, Running> running_;
  std::map<std::string, WorldState> state_;
  std::optional<Progress> progress_;
  size_t done_before_ = 0;
  size_t failed_ = 0;
  bool stopping_ = false;
  int lock_ = -1;
};

}  // namespace

int run_bench(const BenchSpec& spec, const std::map<std::string, World>& worlds,
              const std::map<std::string, Variant>& variants, const RunOptions& options) {
  return Bench(spec, worlds, variants, options).run();
}

}  // namespace oto::bench
