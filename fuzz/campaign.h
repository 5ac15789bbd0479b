#pragma once
// The campaign (`circumspect run`): every chosen implementation on the corpus and on every input
// family at a ladder of sizes, each case in a child process with a time and a memory limit,
// every mesh certified by the exact checkers and cross-checked against a reference (CGAL for
// Delaunay triangulations: with every mesh compared to the same reference, the implementations
// are compared with each other too). The first failure of each kind is shrunk and saved.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/options.h"
#include "core/types.h"
#include "fuzz/generators.h"
#include "fuzz/decode.h"
#include "fuzz/sandbox.h"
#include "properties/check.h"
#include "registry/registry.h"

namespace circumspect::fuzz {

// One implementation's answer on one input, as the checkers see it.
struct Verdict {
  enum class Kind { pass, violation, threw, crashed, timed_out, out_of_memory };
  Kind kind = Kind::pass;
  std::string property;  // violation: the first violated property ("same-subdivision" for the
                         // cross-check); empty otherwise
  std::string detail;    // one line: the first violation, the exception, the signal …
  std::vector<properties::Violation> violations;  // violation: the first few, for the picture
  std::string note;      // a pass whose cross-check could not run says why (the reference threw)
  bool has_mesh = false;  // the mesh came back (evaluate with keep_mesh)
  Mesh mesh;
  double seconds = 0;

  bool failed() const { return kind != Kind::pass; }
  // What the shrinker must preserve: the same kind, and for a violation the same property.
  bool same_failure(const Verdict& other) const;
};
std::string_view verdict_kind_name(Verdict::Kind kind);  // "pass", "violation", "threw" …

// An implementation under test, with what its meshes are certified against.
struct Subject {
  const Implementation* impl = nullptr;
  properties::Expect expect;
  const Implementation* reference = nullptr;  // cross-checked against; may be null
  Options options;                            // kernel, refinement bounds
};
// std::invalid_argument (with a clear message) for an unknown name.
Subject make_subject(const std::string& name, Kernel kernel);
// For an implementation that is not in the registry (a test's, an external program's); it must
// outlive the subject.
Subject make_subject(const Implementation& impl, Kernel kernel);

// Triangulates, checks and cross-checks `input` in a child process.
Verdict evaluate(const Subject& subject, const Input& input, const Limits& limits,
                 bool keep_mesh = false);

// A case of the campaign: where its input came from.
struct CaseOrigin {
  std::string row;     // the matrix row: a family name, or "corpus"
  std::string label;   // "uniform n=64 seed=3" or the corpus file's path
  std::string family;  // generator family, empty for corpus files
  std::size_t n = 0;
  uint64_t seed = 0;
};

// Whether the campaign runs a family for a subject whose meshes claim `expect`
// (Implementation::expect): the point families for every subject, the PSLG families only for
// those that read segments ("cdt", "quality"; a "dt" subject ignores them, so they would tell
// nothing new).
bool family_applies(const Family& family, std::string_view expect);


// Every input of the corpus: the readable files (.node, .poly, .off, .json; a .node beside an
// .ele of the same base is a mesh and is skipped) and the binary libFuzzer units of the targets:
// in a directory fuzz_cdt* decoded as PSLGs (decode_pslg, at most kCdtTargetMaxPoints points and
// kCdtTargetMaxSegments segments), elsewhere as point sets (decode_points, at most 64 points).
// corpus/fuzz_io holds reader inputs, not point sets, and is skipped. Sorted by path;
// unreadable files are reported through `warn`.
std::vector<std::pair<CaseOrigin, Input>> corpus_inputs(
    const std::vector<std::filesystem::path>& roots,
    const std::function<void(const std::string&)>& warn);

// A libFuzzer unit (or any file a point target accepts) as a readable .node text with a '#'
// header naming its origin; decode_points of the text gives the same points bit for bit.
std::string readable_unit(const std::vector<uint8_t>& bytes, const std::string& origin,
                          std::size_t max_points = 64);
// The same for a unit of the constrained targets: a .poly text (decode_pslg, as the campaign
// reads fuzz_cdt* units); decode_pslg of the text gives the same PSLG bit for bit.
std::string readable_pslg_unit(const std::vector<uint8_t>& bytes, const std::string& origin,
                               std::size_t max_points = kCdtTargetMaxPoints,
                               std::size_t max_segments = kCdtTargetMaxSegments);

struct Progress {
  std::size_t done = 0, total = 0, failures = 0, findings = 0;
  double elapsed = 0;
  std::string doing;  // what runs now ("shrinking dnc delaunay (64 points)" …)
};

struct CampaignOptions {
  std::vector<std::string> impls;  // names; empty = every one of ours (kinds dt, cdt, refine)
  std::vector<Implementation> extra;  // subjects not in the registry, after those named
  Kernel kernel = Kernel::robust;
  std::vector<std::filesystem::path> corpus;  // directories or files; empty = none
  std::vector<std::string> families;          // empty = every family (PSLG families only for
                                              // subjects that read segments: family_applies)
  std::vector<std::size_t> sizes;             // empty = the default ladder (3 … 10^5; PSLG
                                              // families up to 10^4)
  double seconds = 150;                       // the whole run, shrinking included
  Limits limits;                              // per case
  unsigned jobs = 0;                          // children at once; 0 = hardware threads
  unsigned shard = 0, shards = 1;             // run only cases with index % shards == shard
  bool shrink = true;
  double shrink_seconds = 15;                 // per finding, at most
  std::filesystem::path save_dir;             // findings saved here; empty = not saved
  std::function<void(const Progress&)> progress;  // may be empty
};

struct Cell {
  std::string impl, row;
  std::size_t passed = 0, failed = 0, not_run = 0;
  double seconds = 0;  // summed child time
};

// A failing case.
struct Failure {
  std::string impl;
  CaseOrigin origin;
  std::size_t points = 0;
  Verdict verdict;
};

// The first failure of each (implementation, kind, property), shrunk.
struct Finding {
  Failure failure;           // the original case
  Input input;               // shrunk (the original when shrinking was off or did not help)
  Verdict verdict;           // on the shrunk input, with its mesh when one came back
  std::size_t shrink_tests = 0;
  double shrink_seconds = 0;
  std::filesystem::path saved;  // empty when not saved
  std::string node_text;     // the shrunk input as the saved file's text (header included)
  std::string snippet;       // a Catch2 test case reproducing it
  std::string hunted;        // when the original would not shrink to a few points: the smaller
                             // instance of the same failure that was found and shrunk instead
};

struct CampaignResult {
  std::vector<std::string> impls, rows;
  Kernel kernel = Kernel::robust;
  std::vector<Cell> cells;   // impls × rows, row-major by row
  std::vector<Failure> failures;
  std::vector<Finding> findings;
  std::size_t cases_run = 0, cases_not_run = 0;
  double seconds = 0;
  unsigned jobs = 1, shard = 0, shards = 1;
  std::vector<std::string> warnings;

