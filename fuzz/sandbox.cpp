#include "fuzz/sandbox.h"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <stdexcept>
#include <utility>

namespace circumspect::fuzz {

namespace {

// The first byte of what a child writes says how the work ended; the rest is the payload. A
// child that dies before writing it leaves an empty pipe, which the parent reads as a crash.
constexpr char kCompleted = 'C', kThrew = 'T', kOutOfMemory = 'M';

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the parent is gone or killed us; nothing to report to
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

[[noreturn]] void child_main(int fd, const Work& work, const Limits& limits) {
  // A campaign killed by CI must not leave its cases running without a time limit.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (limits.memory_mb > 0) {
    rlimit limit{};
    limit.rlim_cur = limit.rlim_max = static_cast<rlim_t>(limits.memory_mb) << 20;
    setrlimit(RLIMIT_AS, &limit);
  }
  // The work must die by its own signal, so the parent can name it: handlers the caller installed
  // (a test framework's, a crash reporter's) are not the child's.
  for (int sig : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL, SIGTRAP, SIGINT, SIGTERM, SIGPIPE})
    ::signal(sig, SIG_DFL);
  // A crash must not leave a core file per case behind in the user's directory.
  rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  std::string out;
  try {
    out = kCompleted + work();
  } catch (const std::bad_alloc&) {
    out = std::string(1, kOutOfMemory) + "std::bad_alloc";
  } catch (const std::exception& e) {
    out = kThrew + std::string(e.what());
  } catch (...) {
    out = std::string(1, kThrew) + "an exception not derived from std::exception";
  }
  write_all(fd, out.data(), out.size());
  ::close(fd);
  // _exit: the parent's atexit handlers and static destructors are not the child's to run.
  _exit(0);
}

// Starts `work` in a child; returns its pid and the read end of its pipe.
std::pair<int, int> spawn(const Work& work, const Limits& limits) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  std::fflush(stdout);
  std::fflush(stderr);  // or the child would print the parent's buffered text a second time
  pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    child_main(fds[1], work, limits);
  }
  ::close(fds[1]);
  return {pid, fds[0]};
}

// Reads what is available; returns false at end of file.
bool read_some(int fd, std::string& bytes) {
  char buffer[1 << 16];
  for (;;) {
    ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.append(buffer, static_cast<std::size_t>(n));
    return true;
  }
}

ChildResult finish(int pid, std::string bytes, bool timed_out, double seconds) {
  ChildResult result;
  result.seconds = seconds;
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  if (timed_out) {
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  } else {
    // The pipe is closed, so the work is over; a child that still does not exit (a program that
    // closed its descriptors and went on) gets a few seconds, then SIGKILL, never a hang here.
    for (int tries = 0;; ++tries) {
      pid_t done = ::waitpid(pid, &status, WNOHANG);
      if (done == pid || (done < 0 && errno != EINTR)) break;
      if (tries == 500) ::kill(pid, SIGKILL);
      ::usleep(tries < 100 ? 100 : 10000);
    }
  }
  if (timed_out) {
    result.status = ChildResult::Status::timed_out;
    return result;
  }
  if (WIFSIGNALED(status)) {
    result.status = ChildResult::Status::crashed;
    result.signal = WTERMSIG(status);
    return result;
  }
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (result.exit_code != 0 || bytes.empty()) {
    result.status = ChildResult::Status::crashed;  // exit() inside the work, or a lost pipe
    return result;
  }
  switch (bytes[0]) {
    case kCompleted: result.status = ChildResult::Status::completed; break;
    case kThrew: result.status = ChildResult::Status::threw; break;
    case kOutOfMemory: result.status = ChildResult::Status::out_of_memory; break;
    default: result.status = ChildResult::Status::crashed; return result;
  }
  result.payload = bytes.substr(1);
  return result;
}

}  // namespace

