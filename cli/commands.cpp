#include "cli/commands.h"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/io.h"
#include "fuzz/generators.h"
#include "properties/check.h"
#include "registry/exec.h"
#include "registry/registry.h"

namespace circumspect::cli {

int run_impls() {
  for (const auto& impl : implementations())
    std::cout << impl.name << '\t' << kind_name(impl.kind) << '\t' << impl.description << '\n';
  return ok;
}

int run_triangulate(const TriangulateArgs& args) {
  const Implementation* impl = find_implementation(args.impl);
  // An external program run once, as a user would run it: no time or memory limit of ours.
  std::optional<Implementation> external;
  if (is_exec_spec(args.impl)) {
    try {
      impl = &external.emplace(exec_implementation(args.impl, ExecLimits{}));
    } catch (const std::invalid_argument& e) {
      std::cerr << "circumspect: " << e.what() << '\n';
      return usage;
    }
  }
  if (!impl) {
    std::cerr << "circumspect: no implementation named '" << args.impl
              << "' (see `circumspect impls`)\n";
    return usage;
  }
  // The mesh goes to OUTBASE.node/.ele/.poly: never over a .poly input (`triangulate x.poly x`
  // would replace the PSLG by the mesh's segments; refusing it also keeps the x.node that a
  // vertex-less x.poly reads, which Steiner points would extend). OUTBASE.node over an input
  // .node is allowed, as it always was: without segments there are no Steiner points and the
  // mesh's vertices are the input points in input order, so `triangulate x.node x` only adds
  // x.ele beside it.
  // write_mesh strips a .node/.ele/.poly from OUTBASE, so compare what it will write.
  std::filesystem::path base = args.outbase;
  if (base.extension() == ".node" || base.extension() == ".ele" || base.extension() == ".poly")
    base.replace_extension();
  for (const char* ext : {".ele", ".poly"}) {
    const std::filesystem::path target = base.string() + ext;
    std::error_code ec;
    if (std::filesystem::equivalent(args.input, target, ec)) {
      std::cerr << "circumspect: writing " << target.string() << " would replace the input "
                << args.input << "; choose another OUTBASE\n";
      return usage;
    }
  }
  Input input;
  try {
    input = read_input(args.input);
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return usage;
  }
  Options options = args.options;
  options.allow_steiner = !args.no_steiner;
  options.warn = [](const std::string& what) { std::cerr << "warning: " << what << '\n'; };
  Mesh mesh;
  try {
    mesh = impl->triangulate(input, options);
  } catch (const InputError& e) {
    // The input is valid but asks for what the options forbid (a crossing with --no-steiner).
    std::cerr << args.input << ": " << e.reason() << '\n';
    return usage;
  } catch (const std::exception& e) {
    std::cerr << "circumspect: " << impl->name << " failed on " << args.input << ": " << e.what()
              << '\n';
    return impl_failed;
  }
  try {
    write_mesh(args.outbase, mesh);
  } catch (const std::exception& e) {
    std::cerr << "circumspect: " << e.what() << '\n';
    return usage;
  }
  return ok;
}

namespace {

// Violation lists are 0-based (Mesh indices); the user's files number from `index_base`, which
// the reasons already use (Expect::index_base), so the lists are shown in it too.
std::vector<uint64_t> numbered(const std::vector<uint32_t>& ids, unsigned index_base) {
  std::vector<uint64_t> out(ids.begin(), ids.end());
  for (uint64_t& id : out) id += index_base;
  return out;
}

void print_json(const properties::Report& report, unsigned index_base) {
  nlohmann::json violations = nlohmann::json::array();
  for (const auto& v : report.violations)
    violations.push_back({{"property", v.property},
                          {"triangles", numbered(v.triangles, index_base)},
                          {"vertices", numbered(v.vertices, index_base)},
                          {"reason", v.reason}});
  nlohmann::json doc = {{"ok", report.ok()},
                        {"index_base", index_base},
                        {"checked", report.checked},
                        {"notes", report.notes},
                        {"violations", violations}};
  std::cout << doc.dump(2) << '\n';
}

}  // namespace

int run_check(const CheckArgs& args) {
  Input input;
  Mesh mesh;
  unsigned index_base = 0;  // the mesh .node's: every index printed is in the user's numbering
  try {
    input = read_input(args.input);
    mesh = read_mesh(args.meshbase, &index_base);
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return usage;
  }
  properties::Expect expect;
  expect.kind = properties::parse_expectation(args.expect);
  expect.min_angle_deg = args.min_angle_deg;
  expect.max_area = args.max_area;
  expect.keep_convex_hull = args.keep_convex_hull;
  expect.index_base = index_base;
  properties::Report report = properties::check(input, mesh, expect);
  // How a verdict was reached (a tolerance applied at Steiner points): stderr, so that stdout
  // stays one line per violation and the verdict last (CLI.md).
  for (const auto& note : report.notes) std::cerr << "note: " << note << '\n';
  if (args.json) {
    print_json(report, index_base);
  } else {
    for (const auto& v : report.violations)
      std::cout << properties::describe(v, index_base) << '\n';
    if (report.ok())
      std::cout << "OK\n";
    else
      std::cout << "FAIL " << report.violations.size() << " violations\n";
  }
  return report.ok() ? ok : finding;
}

}  // namespace circumspect::cli

