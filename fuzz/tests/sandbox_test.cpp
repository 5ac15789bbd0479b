// The sandbox must tell every way a child can end apart, and never be taken down by it.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzz/sandbox.h"

using namespace circumspect::fuzz;
using Status = ChildResult::Status;

TEST_CASE("sandbox: a completed child returns its payload, large ones whole", "[sandbox]") {
  ChildResult r = run_in_child([] { return std::string("hello"); }, {});
  CHECK(r.status == Status::completed);
  CHECK(r.payload == "hello");
  // Larger than a pipe's buffer: the parent must read while the child writes.
  ChildResult big = run_in_child([] { return std::string(3 << 20, 'x'); }, {});
  REQUIRE(big.status == Status::completed);
  CHECK(big.payload.size() == std::size_t{3} << 20);
}

TEST_CASE("sandbox: exceptions, crashes, exits, hangs and memory are told apart", "[sandbox]") {
  ChildResult threw = run_in_child([]() -> std::string { throw std::runtime_error("step budget"); }, {});
  CHECK(threw.status == Status::threw);
  CHECK(threw.payload == "step budget");
  CHECK(threw.describe() == "threw: step budget");

  ChildResult segv = run_in_child([]() -> std::string { std::raise(SIGSEGV); return ""; }, {});
  CHECK(segv.status == Status::crashed);
  CHECK(segv.signal == SIGSEGV);
  CHECK_THAT(segv.describe(), Catch::Contains("signal 11"));

  ChildResult aborted = run_in_child([]() -> std::string { std::abort(); }, {});
  CHECK(aborted.status == Status::crashed);
  CHECK(aborted.signal == SIGABRT);

  ChildResult exited = run_in_child([]() -> std::string { std::_Exit(7); }, {});
  CHECK(exited.status == Status::crashed);
  CHECK(exited.exit_code == 7);
  CHECK(exited.describe() == "exited with status 7");

  Limits quick;
  quick.seconds = 0.3;
  ChildResult hung = run_in_child([]() -> std::string { for (;;) ::pause(); }, quick);
  CHECK(hung.status == Status::timed_out);
  CHECK(hung.seconds >= 0.3);
  CHECK(hung.seconds < 5);

  Limits small;
  small.memory_mb = 512;
  ChildResult oom = run_in_child(
      [] {
        std::vector<std::vector<char>> hog;
        for (int i = 0; i < 64; ++i) hog.emplace_back(std::size_t{64} << 20, 'x');
        return std::to_string(hog.size());
      },
      small);
  CHECK(oom.status == Status::out_of_memory);
}

TEST_CASE("sandbox: a pool runs children side by side and returns every tag once", "[sandbox]") {
  Limits limits;
  limits.seconds = 5;
  ChildPool pool(3, limits);
  for (std::size_t tag = 0; tag < 12; ++tag)
    pool.submit(tag, [tag]() -> std::string {
      if (tag == 5) std::raise(SIGKILL);
      ::usleep(20000);
      return std::to_string(tag * tag);
    });
  std::set<std::size_t> seen;
  std::size_t tag = 0;
  ChildResult r;
  while (pool.next(tag, r)) {
    CHECK(seen.insert(tag).second);
    if (tag == 5) {
      CHECK(r.status == Status::crashed);
      CHECK(r.signal == SIGKILL);
    } else {
      CHECK(r.status == Status::completed);
      CHECK(r.payload == std::to_string(tag * tag));
    }
  }
  CHECK(seen.size() == 12);
  CHECK(pool.running() == 0);
}
