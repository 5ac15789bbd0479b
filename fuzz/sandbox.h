#pragma once
// Runs a piece of work in a child process with a time and a memory limit, so that an
// implementation that crashes, hangs or exhausts memory is a finding of the campaign, not its end.
//
// The child is a fork() of the caller (no exec): it runs the work, writes the string the work
// returns to a pipe and leaves with _exit. The caller must be single-threaded when it forks
// (the campaign is), so the child inherits no lock held by another thread.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace circumspect::fuzz {

struct Limits {
  double seconds = 20;            // wall time per child; 0 = none
  std::size_t memory_mb = 4096;   // address space per child (RLIMIT_AS); 0 = none
};

struct ChildResult {
  enum class Status {
    completed,      // the work returned; `payload` is what it returned
    threw,          // the work threw; `payload` is the exception's what()
    out_of_memory,  // std::bad_alloc in the child (its memory limit was reached)
    crashed,        // killed by a signal (`signal`) or left with a non-zero status (`exit_code`)
    timed_out,      // still running at the time limit; killed
  };
  Status status = Status::crashed;
  std::string payload;
  int signal = 0;
  int exit_code = 0;
  double seconds = 0;  // wall time from start to reaping
  // One line: "crashed (signal 11, Segmentation fault)", "timed out after 20 s" …
  std::string describe() const;
};

using Work = std::function<std::string()>;

// Runs `work` in a child and waits for it.
ChildResult run_in_child(const Work& work, const Limits& limits);

// Up to `jobs` children at once. submit() blocks while every slot is busy (collecting finished
// children into an internal queue); next() returns one finished child's tag and result, or false
// when nothing is running or queued.
class ChildPool {
 public:
  ChildPool(unsigned jobs, Limits limits);
  ~ChildPool();  // kills and reaps every child still running
  ChildPool(const ChildPool&) = delete;
  ChildPool& operator=(const ChildPool&) = delete;

  void submit(std::size_t tag, const Work& work);
  // With block = false, only a child already collected is returned (false when there is none).
  bool next(std::size_t& tag, ChildResult& result, bool block = true);
  std::size_t running() const { return running_.size(); }

 private:
  struct Running {
    std::size_t tag;
    int pid;
    int fd;             // read end of the child's pipe
    double started;     // steady-clock seconds
    std::string bytes;  // read so far
    bool eof = false;
  };
  void collect(bool block);  // reaps finished (or overdue) children into done_
  unsigned jobs_;
  Limits limits_;
  std::vector<Running> running_;
  std::vector<std::pair<std::size_t, ChildResult>> done_;
};

}  // namespace circumspect::fuzz