namespace circumspect::cli {

int run_gen(const GenArgs& args) {
  if (args.list) {
    for (const auto& f : fuzz::families()) std::cout << f.name << '\t' << f.description << '\n';
    return ok;
  }
  const fuzz::Family* family = fuzz::find_family(args.family);
  if (!family) {
    std::cerr << "circumspect: no family named '" << args.family
              << "' (see `circumspect gen --list`)\n";
    return usage;
  }
  if (args.output.empty()) {
    std::cerr << "circumspect: gen needs -o FILE (.node or .poly)\n";
    return usage;
  }
  try {
    write_input(args.output, family->generate(args.n, args.seed));
  } catch (const std::exception& e) {
    std::cerr << "circumspect: " << e.what() << '\n';
    return usage;
  }
  return ok;
}

}  // namespace circumspect::cli

// The campaign and its companions: run, shrink, render, corpus.
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "core/svg.h"
#include "fuzz/campaign.h"
#include "fuzz/report.h"
#include "fuzz/shrink.h"

#ifndef CIRCUMSPECT_CORPUS_DIR
#define CIRCUMSPECT_CORPUS_DIR ""
#endif

namespace circumspect::cli {

namespace {

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot write");
}

// Progress on stderr: a self-overwriting line on a terminal, a line every 15 s otherwise (CI
// logs), never more than ten updates a second.
class ProgressLine {
 public:
  explicit ProgressLine(bool quiet) : quiet_(quiet), tty_(::isatty(2)) {}
  ~ProgressLine() { finish(); }
  void operator()(const fuzz::Progress& p) {
    if (quiet_) return;
    double gap = tty_ ? 0.1 : 15;
    if (p.elapsed - last_ < gap && p.done != p.total) return;
    last_ = p.elapsed;
    char head[160];
    std::snprintf(head, sizeof head, "[%zu/%zu] %5.1f s  %zu failed, %zu findings  ", p.done,
                  p.total, p.elapsed, p.failures, p.findings);
    std::string line = head + p.doing;
    if (tty_) {
      if (line.size() > 110) line.resize(110);
      std::fprintf(stderr, "\r\033[K%s", line.c_str());
      dirty_ = true;
    } else {
      std::fprintf(stderr, "%s\n", line.c_str());
    }
  }
  void finish() {
    if (dirty_) std::fprintf(stderr, "\r\033[K");
    dirty_ = false;
  }

 private:
  bool quiet_, tty_;
  bool dirty_ = false;
  double last_ = -1e9;
};

// "3/8" → shard 2 of 8 (0-based 2); false when malformed.
bool parse_shard(const std::string& text, unsigned& shard, unsigned& shards) {
  unsigned i = 0, n = 0;
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%u%c%u%c", &i, &slash, &n, &extra) != 3 || slash != '/' ||
      n == 0 || i == 0 || i > n)
    return false;
  shard = i - 1;
  shards = n;
  return true;
}

