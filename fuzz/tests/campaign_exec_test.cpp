// The campaign with external programs (registry/exec.h) as subjects: each way a program can
// fail is the verdict of that kind, a finding with its input saved, never the campaign's end.
// The programs are registry/tests/exec_programs/, built into CIRCUMSPECT_EXEC_PROGRAMS_DIR.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "core/io.h"
#include "fuzz/campaign.h"
#include "registry/exec.h"

using namespace circumspect;
using namespace circumspect::fuzz;
namespace fs = std::filesystem;

namespace {

std::string program(const std::string& name) {
  return std::string(CIRCUMSPECT_EXEC_PROGRAMS_DIR) + "/" + name;
}

// As `circumspect run` makes it: the exec's own limit a little below the sandbox's.
Implementation external(const std::string& command, const Limits& limits) {
  return exec_implementation(
      "exec:" + command, ExecLimits{exec_seconds_within(limits.seconds), limits.memory_mb});
}

}  // namespace

TEST_CASE("campaign: an external program's every end is a verdict of its kind", "[campaign]") {
  const Input input = find_family("uniform")->generate(12, 3);
  Limits limits;
  limits.seconds = 10;
  limits.memory_mb = 512;
  auto verdict = [&](const std::string& command, const Limits& l) {
    Implementation impl = external(command, l);
    return evaluate(make_subject(impl, Kernel::robust), input, l);
  };

  Verdict good = verdict(program("exec_good"), limits);
  CHECK(good.kind == Verdict::Kind::pass);
  Verdict wrong = verdict(program("exec_good") + " --clockwise", limits);
  CHECK(wrong.kind == Verdict::Kind::violation);
  CHECK(wrong.property == "valid");

  Verdict segv = verdict(program("segv.sh"), limits);
  CHECK(segv.kind == Verdict::Kind::crashed);
  CHECK_THAT(segv.detail, Catch::StartsWith("crashed (signal 11"));
  Verdict exit7 = verdict(program("exit7.sh"), limits);
  CHECK(exit7.kind == Verdict::Kind::crashed);
  CHECK_THAT(exit7.detail, Catch::StartsWith("exit status 7"));
  Verdict garbage = verdict(program("garbage.sh"), limits);
  CHECK(garbage.kind == Verdict::Kind::threw);
  CHECK_THAT(garbage.detail, Catch::StartsWith("unreadable output: output.ele:1:"));
  Limits small = limits;
  small.memory_mb = 256;
  Verdict oom = verdict(program("exec_alloc"), small);
  CHECK(oom.kind == Verdict::Kind::out_of_memory);
  CHECK_THAT(oom.detail, Catch::StartsWith("ran out of memory (limit 256 MB"));

  // The exec's limit (1.8 s) ends the program before the sandbox's (2 s) ends the child.
  Limits quick = limits;
  quick.seconds = 2;
  fs::path pidfile = fs::temp_directory_path() /
                     ("circumspect-campaign-exec-" + std::to_string(::getpid()) + ".pid");
  Verdict hang = verdict(program("hang.sh") + " " + pidfile.string(), quick);
  CHECK(hang.kind == Verdict::Kind::timed_out);
  CHECK_THAT(hang.detail, Catch::StartsWith("timed out after 1.8 s"));
  fs::remove(pidfile);
  fs::remove(pidfile.string() + ".input");
}

TEST_CASE("campaign: a crashing external program is a finding, shrunk and saved", "[campaign]") {
  fs::path dir = fs::temp_directory_path() /
                 ("circumspect-campaign-exec-" + std::to_string(::getpid()) + "-found");
  fs::remove_all(dir);
  CampaignOptions o;
  o.families = {"uniform", "grid"};
  o.sizes = {4, 8};
  o.seconds = 60;
  o.limits.seconds = 10;
  o.save_dir = dir;
  o.extra = {external(program("exit7.sh"), o.limits), external(program("exec_good"), o.limits)};
  CampaignResult r = run_campaign(o);
  CHECK(r.exit_status() == 3);
  CHECK(r.cases_run == 2 * 2 * 2 * 4);  // 2 subjects, 2 families, 2 sizes, 4 seeds
  CHECK(r.cell(o.extra[0].name, "uniform").failed == 8);
  CHECK(r.cell(o.extra[1].name, "uniform").passed == 8);
  CHECK(r.cell(o.extra[1].name, "grid").passed == 8);
  REQUIRE(r.findings.size() == 1);
  const Finding& f = r.findings[0];
  CHECK(f.verdict.kind == Verdict::Kind::crashed);
  CHECK_THAT(f.verdict.detail, Catch::StartsWith("exit status 7"));
  CHECK(f.input.points.size() < 4);  // it fails on anything
  REQUIRE(!f.saved.empty());
  CHECK(f.saved.filename().string().rfind("exec-", 0) == 0);
  CHECK(read_input(f.saved).points == f.input.points);
  // Its regression test makes the program from its spec, as the registry does not know it.
  CHECK_THAT(f.snippet, Catch::Contains("#include \"registry/exec.h\""));
  CHECK_THAT(f.snippet,
             Catch::Contains("circumspect::exec_implementation(\"" + o.extra[0].name + "\", {})"));
  fs::remove_all(dir);
}
