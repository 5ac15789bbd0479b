#include "registry/exec.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "core/io.h"

namespace circumspect {

namespace {

constexpr std::string_view kPrefix = "exec:";
// The end of each captured stream that is kept: enough for a message and a backtrace's head.
constexpr std::size_t kKeptBytes = 4096;
// What of it goes into a failure's one-line message.
constexpr std::size_t kShownBytes = 240;

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool executable_file(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

// As execvp searches: a name with a '/' is a path; otherwise each PATH entry in turn (an empty
// entry is the current directory).
std::string find_program(const std::string& name) {
  if (name.find('/') != std::string::npos) {
    if (!executable_file(name))
      throw std::invalid_argument("exec: '" + name + "' is not an executable file");
    return name;
  }
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  for (;;) {
    std::size_t end = dirs.find(':', start);
    std::string dir = dirs.substr(start, end == std::string::npos ? std::string::npos : end - start);
    std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + name;
    if (executable_file(candidate)) return candidate;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  throw std::invalid_argument("exec: no program '" + name + "' on PATH");
}

// A private directory, removed with everything in it when the run ends, however it ends.
class TempDir {
 public:
  TempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/circumspect-exec-XXXXXX";
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    if (!::mkdtemp(buffer.data()))
      throw std::runtime_error("exec: cannot make a temporary directory from " + pattern + ": " +
                               std::strerror(errno));
    path_ = buffer.data();
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Descriptors closed on every path out.
class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() { reset(); }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  void reset(int fd = -1) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = fd;
  }

 private:
  int fd_ = -1;
};

void make_pipe(Fd& read_end, Fd& write_end) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("exec: pipe: ") + std::strerror(errno));
  read_end.reset(fds[0]);
  write_end.reset(fds[1]);
}

// The forked child's side, up to execv: only async-signal-safe calls (the caller may have
// threads). Any failure before the exec is written to `error_fd` as an errno and ends the child
// with status 127.
[[noreturn]] void exec_child(const char* program, char* const* argv, int out_fd, int err_fd,
                             int error_fd, pid_t parent, const ExecLimits& limits) {
  auto fail = [&](int err) {
    ssize_t ignored = ::write(error_fd, &err, sizeof err);
    (void)ignored;
    _exit(127);
  };
  // Its own process group, so that one kill reaches every process it starts.
  ::setpgid(0, 0);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) _exit(127);  // the caller died before the line above took effect
  if (limits.memory_mb > 0) {
    rlimit limit{};
    limit.rlim_cur = limit.rlim_max = static_cast<rlim_t>(limits.memory_mb) << 20;
    if (::setrlimit(RLIMIT_AS, &limit) != 0) fail(errno);
  }
  rlimit no_core{0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);
  // Ignored signals stay ignored across execv (the sandbox ignores SIGPIPE); a program must
  // meet the defaults, with nothing blocked.
  for (int sig = 1; sig < NSIG; ++sig)
    if (sig != SIGKILL && sig != SIGSTOP) ::signal(sig, SIG_DFL);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  int null_fd = ::open("/dev/null", O_RDONLY);
  if (null_fd < 0) fail(errno);
  if (::dup2(null_fd, 0) < 0 || ::dup2(out_fd, 1) < 0 || ::dup2(err_fd, 2) < 0) fail(errno);
  // No descriptor of the caller's (a sandbox's result pipe) may stay open in the program: a
  // lingering descendant would hold it. The error pipe is close-on-exec already.
  if (::close_range(3, ~0U, CLOSE_RANGE_CLOEXEC) != 0) {
    long most = std::min(::sysconf(_SC_OPEN_MAX), 65536L);
    for (int fd = 3; fd < most; ++fd) ::fcntl(fd, F_SETFD, FD_CLOEXEC);
  }
  ::execv(program, argv);
  fail(errno);
  _exit(127);  // fail() does not return; this says so to the compiler
}