std::string ChildResult::describe() const {
  char text[160];
  switch (status) {
    case Status::completed: return "completed";
    case Status::threw: return "threw: " + payload;
    case Status::out_of_memory: return "ran out of memory (std::bad_alloc at the memory limit)";
    case Status::timed_out:
      std::snprintf(text, sizeof text, "timed out after %.3g s", seconds);
      return text;
    case Status::crashed:
      if (signal != 0)
        std::snprintf(text, sizeof text, "crashed (signal %d, %s)", signal, strsignal(signal));
      else if (exit_code != 0)
        std::snprintf(text, sizeof text, "exited with status %d", exit_code);
      else
        std::snprintf(text, sizeof text, "ended without a result");
      return text;
  }
  return "?";
}

ChildResult run_in_child(const Work& work, const Limits& limits) {
  ChildPool pool(1, limits);
  pool.submit(0, work);
  std::size_t tag = 0;
  ChildResult result;
  pool.next(tag, result);
  return result;
}

ChildPool::ChildPool(unsigned jobs, Limits limits) : jobs_(jobs == 0 ? 1 : jobs), limits_(limits) {
  // A child that dies leaves a closed pipe; writing to it must not kill the parent. (The
  // parent only reads, but a SIGPIPE default could still hit a child's own writes: ignore it
  // so the child reports an error instead.)
  ::signal(SIGPIPE, SIG_IGN);
}

ChildPool::~ChildPool() {
  for (auto& r : running_) {
    ::kill(r.pid, SIGKILL);
    ::close(r.fd);
    int status = 0;
    ::waitpid(r.pid, &status, 0);
  }
}

void ChildPool::submit(std::size_t tag, const Work& work) {
  while (running_.size() >= jobs_) collect(true);
  auto [pid, fd] = spawn(work, limits_);
  running_.push_back(Running{tag, pid, fd, now_seconds(), {}, false});
}

bool ChildPool::next(std::size_t& tag, ChildResult& result, bool block) {
  if (!block && done_.empty()) collect(false);
  while (done_.empty()) {
    if (!block || running_.empty()) return false;
    collect(true);
  }
  tag = done_.front().first;
  result = std::move(done_.front().second);
  done_.erase(done_.begin());
  return true;
}

void ChildPool::collect(bool block) {
  if (running_.empty()) return;
  std::vector<pollfd> fds;
  double wait = 0.25;  // re-check deadlines at least this often
  double t = now_seconds();
  for (const auto& r : running_) {
    fds.push_back(pollfd{r.fd, POLLIN, 0});
    if (limits_.seconds > 0) wait = std::min(wait, std::max(0.0, r.started + limits_.seconds - t));
  }
  int timeout_ms = block ? static_cast<int>(std::ceil(wait * 1000)) : 0;
  int ready = ::poll(fds.data(), fds.size(), timeout_ms);
  if (ready < 0 && errno != EINTR) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
  t = now_seconds();
  for (std::size_t i = running_.size(); i-- > 0;) {
    Running& r = running_[i];
    if (ready > 0 && (fds[i].revents & (POLLIN | POLLHUP | POLLERR)))
      r.eof = !read_some(r.fd, r.bytes);
    bool overdue = limits_.seconds > 0 && t - r.started > limits_.seconds;
    // The parent may come back late (generating a large case, printing): a child that has
    // finished by now is no time-out, so drain what it wrote before deciding.
    while (overdue && !r.eof) {
      pollfd one{r.fd, POLLIN, 0};
      if (::poll(&one, 1, 0) <= 0 || !(one.revents & (POLLIN | POLLHUP | POLLERR))) break;
      r.eof = !read_some(r.fd, r.bytes);
    }
    if (!r.eof && !overdue) continue;
    ::close(r.fd);
    done_.emplace_back(r.tag, finish(r.pid, std::move(r.bytes), !r.eof, t - r.started));
    running_.erase(running_.begin() + static_cast<std::ptrdiff_t>(i));
  }
}

}  // namespace circumspect::fuzz
