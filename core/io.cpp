// Files: reading whole texts, dispatch by extension, mesh file sets, and the writers.
//
// Writers number from 1 (Triangle's default) and write coordinates with format_double, so every
// finite coordinate reads back bit for bit. A non-finite coordinate is written as to_chars spells
// it ("nan", "inf"); the readers reject such a file, which is the honest outcome for a mesh that
// should not have had one.

#include "core/io.h"

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <limits>
#include <system_error>

#include "core/detail/triangle_format.h"
#include "core/error.h"

namespace circumspect {
namespace {

namespace fs = std::filesystem;

std::string lowercase_extension(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) {
    return static_cast<char>((c >= 'A' && c <= 'Z') ? c - 'A' + 'a' : c);
  });
  return extension;
}

// BASE + suffix by concatenation: "out.1" + ".node" must not replace the ".1".
fs::path with_suffix(const fs::path& base, const char* suffix) {
  fs::path result = base;
  result += suffix;
  return result;
}

// A mesh's BASE, from BASE itself or from any of its files: only the mesh extensions are
// stripped, so "box.1" stays "box.1".
fs::path mesh_base(const fs::path& base_or_file) {
  fs::path base = base_or_file;
  const std::string extension = lowercase_extension(base);
  if (extension == ".node" || extension == ".ele" || extension == ".poly") base.replace_extension();
  return base;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
    throw InputError(path.string(), 0,
                     "cannot be written: " + std::generic_category().message(errno));
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw InputError(path.string(), 0, "cannot be written: write failed");
}

void append_point_line(std::string& out, std::size_t number, const Point& point) {
  out += std::to_string(number);
  out += ' ';
  out += format_double(point.x);
  out += ' ';
  out += format_double(point.y);
  out += '\n';
}

// "<count> 2 0 0" then the points numbered from 1.
void append_vertex_section(std::string& out, const std::vector<Point>& points) {
  out += std::to_string(points.size()) + " 2 0 0\n";
  for (std::size_t k = 0; k < points.size(); ++k) append_point_line(out, k + 1, points[k]);
}

void append_segment_section(std::string& out, const std::vector<Segment>& segments) {
  out += std::to_string(segments.size()) + " 0\n";
  for (std::size_t k = 0; k < segments.size(); ++k) {
    out += std::to_string(k + 1) + ' ' + std::to_string(std::uint64_t{segments[k][0]} + 1) + ' ' +
           std::to_string(std::uint64_t{segments[k][1]} + 1) + '\n';
  }
}

void append_hole_section(std::string& out, const std::vector<Point>& holes) {
  out += std::to_string(holes.size()) + '\n';
  for (std::size_t k = 0; k < holes.size(); ++k) append_point_line(out, k + 1, holes[k]);
}

Input read_poly_file(const fs::path& path, const std::string& text) {
  const std::string name = path.string();
  const auto header_line = detail::poly_needs_sibling(text, name);
  if (!header_line) return detail::parse_poly(text, name, nullptr).input;
  fs::path node_path = path;
  node_path.replace_extension(".node");
  if (!fs::exists(node_path)) {
    throw InputError(name, *header_line,
                     "the .poly has no vertices and its sibling " + node_path.filename().string() +
                         " does not exist");
  }
  const std::string node_name = node_path.string();
  const detail::NumberedPoints node = detail::parse_node(read_file_text(node_path), node_name);
  const detail::SiblingNode sibling{&node.points, node.base};
  return detail::parse_poly(text, name, &sibling).input;
}

// A mesh's .poly lists its constrained subsegments over the .node's vertices: either with zero
// vertices of its own, or repeating exactly the .node's.
std::vector<Segment> read_mesh_segments(const fs::path& path, const detail::NumberedPoints& node) {
  const std::string name = path.string();
  const detail::SiblingNode sibling{&node.points, node.base};
  const detail::PolyFile poly = detail::parse_poly(read_file_text(path), name, &sibling);
  if (poly.inline_vertices && poly.input.points != node.points) {
    throw InputError(name, poly.vertex_header_line,
                     "the .poly lists " + std::to_string(poly.input.points.size()) +
                         " vertices that differ from the .node's " +
                         std::to_string(node.points.size()) + "; a mesh .poly should list none");
  }
  return poly.input.segments;
}

}  // namespace