// An --impl list's external program: from the first item that starts with "exec:" to the end
// of the list (its command line may hold commas), so it comes last and there is at most one.
std::pair<std::string, std::string> split_exec(const std::string& list) {
  std::size_t at = list.rfind("exec:", 0) == 0 ? 0 : list.find(",exec:");
  if (at == std::string::npos) return {list, ""};
  return {list.substr(0, at), list.substr(at == 0 ? 0 : at + 1)};
}

}  // namespace

int run_run(const RunArgs& args) {
  fuzz::CampaignOptions o;
  const auto [ours, exec_spec] = split_exec(args.impls);
  if (ours == "all") {
    for (const auto& impl : implementations()) o.impls.push_back(impl.name);
  } else {
    o.impls = split_list(ours);
  }
  if (!args.expect.empty() && exec_spec.empty()) {
    std::cerr << "circumspect: --expect names what an exec: program's meshes claim; there is no "
                 "exec: item in --impl\n";
    return usage;
  }
  if (!exec_spec.empty()) {
    // Its own time limit a little below the sandbox's (exec_seconds_within), its memory limit
    // the case's: each of its runs is one case in a child of its own.
    try {
      o.extra.push_back(exec_implementation(
          exec_spec, ExecLimits{exec_seconds_within(args.case_seconds), args.memory_mb},
          args.expect.empty() ? "dt" : args.expect));
    } catch (const std::invalid_argument& e) {
      std::cerr << "circumspect: " << e.what() << '\n';
      return usage;
    }
  }
  if (args.families != "all") o.families = split_list(args.families);
  for (const std::string& s : split_list(args.sizes)) {
    char* end = nullptr;
    unsigned long long n = std::strtoull(s.c_str(), &end, 10);
    if (!end || *end || n > 100'000'000) {
      std::cerr << "circumspect: --sizes: '" << s << "' is not a size (0 … 10^8)\n";
      return usage;
    }
    o.sizes.push_back(static_cast<std::size_t>(n));
  }
  o.kernel = args.kernel;
  if (!args.no_corpus) {
    if (!args.corpus.empty()) {
      for (const auto& c : args.corpus) o.corpus.emplace_back(c);
    } else if (std::filesystem::is_directory(CIRCUMSPECT_CORPUS_DIR)) {
      o.corpus.emplace_back(CIRCUMSPECT_CORPUS_DIR);
    } else {
      std::cerr << "circumspect: the bundled corpus (" << CIRCUMSPECT_CORPUS_DIR
                << ") is not there; running the families only (--corpus DIR names one)\n";
    }
  }
  o.seconds = args.seconds;
  o.limits.seconds = args.case_seconds;
  o.limits.memory_mb = args.memory_mb;
  o.jobs = args.jobs;
  o.shrink = !args.no_shrink;
  if (!args.shard.empty() && !parse_shard(args.shard, o.shard, o.shards)) {
    std::cerr << "circumspect: --shard wants I/N with 1 ≤ I ≤ N, found '" << args.shard << "'\n";
    return usage;
  }
  // Findings go to the corpus they will be replayed from, unless told otherwise.
  if (!args.no_save) {
    if (!args.save.empty()) o.save_dir = args.save;
    else if (!o.corpus.empty() && std::filesystem::is_directory(o.corpus.front()))
      o.save_dir = o.corpus.front() / "findings";
  }
  for (const auto& c : o.corpus)
    if (!std::filesystem::exists(c)) {
      std::cerr << "circumspect: --corpus " << c.string() << ": no such file or directory\n";
      return usage;
    }
  ProgressLine line(args.quiet);
  o.progress = [&](const fuzz::Progress& p) { line(p); };
  fuzz::CampaignResult result;
  try {
    result = fuzz::run_campaign(o);
  } catch (const std::invalid_argument& e) {
    line.finish();
    std::cerr << "circumspect: " << e.what() << '\n';
    return usage;
  } catch (const std::exception& e) {
    // fork or pipe refused, a corpus folder unreadable …: the campaign cannot go on.
    line.finish();
    std::cerr << "circumspect: run stopped: " << e.what() << '\n';
    return usage;
  }
  line.finish();
  std::cout << fuzz::matrix_text(result);
  try {
    if (!args.json.empty()) write_text(args.json, fuzz::campaign_json(result));
    if (!args.junit.empty()) write_text(args.junit, fuzz::campaign_junit(result));
    if (!args.report.empty()) {
      fuzz::write_html_report(result, args.report);
      std::cout << "report: " << (std::filesystem::path(args.report) / "index.html").string()
                << '\n';
    }
  } catch (const std::exception& e) {
    std::cerr << "circumspect: " << e.what() << '\n';
    return usage;
  }
  return result.exit_status();
}