// Appends what `fd` has now, keeping the last kKeptBytes; false at end of file.
bool read_tail(int fd, std::string& tail) {
  char buffer[1 << 14];
  for (;;) {
    ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == EAGAIN) return true;
    if (n <= 0) return false;
    tail.append(buffer, static_cast<std::size_t>(n));
    if (tail.size() > kKeptBytes) tail.erase(0, tail.size() - kKeptBytes);
    return true;
  }
}

struct Ended {
  bool timed_out = false;
  int status = 0;       // waitpid's
  long max_rss_kb = 0;  // the program's peak resident memory
  double seconds = 0;
  std::string out, err;  // the ends of stdout and stderr
};

// Kills the rest of the process group `pgid` once its leader has been reaped, and reaps every
// member that becomes our child (the subreaper makes orphans ours). Bounded: a member that
// escaped into another parent's care is killed, not waited for beyond a second.
void bury_group(pid_t pgid) {
  const double stop = now_seconds() + 1;
  ::kill(-pgid, SIGKILL);
  while (::kill(-pgid, 0) == 0 && now_seconds() < stop) {
    int status = 0;
    if (::waitpid(-pgid, &status, WNOHANG) <= 0) ::usleep(200);
  }
}

// Waits for the program (pid, leader of its group) to end or for the time limit, reading its
// output meanwhile. A descendant that keeps the pipes open does not keep the run alive: the
// leader's exit ends it.
Ended wait_for(pid_t pid, int out_fd, int err_fd, const ExecLimits& limits, double started) {
  Ended e;
  pollfd fds[2] = {{out_fd, POLLIN, 0}, {err_fd, POLLIN, 0}};
  double idle = 0.0002;  // seconds between checks once both pipes are closed, growing to 50 ms
  for (;;) {
    double left = limits.seconds > 0 ? started + limits.seconds - now_seconds() : 1e9;
    siginfo_t info{};
    // WNOWAIT: the leader stays a zombie, so its pid (the group's id) cannot be reused while
    // the group is killed below.
    if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
        info.si_pid == pid)
      break;
    if (left <= 0) {
      e.timed_out = true;
      break;
    }
    if (fds[0].fd < 0 && fds[1].fd < 0) {
      // Both pipes closed: the program is ending, or went on without them.
      ::usleep(static_cast<useconds_t>(std::min(left, idle) * 1e6));
      idle = std::min(idle * 2, 0.05);
      continue;
    }
    // The pipes close when the program ends (unless a descendant holds them): poll wakes then.
    int ready = ::poll(fds, 2, static_cast<int>(std::ceil(std::min(left, 0.05) * 1000)));
    if (ready > 0)
      for (int i = 0; i < 2; ++i)
        if (fds[i].fd >= 0 && (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) &&
            !read_tail(fds[i].fd, i == 0 ? e.out : e.err))
          fds[i].fd = -1;
  }
  ::kill(-pid, SIGKILL);  // the leader is still unreaped: -pid is this group and no other
  rusage usage{};
  while (::wait4(pid, &e.status, 0, &usage) < 0 && errno == EINTR) {
  }
  e.max_rss_kb = usage.ru_maxrss;
  bury_group(pid);
  e.seconds = now_seconds() - started;
  // What was written before the end is still in the pipes (every writer is dead now).
  for (int i = 0; i < 2; ++i)
    if (fds[i].fd >= 0) {
      ::fcntl(fds[i].fd, F_SETFL, O_NONBLOCK);
      while (read_tail(fds[i].fd, i == 0 ? e.out : e.err)) {
        pollfd one{fds[i].fd, POLLIN, 0};
        if (::poll(&one, 1, 0) <= 0) break;
      }
    }
  return e;
}