  const Cell& cell(const std::string& impl, const std::string& row) const;
  bool clean() const { return failures.empty(); }
  // 0 clean; 1 a property or cross-check failed; 3 an implementation crashed, hung, threw or
  // ran out of memory (CLI.md's statuses; 3 wins when both kinds were found).
  int exit_status() const;
};

// std::invalid_argument for an unknown implementation or family, or a bad shard.
CampaignResult run_campaign(const CampaignOptions& options);

// A failing input as the file that hands it back: every header line as a '#' comment (a line
// break inside one becomes a space: CGAL's and Qhull's messages span lines, and a line without
// '#' would not read back), then the points as a .node, or the PSLG as a .poly when it has
// segments or holes; input_file_extension says which.
std::string input_file_text(const std::vector<std::string>& header, const Input& input);
std::string_view input_file_extension(const Input& input);

// A 64-bit hash of a file's text (FNV-1a): findings and readable units are named by their
// content, so saving the same one twice names the same file.
uint64_t content_hash(std::string_view text);

// Saves text as DIR/NAME atomically: written to a temporary file in DIR, then linked to its
// name, which never replaces an existing file (an existing file with the same name is the same
// finding, named by its content's hash). Returns the path; throws std::runtime_error on failure.
std::filesystem::path save_atomically(const std::filesystem::path& dir, const std::string& name,
                                      const std::string& text);

}  // namespace circumspect::fuzz
