// An external triangulator that behaves: `good [--clockwise] INPUT OUTBASE` triangulates INPUT
// with dnc and writes OUTBASE.node/.ele, as `circumspect triangulate` does. With --clockwise it
// turns its first triangle clockwise first: a program that ends well with a wrong mesh.
#include <cstdio>
#include <exception>
#include <string>
#include <utility>

#include "core/io.h"
#include "impl/dnc/dnc.h"

int main(int argc, char** argv) {
  int first = 1;
  bool clockwise = argc == 4 && std::string(argv[1]) == "--clockwise";
  if (clockwise) first = 2;
  if (argc - first != 2) {
    std::fprintf(stderr, "usage: good [--clockwise] INPUT OUTBASE\n");
    return 2;
  }
  try {
    circumspect::Mesh mesh = circumspect::impl::dnc(circumspect::read_input(argv[first]), {});
    if (clockwise && !mesh.triangles.empty())
      std::swap(mesh.triangles[0][1], mesh.triangles[0][2]);
    circumspect::write_mesh(argv[first + 1], mesh);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "good: %s\n", e.what());
    return 1;
  }
  return 0;
}