// The end of the program's stderr (or stdout when stderr is empty) for a message, one line.
std::string said(const Ended& e) {
  std::string text = e.err.find_first_not_of(" \t\r\n") != std::string::npos ? e.err : e.out;
  std::string line;
  for (char c : text) {
    if (is_blank(c)) {
      if (!line.empty() && line.back() != ' ') line += ' ';
    } else {
      line += c;
    }
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  if (line.empty()) return "";
  if (line.size() > kShownBytes) line = "…" + line.substr(line.size() - kShownBytes);
  return "; it said: " + line;
}

// An abnormal end is put down to the memory limit when the program's peak resident memory
// reached half of it (the rest of the address space goes to code, stacks and the allocator's
// reserve) or when its own words name an allocation failure.
bool ran_out_of_memory(const Ended& e, const ExecLimits& limits) {
  if (limits.memory_mb == 0) return false;
  if (static_cast<std::size_t>(e.max_rss_kb) >= limits.memory_mb * 1024 / 2) return true;
  for (const char* sign : {"bad_alloc", "out of memory", "Out of memory", "Cannot allocate memory"})
    if (e.err.find(sign) != std::string::npos || e.out.find(sign) != std::string::npos) return true;
  return false;
}

[[noreturn]] void throw_failure(const Ended& e, const ExecLimits& limits) {
  char text[160];
  using Kind = ExecFailure::Kind;
  if (e.timed_out) {
    std::snprintf(text, sizeof text, "timed out after %.3g s", limits.seconds);
    throw ExecFailure(Kind::timed_out, text + said(e));
  }
  std::string how;
  if (WIFSIGNALED(e.status)) {
    int sig = WTERMSIG(e.status);
    std::snprintf(text, sizeof text, "crashed (signal %d, %s)", sig, strsignal(sig));
  } else {
    std::snprintf(text, sizeof text, "exit status %d", WEXITSTATUS(e.status));
  }
  if (ran_out_of_memory(e, limits))
    throw ExecFailure(Kind::out_of_memory, "ran out of memory (limit " +
                                               std::to_string(limits.memory_mb) + " MB, peak " +
                                               std::to_string(e.max_rss_kb / 1024) + " MB): " +
                                               text + said(e));
  throw ExecFailure(WIFSIGNALED(e.status) ? Kind::crashed : Kind::nonzero_exit, text + said(e));
}

// Sets this process up as a child subreaper once, so that the orphans of a killed program are
// ours to reap (bury_group) rather than left to an init that may never reap them.
void become_subreaper() {
  static const bool done = [] {
    ::prctl(PR_SET_CHILD_SUBREAPER, 1);
    return true;
  }();
  (void)done;
}

// The message of a reader's error with the private directory left out: "output.ele:3: …".
std::string without_dir(std::string text, const std::string& dir) {
  const std::string prefix = dir + "/";
  for (std::size_t at; (at = text.find(prefix)) != std::string::npos;) text.erase(at, prefix.size());
  return text;
}

}  // namespace

bool is_exec_spec(std::string_view name) { return name.substr(0, kPrefix.size()) == kPrefix; }

std::vector<std::string> parse_exec_words(std::string_view spec) {
  if (is_exec_spec(spec)) spec.remove_prefix(kPrefix.size());
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  for (std::size_t i = 0; i < spec.size(); ++i) {
    char c = spec[i];
    if (c == '\'' || c == '"') {
      std::size_t close = spec.find(c, i + 1);
      if (close == std::string_view::npos)
        throw std::invalid_argument("exec: unterminated " + std::string(1, c) + " quote in '" +
                                    std::string(spec) + "'");
      word.append(spec.substr(i + 1, close - i - 1));
      in_word = true;
      i = close;
    } else if (is_blank(c)) {
      if (in_word) words.push_back(std::move(word));
      word.clear();
      in_word = false;
    } else {
      word += c;
      in_word = true;
    }
  }
  if (in_word) words.push_back(std::move(word));
  if (words.empty() || words.front().empty())
    throw std::invalid_argument("exec: no program: write --impl 'exec:PROGRAM ARG…'");
  return words;
}

ExecCommand parse_exec_spec(std::string_view spec) {
  ExecCommand command;
  command.argv = parse_exec_words(spec);
  command.program = find_program(command.argv.front());
  return command;
}

double exec_seconds_within(double sandbox_seconds) {
  if (sandbox_seconds <= 0) return 0;
  return sandbox_seconds - std::min(1.0, 0.1 * sandbox_seconds);
}

