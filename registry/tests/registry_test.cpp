#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "registry/registry.h"

using namespace circumspect;

TEST_CASE("the registry lists ours first, then the peers, each name once", "[registry]") {
  const auto& all = implementations();
  std::set<std::string> names;
  bool seen_peer = false;
  for (const auto& impl : all) {
    CHECK(names.insert(impl.name).second);
    CHECK(!impl.description.empty());
    if (impl.kind == ImplKind::peer) seen_peer = true;
    else CHECK_FALSE(seen_peer);  // ours come before every peer
  }
  for (const char* name : {"bowyer-watson", "dnc", "flip", "sweep", "lift", "cgal", "qhull"}) {
    INFO(name);
    REQUIRE(find_implementation(name) != nullptr);
    CHECK(find_implementation(name)->name == name);
  }
  CHECK(find_implementation("bowyer-watson")->kind == ImplKind::dt);
  CHECK(find_implementation("cgal")->kind == ImplKind::peer);
  CHECK(find_implementation("triangle") == nullptr);
  CHECK(kind_name(ImplKind::refine) == "refine");
}