int run_shrink(const ShrinkArgs& args) {
  Input input;
  fuzz::Subject subject;
  fuzz::Limits limits;
  limits.seconds = args.case_seconds;
  std::optional<Implementation> external;  // outlives the subject
  try {
    input = read_input(args.input);
    if (is_exec_spec(args.impl))
      subject = fuzz::make_subject(
          external.emplace(exec_implementation(
              args.impl, ExecLimits{exec_seconds_within(limits.seconds), limits.memory_mb},
              args.expect.empty() ? "dt" : args.expect)),
          args.kernel);
    else
      subject = fuzz::make_subject(args.impl, args.kernel);
    if (!args.expect.empty()) subject.expect.kind = properties::parse_expectation(args.expect);
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return usage;
  } catch (const std::invalid_argument& e) {
    std::cerr << "circumspect: " << e.what() << '\n';
    return usage;
  }
  fuzz::Verdict original = fuzz::evaluate(subject, input, limits);
  if (!original.failed()) {
    std::cout << args.input << ": " << subject.impl->name
              << " passes every check on it; there is nothing to shrink\n";
    return ok;
  }
  std::cerr << "circumspect: " << args.input << " (" << input.points.size() << " points): "
            << fuzz::verdict_kind_name(original.kind)
            << (original.detail.empty() ? "" : ": " + original.detail) << "\n";
  fuzz::ShrinkOptions so;
  so.max_seconds = args.seconds;
  auto start = std::chrono::steady_clock::now();
  so.progress = [&](const Input& now, std::size_t tests) {
    double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (::isatty(2))
      std::fprintf(stderr, "\r\033[K%5.1f s  %zu tests  %zu points", t, tests, now.points.size());
  };
  fuzz::ShrinkResult shrunk;
  try {
    shrunk = fuzz::shrink(
        input,
        [&](const Input& c) { return fuzz::evaluate(subject, c, limits).same_failure(original); },
        so);
  } catch (const std::invalid_argument&) {
    if (::isatty(2)) std::fprintf(stderr, "\r\033[K");
    std::cerr << "circumspect: " << args.input
              << " failed once but not the same way when run again; it is not shrunk\n";
    shrunk.input = input;
    shrunk.tests = 1;
  }
  if (::isatty(2)) std::fprintf(stderr, "\r\033[K");
  fuzz::Verdict final_verdict = fuzz::evaluate(subject, shrunk.input, limits);
  const fuzz::Verdict& v = final_verdict.same_failure(original) ? final_verdict : original;
  std::string text = fuzz::input_file_text(
      {"circumspect shrink: " + subject.impl->name + " " +
           std::string(fuzz::verdict_kind_name(v.kind)) + (v.detail.empty() ? "" : ": " + v.detail),
       "from " + args.input + " (" + std::to_string(input.points.size()) + " points), shrunk to " +
           std::to_string(shrunk.input.points.size()) + " points in " +
           std::to_string(shrunk.tests) + " tests" + (shrunk.budget_out ? " (budget reached)" : "")},
      shrunk.input);
  try {
    if (!args.output.empty()) write_text(args.output, text);
  } catch (const std::exception& e) {
    std::cerr << "circumspect: " << e.what() << '\n';
    return usage;
  }
  std::cout << text << '\n'
            << fuzz::catch2_snippet(shrunk.input, subject.impl->name,
                                    properties::expectation_name(subject.expect.kind), v.detail,
                                    args.kernel);
  return v.kind == fuzz::Verdict::Kind::violation ? finding : impl_failed;
}

