#include "bench_process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace oto::bench {

namespace {

constexpr int kForwarded[] = {SIGINT, SIGTERM, SIGHUP};

// fork + exec with stdout and stderr on out_fd (and err_fd); exec errors come
// back through a close-on-exec pipe. Between fork and exec the child calls
// only async-signal-safe functions.
pid_t start(const std::vector<std::string>& argv, int out_fd, int err_fd) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int status_pipe[2];
  if (::pipe2(status_pipe, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(status_pipe[0]);
    ::close(status_pipe[1]);
    throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  }
  if (pid == 0) {
    // Dispositions are inherited as they are (the pool only ever sets SIG_DFL).
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the parent died before prctl
    const int in = ::open("/dev/null", O_RDONLY);
    if (in >= 0) ::dup2(in, 0);
    ::dup2(out_fd, 1);
    ::dup2(err_fd, 2);
    ::execv(args[0], args.data());
    const int err = errno;
    [[maybe_unused]] const ssize_t n = ::write(status_pipe[1], &err, sizeof(err));
    ::_exit(127);
  }
  ::close(status_pipe[1]);
  int err = 0;
  ssize_t n;
  do n = ::read(status_pipe[0], &err, sizeof(err));
  while (n < 0 && errno == EINTR);
  ::close(status_pipe[0]);
  if (n == static_cast<ssize_t>(sizeof(err))) {
    ::waitpid(pid, nullptr, 0);
    throw std::runtime_error(argv[0] + ": cannot run: " + std::strerror(err));
  }
  return pid;
}

}  // namespace

ChildPool::ChildPool() {
  sigemptyset(&held_);
  for (const int sig : kForwarded) {
    struct sigaction old {};
    ::sigaction(sig, nullptr, &old);
    // nohup's ignored SIGHUP stays ignored; a shell starts background jobs
    // with SIGINT ignored, but an interrupt should still stop the bench.
    if (sig == SIGHUP && old.sa_handler == SIG_IGN) continue;
    sigaddset(&held_, sig);
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    ::sigaction(sig, &dfl, nullptr);
  }
  sigaddset(&held_, SIGCHLD);
  ::sigprocmask(SIG_BLOCK, &held_, &old_mask_);
}

ChildPool::~ChildPool() {
  // Reached with children only on an internal error: stop them, reap them.
  for (const pid_t pid : pids_) ::kill(pid, SIGTERM);
  for (const pid_t pid : pids_) ::waitpid(pid, nullptr, 0);
  ::sigprocmask(SIG_SETMASK, &old_mask_, nullptr);
}

pid_t ChildPool::spawn(const std::vector<std::string>& argv, const std::filesystem::path& log) {
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(log.string() + ": cannot open: " + std::strerror(errno));
  pid_t pid = 0;
  try {
    pid = start(argv, fd, fd);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
  pids_.insert(pid);
  return pid;
}

std::vector<ChildPool::Ended> ChildPool::wait(std::chrono::milliseconds timeout) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(timeout.count() / 1000);
  ts.tv_nsec = static_cast<long>(timeout.count() % 1000) * 1000000L;
  siginfo_t info{};
  const int sig = ::sigtimedwait(&held_, &info, &ts);
  if (sig == SIGINT || sig == SIGTERM || sig == SIGHUP) {
    if (signal_ == 0) signal_ = sig;
    for (const pid_t pid : pids_) ::kill(pid, sig);
  }
  std::vector<Ended> ended;
  for (auto it = pids_.begin(); it != pids_.end();) {
    int status = 0;
    const pid_t r = ::waitpid(*it, &status, WNOHANG);
    if (r == *it) {
      Ended e;
      e.pid = r;
      if (WIFEXITED(status))
        e.exit_code = WEXITSTATUS(status);
      else if (WIFSIGNALED(status))
        e.signal = WTERMSIG(status);
      ended.push_back(e);
      it = pids_.erase(it);
    } else {
      ++it;
    }
  }
  return ended;
}

std::string capture_stdout(const std::vector<std::string>& argv) {
  int out[2];
  if (::pipe2(out, O_CLOEXEC) != 0) return {};
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  pid_t pid = -1;
  try {
    pid = start(argv, out[1], null >= 0 ? null : out[1]);
  } catch (const std::exception&) {
    pid = -1;
  }
  ::close(out[1]);
  if (null >= 0) ::close(null);
  std::string text;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(out[0], buf, sizeof(buf));
    if (n > 0)
      text.append(buf, static_cast<size_t>(n));
    else if (n == 0 || errno != EINTR)
      break;
  }
  ::close(out[0]);
  if (pid > 0) ::waitpid(pid, nullptr, 0);
  return text;
}

int run_logged(const std::vector<std::string>& argv, const std::filesystem::path& log) {
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return -1;
  pid_t pid = -1;
  try {
    pid = start(argv, fd, fd);
  } catch (const std::exception&) {
    pid = -1;
  }
  ::close(fd);
  if (pid < 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::string> explore_methods(const std::filesystem::path& oto_explore) {
  // One method a line: its name, then its description.
  std::istringstream listing(capture_stdout({oto_explore.string(), "--list-methods"}));
  std::vector<std::string> methods;
  for (std::string line; std::getline(listing, line);) {
    std::istringstream words(line);
    if (std::string name; words >> name) methods.push_back(name);
  }
  return methods;
}

}  // namespace oto::bench