std::string_view exec_failure_kind_name(ExecFailure::Kind kind) {
  switch (kind) {
    case ExecFailure::Kind::crashed: return "crashed";
    case ExecFailure::Kind::nonzero_exit: return "nonzero-exit";
    case ExecFailure::Kind::timed_out: return "timed-out";
    case ExecFailure::Kind::out_of_memory: return "out-of-memory";
    case ExecFailure::Kind::unreadable_output: return "unreadable-output";
  }
  return "?";
}

Mesh run_exec(const ExecCommand& command, const Input& input, const ExecLimits& limits) {
  become_subreaper();
  TempDir dir;
  const bool pslg = !input.segments.empty() || !input.holes.empty();
  const std::string input_path = dir.path() + (pslg ? "/input.poly" : "/input.node");
  const std::string outbase = dir.path() + "/output";
  try {
    write_input(input_path, input);
  } catch (const InputError& e) {
    throw std::runtime_error(std::string("exec: cannot write the input: ") + e.what());
  }
  // Everything the child needs is made before fork: after it, only async-signal-safe calls.
  std::vector<std::string> words = command.argv;
  words.push_back(input_path);
  words.push_back(outbase);
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  Fd out_read, out_write, err_read, err_write, error_read, error_write;
  make_pipe(out_read, out_write);
  make_pipe(err_read, err_write);
  make_pipe(error_read, error_write);
  const pid_t parent = ::getpid();
  std::fflush(stdout);
  std::fflush(stderr);
  const double started = now_seconds();
  pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("exec: fork: ") + std::strerror(errno));
  if (pid == 0)
    exec_child(command.program.c_str(), argv.data(), out_write.get(), err_write.get(),
               error_write.get(), parent, limits);
  // Both sides set the group, so that it exists before either side relies on it.
  ::setpgid(pid, pid);
  out_write.reset();
  err_write.reset();
  error_write.reset();
  int child_errno = 0;
  ssize_t n;
  while ((n = ::read(error_read.get(), &child_errno, sizeof child_errno)) < 0 && errno == EINTR) {
  }
  if (n == static_cast<ssize_t>(sizeof child_errno)) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    throw ExecFailure(ExecFailure::Kind::nonzero_exit,
                      "exit status 127: cannot run " + command.program + ": " +
                          std::strerror(child_errno));
  }
  Ended ended = wait_for(pid, out_read.get(), err_read.get(), limits, started);
  // Messages name the files as "input.node", "output.ele": the same failure reads the same on
  // every run (a finding's file is named by its text's hash).
  ended.out = without_dir(std::move(ended.out), dir.path());
  ended.err = without_dir(std::move(ended.err), dir.path());
  if (ended.timed_out || !WIFEXITED(ended.status) || WEXITSTATUS(ended.status) != 0)
    throw_failure(ended, limits);
  try {
    return read_mesh(outbase);
  } catch (const std::exception& e) {
    throw ExecFailure(ExecFailure::Kind::unreadable_output,
                      "unreadable output: " + without_dir(e.what(), dir.path()) + said(ended));
  }
}

Implementation exec_implementation(std::string_view spec, ExecLimits limits,
                                   const std::string& expect) {
  ImplKind kind;
  if (expect == "dt") kind = ImplKind::dt;
  else if (expect == "cdt") kind = ImplKind::cdt;
  else if (expect == "conforming" || expect == "quality") kind = ImplKind::refine;
  else
    throw std::invalid_argument("exec: a program's meshes claim dt, cdt, conforming or quality, "
                                "not '" + expect + "'");
  ExecCommand command = parse_exec_spec(spec);
  std::string name(spec);
  if (!is_exec_spec(name)) name = std::string(kPrefix) + name;
  Implementation impl{name, kind, "external program: " + command.program + " ARG… INPUT OUTBASE",
                      [command, limits](const Input& in, const Options&) {
                        return run_exec(command, in, limits);
                      },
                      expect};
  impl.batch = false;
  return impl;
}

}  // namespace circumspect