int run_render(const RenderArgs& args) {
  Input input;
  Mesh mesh;
  unsigned index_base = 1;
  bool have_mesh = !args.meshbase.empty();
  try {
    input = read_input(args.input);
    if (have_mesh) mesh = read_mesh(args.meshbase, &index_base);
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return usage;
  }
  std::vector<properties::Violation> violations;
  SvgOptions o;
  o.title = args.input + (have_mesh ? " — " + args.meshbase : "");
  o.index_base = index_base;
  o.layout = args.layout == "rank" ? SvgLayout::rank
             : args.layout == "exact" ? SvgLayout::exact
                                      : SvgLayout::automatic;
  if (have_mesh) {
    properties::Expect expect;
    expect.kind = properties::parse_expectation(args.expect);
    expect.min_angle_deg = args.min_angle_deg;
    expect.max_area = args.max_area;
    expect.index_base = index_base;
    violations = properties::check(input, mesh, expect).violations;
    o.notes.push_back("check --expect " + args.expect + ": " +
                      (violations.empty() ? std::string("OK")
                                          : std::to_string(violations.size()) + " violations"));
  }
  try {
    write_text(args.output, render_svg(input, have_mesh ? &mesh : nullptr,
                                       fuzz::highlights_of(violations), o));
  } catch (const std::exception& e) {
    std::cerr << "circumspect: " << e.what() << '\n';
    return usage;
  }
  std::cout << args.output << ": " << input.points.size() << " points"
            << (have_mesh ? ", " + std::to_string(mesh.triangles.size()) + " triangles, " +
                                std::to_string(violations.size()) + " violations drawn"
                          : std::string())
            << '\n';
  return violations.empty() ? ok : finding;
}

int run_corpus_readable(const CorpusArgs& args) {
  namespace fs = std::filesystem;
  std::vector<fs::path> units;
  for (const auto& u : args.units) {
    if (fs::is_directory(u)) {
      for (const auto& e : fs::directory_iterator(u))
        if (e.is_regular_file()) units.push_back(e.path());
    } else if (fs::is_regular_file(u)) {
      units.emplace_back(u);
    } else {
      std::cerr << u << ": no such file or directory\n";
      return usage;
    }
  }
  std::sort(units.begin(), units.end());
  std::size_t written = 0, kept = 0;
  try {
    for (const fs::path& unit : units) {
      std::string bytes = read_file_text(unit);
      std::string text;
      bool parses = false;
      if (!bytes.empty() && bytes[0] == '#') {
        try {
          if (args.pslg)
            parse_poly_text(bytes, unit.string());
          else
            parse_node_text(bytes, unit.string());
          parses = true;
        } catch (const InputError&) {
          // A '#' unit that is no .node decodes to no points; written as such below.
        }
      }
      if (parses) {
        text = bytes;  // already readable: the unit is its own text
        ++kept;
      } else {
        const std::vector<uint8_t> data(bytes.begin(), bytes.end());
        const std::string origin = "libFuzzer unit " + unit.filename().string();
        text = args.pslg ? fuzz::readable_pslg_unit(data, origin)
                         : fuzz::readable_unit(data, origin, args.max_points);
      }
      // Named by content, so converting a corpus twice gives the same files.
      char name[40];
      std::snprintf(name, sizeof name, "fuzz-%016llx.%s",
                    static_cast<unsigned long long>(fuzz::content_hash(text)),
                    args.pslg ? "poly" : "node");
      fuzz::save_atomically(args.output, name, text);
      ++written;
    }
  } catch (const std::exception& e) {
    std::cerr << "circumspect: " << e.what() << '\n';
    return usage;
  }
  std::cout << written << " readable files in " << args.output << " (" << kept
            << " were already text)\n";
  return ok;
}

}  // namespace circumspect::cli
