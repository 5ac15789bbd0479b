// registry/exec: external programs as implementations. The programs are in exec_programs/ (built
// or copied into CIRCUMSPECT_EXEC_PROGRAMS_DIR): one that behaves and one of each way to fail.
#include <catch2/catch.hpp>

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "core/io.h"
#include "fuzz/generators.h"
#include "properties/check.h"
#include "registry/exec.h"

using namespace circumspect;
namespace fs = std::filesystem;

namespace {

const std::string kPrograms = CIRCUMSPECT_EXEC_PROGRAMS_DIR;

std::string program(const std::string& name) { return kPrograms + "/" + name; }

Input some_points() { return fuzz::find_family("uniform")->generate(30, 7); }

fs::path scratch(const std::string& name) {
  fs::path dir = fs::temp_directory_path() /
                 ("circumspect-exec-test-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string first_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

// Runs the spec on `input`; returns the failure it must end in.
ExecFailure failure_of(const std::string& spec, const Input& input, ExecLimits limits = {}) {
  try {
    run_exec(parse_exec_spec(spec), input, limits);
  } catch (const ExecFailure& e) {
    return e;
  }
  FAIL("exec:" << spec << " ended well");
  throw std::logic_error("unreachable");
}

// A process that is gone: no such pid (the run reaped it), not merely a zombie.
bool gone(pid_t pid) { return ::kill(pid, 0) != 0 && errno == ESRCH; }

}  // namespace

TEST_CASE("exec specs split into words with quotes and no shell", "[exec]") {
  using Words = std::vector<std::string>;
  CHECK(parse_exec_words("exec:prog a b") == Words{"prog", "a", "b"});
  CHECK(parse_exec_words("  prog\ta \n b  ") == Words{"prog", "a", "b"});
  CHECK(parse_exec_words("exec:prog 'two words' \"it's\" '' x'y z'w") ==
        Words{"prog", "two words", "it's", "", "xy zw"});
  CHECK(parse_exec_words("exec:prog '$HOME;*' \"a|b\"") == Words{"prog", "$HOME;*", "a|b"});
  CHECK(parse_exec_words("exec:prog a\\ b") == Words{"prog", "a\\", "b"});  // no escapes
  CHECK_THROWS_WITH(parse_exec_words("exec:prog 'open"),
                    Catch::Contains("unterminated ' quote"));
  CHECK_THROWS_WITH(parse_exec_words("exec:prog \"open"),
                    Catch::Contains("unterminated \" quote"));
  CHECK_THROWS_WITH(parse_exec_words("exec:"), Catch::Contains("no program"));
  CHECK_THROWS_WITH(parse_exec_words("exec:   "), Catch::Contains("no program"));
  CHECK_THROWS_WITH(parse_exec_words("exec:'' arg"), Catch::Contains("no program"));
}

TEST_CASE("exec finds its program as execvp would, or says it cannot", "[exec]") {
  ExecCommand sh = parse_exec_spec("exec:sh -c true");
  CHECK(sh.argv == std::vector<std::string>{"sh", "-c", "true"});
  CHECK(sh.program.find('/') != std::string::npos);
  CHECK(::access(sh.program.c_str(), X_OK) == 0);
  CHECK(parse_exec_spec(program("segv.sh")).program == program("segv.sh"));
  CHECK_THROWS_WITH(parse_exec_spec("exec:circumspect-no-such-program"),
                    Catch::Contains("no program 'circumspect-no-such-program' on PATH"));
  CHECK_THROWS_WITH(parse_exec_spec("exec:" + kPrograms + "/no-such-file"),
                    Catch::Contains("is not an executable file"));
  CHECK_THROWS_WITH(parse_exec_spec("exec:" + kPrograms), Catch::Contains("is not an executable"));
  CHECK(is_exec_spec("exec:x"));
  CHECK_FALSE(is_exec_spec("dnc"));
  CHECK_FALSE(is_exec_spec("exec"));
}

TEST_CASE("the exec's time limit is a little below the sandbox's", "[exec]") {
  CHECK(exec_seconds_within(20) == 19);
  CHECK(exec_seconds_within(2) == Approx(1.8));
  CHECK(exec_seconds_within(0) == 0);
  CHECK(exec_seconds_within(0.5) < 0.5);
}

TEST_CASE("a program that behaves gives its mesh, certified like ours", "[exec]") {
  Input input = some_points();
  Mesh mesh = run_exec(parse_exec_spec(program("exec_good")), input, {10, 1024});
  CHECK(mesh.vertices.size() == input.points.size());
  CHECK(properties::check(input, mesh, {}).ok());
  // Arguments reach it as written, with no shell between: args.sh checks them, then runs good.
  Mesh again = run_exec(
      parse_exec_spec(program("args.sh") + " 'two words' '$HOME;*,x' " + program("exec_good")),
      input, {10, 1024});
  CHECK(again.triangles == mesh.triangles);
  // A wrong mesh from a program that ends well is no ExecFailure: the checkers flag it.
  Mesh wrong = run_exec(parse_exec_spec(program("exec_good") + " --clockwise"), input, {});
  CHECK_FALSE(properties::check(input, wrong, {}).ok());
}

TEST_CASE("exec hands a PSLG over as .poly and a point set as .node, stdin empty, in a private "
          "directory that is removed",
          "[exec]") {
  fs::path dir = scratch("inputs");
  // sh -c SCRIPT INPUT OUTBASE: the script sees INPUT as $0 and OUTBASE as $1.
  const std::string record = (dir / "seen").string();
  const std::string spec = "exec:sh -c 'echo \"$0\" >" + record +
                           "; if read line; then exit 5; fi; exit 7'";
  Input points = some_points();
  ExecFailure e = failure_of(spec, points);
  CHECK(e.kind() == ExecFailure::Kind::nonzero_exit);
  CHECK(std::string(e.what()) == "exit status 7");  // not 5: stdin is at its end at once
  fs::path seen = first_line(record);
  CHECK(seen.filename() == "input.node");
  CHECK_FALSE(fs::exists(seen.parent_path()));

  Input pslg = fuzz::find_family("pslg-polygon-holes")->generate(20, 1);
  REQUIRE(!pslg.segments.empty());
  failure_of(spec, pslg);
  seen = first_line(record);
  CHECK(seen.filename() == "input.poly");
  CHECK_FALSE(fs::exists(seen.parent_path()));
  fs::remove_all(dir);
}

TEST_CASE("each way an external program can fail is its own ExecFailure", "[exec]") {
  const Input input = some_points();
  using Kind = ExecFailure::Kind;

  ExecFailure segv = failure_of(program("segv.sh"), input, {10, 1024});
  CHECK(segv.kind() == Kind::crashed);
  CHECK_THAT(segv.what(), Catch::StartsWith("crashed (signal 11"));
  CHECK_THAT(segv.what(), Catch::Contains("segv: about to crash on"));  // its stderr

  ExecFailure exit7 = failure_of(program("exit7.sh"), input, {10, 1024});
  CHECK(exit7.kind() == Kind::nonzero_exit);
  CHECK_THAT(exit7.what(), Catch::StartsWith("exit status 7; it said: exit7: cannot triangulate"));

  ExecFailure oom = failure_of(program("exec_alloc"), input, {30, 256});
  CHECK(oom.kind() == Kind::out_of_memory);
  CHECK_THAT(oom.what(), Catch::StartsWith("ran out of memory (limit 256 MB"));

  ExecFailure garbage = failure_of(program("garbage.sh"), input, {10, 1024});
  CHECK(garbage.kind() == Kind::unreadable_output);
  CHECK_THAT(garbage.what(), Catch::StartsWith("unreadable output: output.ele:1:"));

  ExecFailure silent = failure_of(program("silent.sh"), input, {10, 1024});
  CHECK(silent.kind() == Kind::unreadable_output);
  CHECK_THAT(silent.what(), Catch::StartsWith("unreadable output: output.node"));

  CHECK(exec_failure_kind_name(Kind::nonzero_exit) == "nonzero-exit");
}

TEST_CASE("a program past its time limit is killed with every process it started", "[exec]") {
  fs::path dir = scratch("hang");
  const fs::path pidfile = dir / "grandchild";
  ExecFailure hang = failure_of(program("hang.sh") + " " + pidfile.string(), some_points(), {3, 0});
  CHECK(hang.kind() == ExecFailure::Kind::timed_out);
  CHECK_THAT(hang.what(), Catch::StartsWith("timed out after 3 s"));
  // hang.sh wrote both files before its time ran out (it does nothing else first, and 3 s
  // are long for that; if it had not, the pid file would be missing and this fails loudly).
  REQUIRE(fs::exists(pidfile));
  const pid_t grandchild = std::stoi(first_line(pidfile));
  REQUIRE(grandchild > 0);
  CHECK(gone(grandchild));
  CHECK_FALSE(fs::exists(fs::path(first_line(dir / "grandchild.input")).parent_path()));
  fs::remove_all(dir);
}

TEST_CASE("an exec implementation is named by its spec, claims what it is told, runs alone",
          "[exec]") {
  Implementation dt = exec_implementation("exec:" + program("exec_good"), {10, 1024});
  CHECK(dt.name == "exec:" + program("exec_good"));
  CHECK(dt.kind == ImplKind::dt);
  CHECK(dt.expect == "dt");
  CHECK_FALSE(dt.batch);
  const Input input = some_points();
  CHECK(properties::check(input, dt.triangulate(input, {}), {}).ok());
  CHECK(exec_implementation(program("exec_good"), {}, "cdt").kind == ImplKind::cdt);
  CHECK(exec_implementation(program("exec_good"), {}, "quality").kind == ImplKind::refine);
  CHECK(exec_implementation(program("exec_good"), {}).name == "exec:" + program("exec_good"));
  CHECK_THROWS_AS(exec_implementation(program("exec_good"), {}, "delaunay"), std::invalid_argument);
  CHECK_THROWS_AS(exec_implementation("exec:'unterminated", {}), std::invalid_argument);
}