std::string read_file_text(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code error;
  if (fs::is_directory(path, error)) throw InputError(name, 0, "cannot be read: is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(name, 0, "cannot be opened: " + std::generic_category().message(errno));
  std::string text;
  // A regular file is read in one piece into a string sized once: growing the string chunk by
  // chunk copied a 10^6-vertex mesh several times over and touched fresh pages for every copy.
  // The size is only a hint (the file may change meanwhile), so the read still stops at the end.
  if (const auto size = fs::file_size(path, error); !error && fs::is_regular_file(path, error)) {
    text.resize(static_cast<std::size_t>(size));
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
    in.clear(in.rdstate() & ~std::ios::failbit & ~std::ios::eofbit);
  }
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError(name, 0, "cannot be read: read failed");
  return text;
}

Input read_input(const std::filesystem::path& path) {
  const std::string extension = lowercase_extension(path);
  const std::string name = path.string();
  if (extension == ".node") return parse_node_text(read_file_text(path), name);
  if (extension == ".poly") return read_poly_file(path, read_file_text(path));
  if (extension == ".off") return parse_off_text(read_file_text(path), name);
  if (extension == ".json") return parse_json_text(read_file_text(path), name);
  throw InputError(name, 0,
                   "unsupported extension '" + path.extension().string() +
                       "'; supported: .node, .poly, .off, .json");
}

Mesh read_mesh(const std::filesystem::path& base_or_file, unsigned* index_base) {
  const fs::path base = mesh_base(base_or_file);
  const fs::path node_path = with_suffix(base, ".node");
  const detail::NumberedPoints node =
      detail::parse_node(read_file_text(node_path), node_path.string());
  const fs::path ele_path = with_suffix(base, ".ele");
  Mesh mesh;
  // Corners are read as any addressable index, not checked against the .node's count: a mesh
  // that names a vertex it does not have is a triangulator's wrong answer, which `check`
  // reports as a violation of `valid` (a finding), not an unreadable file.
  mesh.triangles = parse_ele_text(read_file_text(ele_path), ele_path.string(),
                                  std::numeric_limits<uint32_t>::max(), node.base);
  if (const fs::path poly_path = with_suffix(base, ".poly"); fs::exists(poly_path)) {
    mesh.segments = read_mesh_segments(poly_path, node);
  }
  mesh.vertices = node.points;
  if (index_base) *index_base = node.base;
  return mesh;
}

std::string node_text(const std::vector<Point>& points) {
  std::string out;
  append_vertex_section(out, points);
  return out;
}

std::string poly_text(const Input& input) {
  std::string out;
  append_vertex_section(out, input.points);
  append_segment_section(out, input.segments);
  append_hole_section(out, input.holes);
  return out;
}

std::string ele_text(const std::vector<Triangle>& triangles) {
  std::string out = std::to_string(triangles.size()) + " 3 0\n";
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    out += std::to_string(k + 1);
    for (const std::uint32_t vertex : triangles[k])
      out += ' ' + std::to_string(std::uint64_t{vertex} + 1);
    out += '\n';
  }
  return out;
}

std::string segments_poly_text(const std::vector<Segment>& segments) {
  std::string out = "0 2 0 0\n";
  append_segment_section(out, segments);
  append_hole_section(out, {});
  return out;
}

void write_input(const std::filesystem::path& path, const Input& input) {
  const std::string extension = lowercase_extension(path);
  if (extension == ".poly") return write_text(path, poly_text(input));
  if (extension != ".node") {
    throw InputError(
        path.string(), 0,
        "cannot write extension '" + path.extension().string() + "'; supported: .node, .poly");
  }
  if (!input.segments.empty() || !input.holes.empty()) {
    throw InputError(path.string(), 0, "a .node cannot hold segments or holes; write a .poly");
  }
  write_text(path, node_text(input.points));
}

void write_mesh(const std::filesystem::path& base_or_file, const Mesh& mesh) {
  const fs::path base = mesh_base(base_or_file);
  write_text(with_suffix(base, ".node"), node_text(mesh.vertices));
  write_text(with_suffix(base, ".ele"), ele_text(mesh.triangles));
  const fs::path poly_path = with_suffix(base, ".poly");
  if (!mesh.segments.empty()) return write_text(poly_path, segments_poly_text(mesh.segments));
  // read_mesh takes any BASE.poly as this mesh's segments: one left by an earlier write must go.
  std::error_code ignored;
  fs::remove(poly_path, ignored);
}

}  // namespace circumspect
