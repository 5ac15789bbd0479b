// An external triangulator that allocates without bound (and touches what it gets, so that it
// is resident) until the memory limit stops it: std::bad_alloc, then std::terminate.
#include <cstring>
#include <memory>
#include <vector>

int main() {
  std::vector<std::unique_ptr<char[]>> blocks;
  for (;;) {
    blocks.emplace_back(new char[1 << 22]);
    std::memset(blocks.back().get(), 1, 1 << 22);
  }
}
