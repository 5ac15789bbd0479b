#pragma once
// Readers and writers for the file formats of CLI.md: Triangle's .node/.poly/.ele, OFF and JSON.
//
// Every reader either returns a complete value or throws InputError(file, line, reason); it never
// crashes, never returns a partial result, and never allocates more than the text it was given
// can justify (a header that claims more records than the remaining bytes could hold is an error).
// Coordinates must be finite: NaN and infinity are input errors.
//
// The *_text functions parse a string already in memory; `name` is what errors report as FILE.
// The path functions read the file and report its path.

#include <filesystem>
#include <string>
#include <string_view>

#include "core/types.h"

namespace circumspect {

// Shortest decimal text that reads back to exactly the same double (std::to_chars round trip).
std::string format_double(double value);

// --- Triangle formats ---------------------------------------------------------------------
// .node: points. .poly: points (or none, then the sibling .node supplies them), segments, holes.
// Indices are 0- or 1-based, decided by the first index in the file; indices must then be
// consecutive. Attributes and boundary markers are read and discarded. Segment endpoints of a
// zero-vertex .poly are in the sibling's base; as an Input does not record it, parse_poly_text
// takes the base from the .poly's first segment number (read_input uses the .node's own base).
Input parse_node_text(std::string_view text, const std::string& name);
Input parse_poly_text(std::string_view text, const std::string& name,
                      const Input* sibling_node = nullptr);
// .ele: triangles over `vertex_count` vertices numbered from `base` (the .node's base).
std::vector<Triangle> parse_ele_text(std::string_view text, const std::string& name,
                                     std::size_t vertex_count, unsigned base);

// --- Other input formats ------------------------------------------------------------------
// OFF: "OFF" header, "nv nf ne", nv vertices (z ignored; must be finite), faces ignored.
Input parse_off_text(std::string_view text, const std::string& name);
// JSON: {"points":[[x,y],...],"segments":[[i,j],...],"holes":[[x,y],...]} or a bare [[x,y],...].
// Segment indices are 0-based.
Input parse_json_text(std::string_view text, const std::string& name);

// Reads an input by its extension: .node, .poly, .off, .json.
Input read_input(const std::filesystem::path& path);

// Reads a mesh: BASE.node (vertices), BASE.ele (triangles, in the .node's index base) and, when
// it exists, BASE.poly (constrained subsegments). BASE may be given with or without extension.
// Triangle corners beyond the .node's vertices are read as they are, for the checkers to flag.
// When `index_base` is given it receives the number of the .node's first vertex (0 or 1; 1 for
// an empty .node), so reports can name vertices as the user's files do. Triangles are numbered
// in Triangle's files from the .ele's own first record number, which need not match; reports
// name triangles in this same base, so one numbering serves vertices and triangles (the .ele's
// record numbers are not kept, and an .ele written with a different base is unusual).
Mesh read_mesh(const std::filesystem::path& base, unsigned* index_base = nullptr);

// --- Writers ------------------------------------------------------------------------------
// Writers number from 1 (Triangle's default) and write every coordinate with format_double.
// write_input and write_mesh throw InputError(path, 0, reason) when a file cannot be written;
// write_mesh removes a stale BASE.poly when the mesh has no segments (read_mesh would read it).
std::string node_text(const std::vector<Point>& points);
std::string poly_text(const Input& input);            // points inline, segments, holes
std::string ele_text(const std::vector<Triangle>& triangles);
std::string segments_poly_text(const std::vector<Segment>& segments);  // zero-vertex .poly
void write_input(const std::filesystem::path& path, const Input& input);  // .node or .poly
void write_mesh(const std::filesystem::path& base, const Mesh& mesh);     // .node/.ele(/.poly)

// Whole file as text; InputError(path, 0, ...) when it cannot be opened or read.
std::string read_file_text(const std::filesystem::path& path);

}  // namespace circumspect
