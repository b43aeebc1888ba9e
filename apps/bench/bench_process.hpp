#pragma once
// Child processes of oto_bench: oto_explore runs started with fork + exec and
// reaped with waitpid. While a ChildPool exists, SIGINT, SIGTERM and SIGHUP
// are held back from oto_bench and collected by wait(), which forwards them
// to the running children; the caller then waits for the children and exits.
// Children start with an empty signal mask, default dispositions for INT and
// TERM (an ignored SIGHUP, as under nohup, stays ignored), stdin from
// /dev/null, and get SIGTERM if oto_bench itself dies (PR_SET_PDEATHSIG).

#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace oto::bench {

class ChildPool {
 public:
  ChildPool();
  ~ChildPool();
  ChildPool(const ChildPool&) = delete;
  ChildPool& operator=(const ChildPool&) = delete;

  // Starts argv[0] with stdout and stderr into log (truncated). Throws
  // std::runtime_error if the log cannot be opened or the program not run.
  pid_t spawn(const std::vector<std::string>& argv, const std::filesystem::path& log);

  struct Ended {
    pid_t pid = 0;
    int exit_code = -1;  // -1 if killed by a signal
    int signal = 0;
  };
  // Waits up to timeout for a child to end or a signal to arrive (forwarding
  // INT/TERM/HUP to every child); returns the children that ended.
  std::vector<Ended> wait(std::chrono::milliseconds timeout);

  int interrupted() const { return signal_; }  // first INT/TERM/HUP received, 0 if none
  size_t running() const { return pids_.size(); }

 private:
  sigset_t held_;
  sigset_t old_mask_;
  std::set<pid_t> pids_;
  int signal_ = 0;
};

// Runs argv to its end and returns its stdout (stderr discarded); empty if it
// could not be run.
std::string capture_stdout(const std::vector<std::string>& argv);

// Runs argv to its end with stdout and stderr into log; returns its exit
// code, or -1 if it could not be run or was killed.
int run_logged(const std::vector<std::string>& argv, const std::filesystem::path& log);

// The methods oto_explore lists in its --help ("methods: a, b, c"); empty if
// it lists none (then any method is passed through to it).
std::vector<std::string> explore_methods(const std::filesystem::path& oto_explore);

}  // namespace oto::bench
