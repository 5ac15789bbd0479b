#pragma once
// External triangulators: `--impl 'exec:PROGRAM ARG…'` (CLI.md). The program is run as
// `PROGRAM ARG… INPUTFILE OUTBASE` — argv only, never through a shell — and its mesh is read
// from OUTBASE.node/.ele/.poly, the convention of `circumspect triangulate`. Anything that ends
// otherwise (a signal, a non-zero exit, the time limit, the memory limit, files that do not
// read) is an ExecFailure, which the campaign reports as a finding, never as its own end.
//
// Each run has a private directory (mkdtemp) holding INPUTFILE (.node for a point set, .poly
// for a PSLG) and OUTBASE.*; it is removed on every path out. The program runs in a process
// group of its own with stdin from /dev/null, stdout and stderr captured (their last KiB kept
// for the message), RLIMIT_AS as its memory limit, and PR_SET_PDEATHSIG so that it dies with
// its caller. When it ends or runs out of time the whole group is killed (SIGKILL), and the
// caller, a child subreaper (PR_SET_CHILD_SUBREAPER, set on the first run), reaps every member,
// so no grandchild outlives the run. A descendant that leaves the process group (setsid,
// setpgid) is out of reach.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.h"
#include "registry/registry.h"

namespace circumspect {

// Whether an --impl name is an external program ("exec:…").
bool is_exec_spec(std::string_view name);

// The words of the text after "exec:" (the prefix is optional here): separated by blanks
// (space, tab, newline); '…' and "…" quote blanks and the other quote character, and quoted
// and unquoted parts next to each other join into one word (a'b c' is "ab c"); there are no
// backslash escapes. std::invalid_argument for an unterminated quote or no program.
std::vector<std::string> parse_exec_words(std::string_view spec);

// The program and its arguments, the program found as execvp would (a name without '/' on
// PATH, otherwise the path itself) when the spec is parsed, so that a typo is a usage error
// (std::invalid_argument) before the first case rather than a finding on every case.
struct ExecCommand {
  std::string program;            // the file executed
  std::vector<std::string> argv;  // argv[0] as written, then the ARGs
};
ExecCommand parse_exec_spec(std::string_view spec);

struct ExecLimits {
  double seconds = 0;          // wall time per run; 0 = none
  std::size_t memory_mb = 0;   // RLIMIT_AS of the program; 0 = none
};

// The exec's own time limit inside a sandbox child limited to `sandbox_seconds`: a little
// below it (10%, at most 1 s), so that the exec reports its own time-out — and kills the
// program's whole process group — before the sandbox kills the child that runs it, which
// would leave the program's descendants behind. 0 (no limit) stays 0.
double exec_seconds_within(double sandbox_seconds);

class ExecFailure : public std::runtime_error {
 public:
  enum class Kind { crashed, nonzero_exit, timed_out, out_of_memory, unreadable_output };
  // `what` is the whole one-line message: "crashed (signal 11, Segmentation fault)",
  // "exit status 7", "timed out after 2 s", "ran out of memory (limit 256 MB) …",
  // "unreadable output: output.ele:1: …", each followed by the end of the program's stderr.
  ExecFailure(Kind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};
std::string_view exec_failure_kind_name(ExecFailure::Kind kind);  // "crashed", "nonzero-exit" …

// Runs the command once on `input` and returns the mesh it wrote; ExecFailure when it does not
// end well, std::runtime_error when the run cannot be set up (no temporary directory, fork
// refused).
Mesh run_exec(const ExecCommand& command, const Input& input, const ExecLimits& limits);

// The Implementation behind "exec:PROGRAM ARG…": named by the spec as given, its meshes
// claiming `expect` ("dt", "cdt", "conforming" or "quality"; kind dt, cdt or refine to match),
// one case per sandbox child (Implementation::batch is false: the limits are per case).
// std::invalid_argument for a spec parse_exec_spec rejects or an unknown expectation.
Implementation exec_implementation(std::string_view spec, ExecLimits limits,
                                   const std::string& expect = "dt");

}  // namespace circumspect
