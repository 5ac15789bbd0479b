#pragma once
// Every triangulator circumspect can run, by name: ours (impl/), the peers (oracle/peers/) and
// external programs. The registry is the one place that sees both impl/ and the peers;
// neither sees the other (DESIGN.md: independence is the architecture). External programs
// ("exec:…", registry/exec.h) are made on demand from their spec, not listed here.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/options.h"
#include "core/types.h"

namespace circumspect {

enum class ImplKind { dt, cdt, refine, peer };
std::string_view kind_name(ImplKind kind);

struct Implementation {
  std::string name;
  ImplKind kind;
  std::string description;
  // Throws (std::exception) when it cannot produce a mesh: a finding, not a pass.
  std::function<Mesh(const Input&, const Options&)> triangulate;
  // What its meshes claim to be, as `circumspect check --expect` names it: "dt", "cdt" or
  // "quality". The campaign certifies each subject's meshes against this.
  std::string expect = "dt";
  // Whether the campaign may run many small cases in one sandbox child (a fork costs more than
  // a small case). False for an external program: its time limit is per case, and a batch of
  // cases that each run to it would outlast the child's.
  bool batch = true;
};

// In a fixed order: ours first, then the peers.
const std::vector<Implementation>& implementations();

// nullptr when there is no implementation of that name.
const Implementation* find_implementation(std::string_view name);

}  // namespace circumspect
