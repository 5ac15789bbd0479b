// The picture (core/svg.h): layout, then one pass that writes the document.
//
// Invariants of the document this writes:
//   - every screen coordinate is finite and inside the canvas: the layout divides only by a
//     positive extent, and works on differences from the bounding box's corner in long double,
//     so points near 1e15 that differ in their last bits, subnormals and 1e300 all draw apart;
//   - every element is closed (self-closing or with its end tag), and every piece of caller text
//     passes through append_text, which escapes markup and replaces what XML 1.0 forbids;
//   - the size stays about proportional to the mesh: plain triangles share one path element per
//     chunk (about 45 bytes a triangle) and only the first few thousand highlighted items carry
//     a <title> tooltip.

#include "core/svg.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <string_view>
#include <utility>

#include "core/io.h"

namespace circumspect {
namespace {

// Strong colours that stay distinct from each other and from the grey of plain triangles.
constexpr std::array<std::string_view, 7> palette = {"#e41a1c", "#377eb8", "#ff7f00", "#984ea3",
                                                     "#4daf4a", "#a65628", "#f781bf"};
constexpr std::size_t label_limit = 60;      // vertex numbers only up to this many vertices
constexpr std::size_t dot_limit = 2000;      // past this, a mesh is drawn as lines only
constexpr std::size_t tooltip_limit = 2000;  // highlighted items with a <title>
constexpr std::size_t triangles_per_path = 2048;
constexpr double margin = 16, plot_padding = 20;
constexpr double min_aspect = 0.25, max_aspect = 1.5;  // plot height / width, when content allows
constexpr double title_line = 20, legend_line = 18, caption_line = 16;

// --- text -----------------------------------------------------------------------------------

// Length of the well-formed UTF-8 sequence at text[i], or 0 (overlong forms, surrogates and
// code points past U+10FFFF are not well-formed).
std::size_t utf8_sequence(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned lead = byte(i);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned low = 0x80, high = 0xBF;  // the range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF)
    length = 2;
  else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;
    if (lead == 0xED) high = 0x9F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;
    if (lead == 0xF4) high = 0x8F;
  } else {
    return 0;
  }
  if (i + length > text.size() || byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = i + 2; k < i + length; ++k)
    if (byte(k) < 0x80 || byte(k) > 0xBF) return 0;
  return length;
}

// Text content or attribute value: markup characters escaped; control characters (which XML 1.0
// forbids even as references) and malformed UTF-8 replaced, so a label read from a file with
// any bytes in it cannot make the document unreadable.
void append_text(std::string& out, std::string_view text, bool keep_newlines = false) {
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    const std::size_t length = utf8_sequence(text, i);
    if (length == 0) {
      out += "\xEF\xBF\xBD";
      ++i;
      continue;
    }
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && !(keep_newlines && (c == '\n' || c == '\t')))
          out += ' ';
        else
          out.append(text.substr(i, length));
    }
    i += length;
  }
}

std::size_t code_points(std::string_view text) {
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  }));
}

// Greedy wrap at spaces into lines of at most `width` code points; '\n' always breaks, and a
// word longer than a line is cut at a code point boundary.
std::vector<std::string> wrap(std::string_view text, std::size_t width) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t line_points = 0;
  const auto flush = [&] {
    lines.push_back(std::move(line));
    line.clear();
    line_points = 0;
  };
  for (std::size_t start = 0; start <= text.size();) {
    std::size_t end = text.find_first_of(" \n", start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view word = text.substr(start, end - start);
    while (!word.empty()) {
      if (line_points > 0 && line_points + 1 + code_points(word) > width) flush();
      if (line_points > 0) {
        line += ' ';
        ++line_points;
      }
      std::size_t cut = 0, taken = 0;
      while (cut < word.size() && line_points + taken < width) {
        ++cut;
        while (cut < word.size() && (static_cast<unsigned char>(word[cut]) & 0xC0) == 0x80) ++cut;
        ++taken;
      }
      line.append(word.substr(0, cut));
      line_points += taken;
      word.remove_prefix(cut);
      if (!word.empty()) flush();
    }
    if (end < text.size() && text[end] == '\n') flush();
    start = end + 1;
  }
  if (line_points > 0 || lines.empty()) flush();
  return lines;
}

// A pixel coordinate with at most two decimals: a picture needs no more.
void append_number(std::string& out, double value) {
  std::array<char, 48> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                    std::chars_format::fixed, 2);
  std::string_view text(buffer.data(), static_cast<std::size_t>(result.ptr - buffer.data()));
  if (text.find('.') != std::string_view::npos) {
    while (text.back() == '0') text.remove_suffix(1);
    if (text.back() == '.') text.remove_suffix(1);
  }
  out += text == "-0" ? "0" : text;
}

std::string counted(std::size_t count, std::string_view singular, std::string_view plural) {
  return std::to_string(count) + ' ' + std::string(count == 1 ? singular : plural);
}

std::string vertex_number(std::uint64_t index, unsigned base) {
  return std::to_string(index + base);
}

// --- layout ---------------------------------------------------------------------------------

struct ScreenPoint {
  double x = 0, y = 0;
};

bool finite(const Point& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// Where points go inside a plot of a given width. Exact: offsets from the bounding box's lower
// corner, in long double (x86's 64-bit significand keeps 1e15 + δ apart, and its exponent range
// keeps subnormal extents and 1e308 − (−1e308) finite). Rank: a coordinate's index among the
// distinct values of its axis. Either way one unit is the same length on both axes, so a square
// stays square; the height follows the content, within [min_aspect, max_aspect] of the width.
class Layout {
 public:
  Layout(const std::vector<Point>& sites, bool rank, double width)
      : rank_(rank),
        width_(width),
        x_(axis(sites, &Point::x, rank)),
        y_(axis(sites, &Point::y, rank)) {
    unit_ = std::max(x_.extent, y_.extent / max_aspect);
    if (unit_ > 0) {
      content_width_ = static_cast<double>(x_.extent / unit_) * width_;
      content_height_ = static_cast<double>(y_.extent / unit_) * width_;
    }
    height_ = std::max(content_height_, min_aspect * width_);
  }

  bool rank() const { return rank_; }
  double height() const { return height_; }
  long double x_min() const { return x_.min; }
  long double x_max() const { return x_.min + x_.extent / x_.factor; }
  long double y_min() const { return y_.min; }
  long double y_max() const { return y_.min + y_.extent / y_.factor; }

  // Plot coordinates, y downward as SVG has it: the content is centred in the plot.
  ScreenPoint place(const Point& p) const {
    const double left = (width_ - content_width_) / 2;
    const double bottom = (height_ + content_height_) / 2;
    if (unit_ == 0) return {left, bottom};
    return {left + static_cast<double>(x_.coordinate(p.x) / unit_) * width_,
            bottom - static_cast<double>(y_.coordinate(p.y) / unit_) * width_};
  }

 private:
  struct Axis {
    bool rank = false;
    // Where long double is only double, max − min can overflow; halved values cannot.
    long double factor = 1, min = 0, extent = 0;
    std::vector<double> values;  // rank: the distinct values, ascending
    long double coordinate(double v) const {
      if (!rank) return factor * v - factor * min;
      return static_cast<long double>(std::lower_bound(values.begin(), values.end(), v) -
                                      values.begin());
    }
  };

  static Axis axis(const std::vector<Point>& sites, double Point::*member, bool rank) {
    Axis a;
    a.rank = rank;
    if (sites.empty()) return a;
    if (rank) {
      for (const Point& p : sites) a.values.push_back(p.*member);
      std::sort(a.values.begin(), a.values.end());
      a.values.erase(std::unique(a.values.begin(), a.values.end()), a.values.end());
      a.extent = static_cast<long double>(a.values.size() - 1);
      return a;
    }
    const auto [low, high] =
        std::minmax_element(sites.begin(), sites.end(),
                            [&](const Point& p, const Point& q) { return p.*member < q.*member; });
    a.min = (*low).*member;
    a.extent = static_cast<long double>((*high).*member) - a.min;
    if (!std::isfinite(a.extent)) {
      a.factor = 0.5L;
      a.extent = a.factor * (*high).*member - a.factor * a.min;
    }
    return a;
  }

  bool rank_;
  double width_;
  Axis x_, y_;
  long double unit_ = 0;
  double content_width_ = 0, content_height_ = 0, height_ = 0;
};

// Distinct points drawn at the same whole pixel as another distinct point.
std::size_t count_sharing_a_pixel(const std::vector<Point>& distinct, const Layout& layout) {
  std::vector<std::pair<long long, long long>> cells;
  cells.reserve(distinct.size());
  for (const Point& p : distinct) {
    const ScreenPoint s = layout.place(p);
    cells.emplace_back(std::llround(s.x), std::llround(s.y));
  }
  std::sort(cells.begin(), cells.end());
  std::size_t sharing = 0;
  for (std::size_t i = 0, j = 0; i < cells.size(); i = j) {
    for (j = i + 1; j < cells.size() && cells[j] == cells[i];) ++j;
    if (j - i > 1) sharing += j - i;
  }
  return sharing;
}

struct ChosenLayout {
  Layout layout;
  std::size_t sharing_a_pixel = 0;  // under the exact layout
  std::size_t sites = 0;            // distinct finite points placed
  bool automatic = false;
};

// Automatic picks rank when the exact picture would hide points. Among few points one hidden
// point can be the whole story; among thousands (a random mesh) a few pixel-mates are expected,
// and rank would tangle the triangles more than it shows, so it needs a tenth of them hidden.
ChosenLayout choose_layout(std::vector<Point> sites, SvgLayout wanted, double width) {
  std::sort(sites.begin(), sites.end(),
            [](const Point& p, const Point& q) { return p.x < q.x || (p.x == q.x && p.y < q.y); });
  sites.erase(std::unique(sites.begin(), sites.end()), sites.end());
  const std::size_t count = sites.size();
  if (wanted == SvgLayout::rank) return {Layout(sites, true, width), 0, count, false};
  Layout exact(sites, false, width);
  const std::size_t sharing = count_sharing_a_pixel(sites, exact);
  const bool hidden = sharing > 0 && (count <= 100 || sharing * 10 >= count);
  if (wanted == SvgLayout::automatic && hidden)
    return {Layout(sites, true, width), sharing, count, true};
  return {std::move(exact), sharing, count, wanted == SvgLayout::automatic};
}

std::string layout_caption(const ChosenLayout& chosen) {
  const Layout& layout = chosen.layout;
  if (layout.rank()) {
    std::string text = "layout: rank of coordinates \xE2\x80\x94 order kept, distances not";
    if (chosen.automatic)
      text += " (exact coordinates would draw " + std::to_string(chosen.sharing_a_pixel) +
              " distinct points on a shared pixel)";
    return text;
  }
  if (chosen.sites == 0) return "layout: exact coordinates (nothing to place)";
  const auto bound = [](long double v) { return format_double(static_cast<double>(v)); };
  std::string text = "layout: exact coordinates, scaled to fit; x from " + bound(layout.x_min()) +
                     " to " + bound(layout.x_max()) + ", y from " + bound(layout.y_min()) + " to " +
                     bound(layout.y_max());
  if (chosen.sharing_a_pixel > 0)
    text += " (" + std::to_string(chosen.sharing_a_pixel) + " distinct points share a pixel)";
  return text;
}

// --- the picture ----------------------------------------------------------------------------

// The mesh's vertices, then any input points past them: highlights may name input points of a
// mesh that is short of them, and an input alone is drawn from its points.
std::vector<Point> drawn_vertices(const Input& input, const Mesh* mesh) {
  std::vector<Point> vertices = mesh ? mesh->vertices : std::vector<Point>{};
  for (std::size_t k = vertices.size(); k < input.points.size(); ++k)
    vertices.push_back(input.points[k]);
  return vertices;
}

// Everything the layout places: all finite vertices, input points and hole seeds.
std::vector<Point> layout_sites(const Input& input, const std::vector<Point>& vertices) {
  std::vector<Point> sites;
  for (const auto* list : {&vertices, &input.points, &input.holes})
    for (const Point& p : *list)
      if (finite(p)) sites.push_back(p);
  return sites;
}

// What is drawn, resolved once: the layout, every vertex's screen position (none when not
// finite), and the counts the caption reports.
struct Scene {
  Scene(const Input& input_, const Mesh* mesh_, const SvgOptions& options_, double width_,
        double plot_top_)
      : input(input_),
        mesh(mesh_),
        options(options_),
        vertices(drawn_vertices(input_, mesh_)),
        mesh_vertex_count(mesh_ ? mesh_->vertices.size() : 0),
        width(width_),
        plot_width(width_ - 2 * (margin + plot_padding)),
        plot_left(margin + plot_padding),
        plot_top(plot_top_),
        chosen(choose_layout(layout_sites(input_, vertices), options_.layout, plot_width)) {
    screen.reserve(vertices.size());
    for (const Point& p : vertices) {
      screen.push_back(at(p));
      if (!finite(p)) ++non_finite_points;
    }
    if (!mesh) return;
    for (std::size_t t = 0; t < mesh->triangles.size(); ++t)
      ++(corners(t) ? drawable_triangles : skipped_triangles);
  }

  const Input& input;
  const Mesh* mesh;
  const SvgOptions& options;
  std::vector<Point> vertices;
  std::size_t mesh_vertex_count;
  double width, plot_width, plot_left, plot_top;
  ChosenLayout chosen;
  std::vector<std::optional<ScreenPoint>> screen;  // per vertex
  std::size_t drawable_triangles = 0, skipped_triangles = 0, non_finite_points = 0;

  const Layout& layout() const { return chosen.layout; }
  std::optional<ScreenPoint> at(const Point& p) const {
    if (!finite(p)) return std::nullopt;
    const ScreenPoint s = layout().place(p);
    return ScreenPoint{plot_left + s.x, plot_top + s.y};
  }
  std::optional<ScreenPoint> vertex(std::uint64_t k) const {
    return k < screen.size() ? screen[k] : std::nullopt;
  }
  // A triangle's corners, when its index and all three vertex indices (into the mesh's own
  // vertices) are in range and finite.
  std::optional<std::array<ScreenPoint, 3>> corners(std::uint64_t t) const {
    if (!mesh || t >= mesh->triangles.size()) return std::nullopt;
    std::array<ScreenPoint, 3> c;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = mesh->triangles[t][k];
      if (v >= mesh_vertex_count || !screen[v]) return std::nullopt;
      c[k] = *screen[v];
    }
    return c;
  }
  bool steiner(std::size_t k) const {
    return mesh && k >= input.points.size() && k < mesh_vertex_count;
  }
};

std::string number(double value) {
  std::string text;
  append_number(text, value);
  return text;
}

std::string escaped(std::string_view text) {
  std::string out;
  append_text(out, text);
  return out;
}

void append_point(std::string& out, const ScreenPoint& p) {
  append_number(out, p.x);
  out += ' ';
  append_number(out, p.y);
}

// Path data: "Mx yLx y…", closed with Z for a triangle.
void append_polyline(std::string& out, std::initializer_list<ScreenPoint> points, bool closed) {
  char command = 'M';
  for (const ScreenPoint& p : points) {
    out += command;
    append_point(out, p);
    command = 'L';
  }
  if (closed) out += 'Z';
}

std::string circle(const ScreenPoint& p, std::string_view radius) {
  return "<circle cx=\"" + number(p.x) + "\" cy=\"" + number(p.y) + "\" r=\"" +
         std::string(radius) + '"';
}

void append_text_line(std::string& out, double x, double y, std::string_view text) {
  out += "<text x=\"" + number(x) + "\" y=\"" + number(y) + "\">" + escaped(text) + "</text>\n";
}

void append_plain_triangles(std::string& out, const Scene& scene) {
  if (scene.drawable_triangles == 0) return;
  out += "<g class=\"triangles\" fill=\"none\" stroke=\"#b4b4b4\" stroke-linejoin=\"round\" ";
  out += scene.drawable_triangles > 5000 ? "stroke-width=\"0.5\">\n" : "stroke-width=\"1\">\n";
  std::size_t in_path = 0;
  for (std::size_t t = 0; t < scene.mesh->triangles.size(); ++t) {
    const auto c = scene.corners(t);
    if (!c) continue;
    if (in_path == 0) out += "<path d=\"";
    append_polyline(out, {(*c)[0], (*c)[1], (*c)[2]}, true);
    if (++in_path == triangles_per_path) {
      out += "\"/>\n";
      in_path = 0;
    }
  }
  out += in_path > 0 ? "\"/>\n</g>\n" : "</g>\n";
}

// Input segments dark and wide; the mesh's constrained subsegments narrower, beneath them.
void append_segments(std::string& out, const Scene& scene) {
  const auto group = [&](const char* attributes, const std::vector<Segment>& segments,
                         auto&& endpoint) {
    std::string paths;
    for (const Segment& s : segments) {
      const auto a = endpoint(s[0]), b = endpoint(s[1]);
      if (!a || !b) continue;
      paths += "<path d=\"";
      append_polyline(paths, {*a, *b}, false);
      paths += "\"/>\n";
    }
    if (!paths.empty()) out += std::string("<g ") + attributes + ">\n" + paths + "</g>\n";
  };
  if (scene.mesh) {
    group("class=\"mesh-segments\" stroke=\"#555\" stroke-width=\"1.5\"", scene.mesh->segments,
          [&](std::uint32_t v) {
            return v < scene.mesh_vertex_count ? scene.vertex(v) : std::nullopt;
          });
  }
  const auto& points = scene.input.points;
  group("class=\"segments\" stroke=\"#111\" stroke-width=\"2.5\" stroke-linecap=\"round\"",
        scene.input.segments,
        [&](std::uint32_t v) { return v < points.size() ? scene.at(points[v]) : std::nullopt; });
}

// Input vertices as dark dots, Steiner points hollow. A large mesh is lines only: thousands of
// dots would bury the triangles.
void append_vertex_dots(std::string& out, const Scene& scene) {
  if (scene.drawable_triangles > 0 && scene.vertices.size() > dot_limit) return;
  const std::string_view radius = scene.vertices.size() > dot_limit ? "1" : "2.5";
  for (const bool steiner : {false, true}) {
    std::string dots;
    for (std::size_t k = 0; k < scene.vertices.size(); ++k)
      if (scene.steiner(k) == steiner && scene.screen[k])
        dots += circle(*scene.screen[k], radius) + "/>\n";
    if (dots.empty()) continue;
    out += steiner ? "<g class=\"steiner\" fill=\"#fff\" stroke=\"#222\">\n"
                   : "<g class=\"vertices\" fill=\"#222\">\n";
    out += dots + "</g>\n";
  }
}

void append_holes(std::string& out, const Scene& scene) {
  std::string crosses;
  for (const Point& hole : scene.input.holes)
    if (const auto p = scene.at(hole))
      crosses +=
          "<path d=\"M" + number(p->x - 5) + ' ' + number(p->y - 5) + "l10 10m-10 0l10-10\"/>\n";
  if (!crosses.empty())
    out += "<g class=\"holes\" stroke=\"#8b0000\" stroke-width=\"2\">\n" + crosses + "</g>\n";
}

std::string highlight_label(const SvgHighlight& highlight, std::size_t number) {
  return highlight.label.empty() ? "highlight " + std::to_string(number + 1) : highlight.label;
}

// Draws one highlight's items, counting those that cannot be drawn and spending a tooltip
// budget shared by all highlights (past it, items are drawn without a <title>).
class HighlightWriter {
 public:
  HighlightWriter(std::string& out, const Scene& scene) : out_(out), scene_(scene) {}
  std::size_t skipped() const { return skipped_; }

  // Triangles filled, edges thick, vertices ringed, all in the highlight's colour. Rings of later
  // highlights are wider, so a vertex named by several shows every colour.
  void append(const SvgHighlight& highlight, std::size_t number) {
    const std::string_view colour = palette[number % palette.size()];
    label_ = " \xE2\x80\x94 " + highlight_label(highlight, number);
    out_ += "<g class=\"highlight\" fill=\"" + std::string(colour) +
            "\" fill-opacity=\"0.55\" stroke=\"" + std::string(colour) +
            "\" stroke-width=\"2\" stroke-linejoin=\"round\" stroke-linecap=\"round\">\n";
    std::string untitled;  // past the budget, triangles share one path
    for (const std::uint32_t t : highlight.triangles) {
      const auto c = scene_.corners(t);
      if (!c) {
        ++skipped_;
      } else if (tooltips_ >= tooltip_limit) {
        append_polyline(untitled, {(*c)[0], (*c)[1], (*c)[2]}, true);
      } else {
        append_triangle(t, *c);
      }
    }
    if (!untitled.empty()) out_ += "<path d=\"" + untitled + "\"/>\n";
    for (const auto& [a, b] : highlight.edges) {
      const auto p = scene_.vertex(a), q = scene_.vertex(b);
      if (!p || !q) {
        ++skipped_;
        continue;
      }
      out_ += "<path stroke-width=\"5\" d=\"";
      append_polyline(out_, {*p, *q}, false);
      close("path", "edge " + vertex(a) + "\xE2\x80\x93" + vertex(b));
    }
    const std::string radius = std::to_string(7 + 3 * (number % 4));
    for (const std::uint32_t v : highlight.vertices) {
      const auto p = scene_.vertex(v);
      if (!p) {
        ++skipped_;
        continue;
      }
      out_ += circle(*p, radius) + " fill=\"none\" stroke-width=\"2.5";
      close("circle", "vertex " + vertex(v));
    }
    out_ += "</g>\n";
  }

 private:
  std::string vertex(std::uint64_t k) const { return vertex_number(k, scene_.options.index_base); }

  void append_triangle(std::uint64_t t, const std::array<ScreenPoint, 3>& c) {
    out_ += "<path d=\"";
    append_polyline(out_, {c[0], c[1], c[2]}, true);
    const Triangle& v = scene_.mesh->triangles[t];
    close("path", "triangle " + std::to_string(t + scene_.options.index_base) + ": vertices " +
                      vertex(v[0]) + ", " + vertex(v[1]) + ", " + vertex(v[2]));
    // A triangle a few pixels across (in a large mesh, or a sliver) would be missed: ring it.
    const auto [left, right] = std::minmax({c[0].x, c[1].x, c[2].x});
    const auto [top, bottom] = std::minmax({c[0].y, c[1].y, c[2].y});
    if (right - left < 8 && bottom - top < 8)
      out_ += circle({(left + right) / 2, (top + bottom) / 2}, "12") + " fill=\"none\"/>\n";
  }

  // Ends an element whose last attribute value is still open, with a tooltip while the budget
  // lasts.
  void close(std::string_view element, const std::string& tooltip) {
    if (tooltips_ >= tooltip_limit) {
      out_ += "\"/>\n";
      return;
    }
    ++tooltips_;
    out_ += "\"><title>" + escaped(tooltip + label_) + "</title></" + std::string(element) + ">\n";
  }

  std::string& out_;
  const Scene& scene_;
  std::string label_;
  std::size_t skipped_ = 0, tooltips_ = 0;
};

// Vertex numbers beside the points, one label per position: duplicates read "2,5".
void append_vertex_labels(std::string& out, const Scene& scene) {
  if (!scene.options.label_vertices || scene.vertices.size() > label_limit) return;
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < scene.vertices.size(); ++k)
    if (scene.screen[k]) order.push_back(k);
  if (order.empty()) return;
  // Stable: within one position the numbers stay ascending.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Point &p = scene.vertices[a], &q = scene.vertices[b];
    return p.x < q.x || (p.x == q.x && p.y < q.y);
  });
  out +=
      "<g class=\"labels\" font-size=\"11\" fill=\"#222\" stroke=\"#fff\" stroke-width=\"3\" "
      "paint-order=\"stroke\">\n";
  for (std::size_t i = 0, j = 0; i < order.size(); i = j) {
    std::string text;
    for (j = i; j < order.size() && scene.vertices[order[j]] == scene.vertices[order[i]]; ++j)
      text += (j > i ? "," : "") + vertex_number(order[j], scene.options.index_base);
    const ScreenPoint p = *scene.screen[order[i]];
    append_text_line(out, p.x + 5, p.y - 5, text);
  }
  out += "</g>\n";
}

std::string caption_counts(const Scene& scene) {
  std::string text = "input: " + counted(scene.input.points.size(), "point", "points") + ", " +
                     counted(scene.input.segments.size(), "segment", "segments") + ", " +
                     counted(scene.input.holes.size(), "hole", "holes");
  if (!scene.mesh) return text;
  return text + "; mesh: " + counted(scene.mesh->vertices.size(), "vertex", "vertices") + ", " +
         counted(scene.mesh->triangles.size(), "triangle", "triangles") + ", " +
         counted(scene.mesh->segments.size(), "segment", "segments");
}

std::string caption_skipped(const Scene& scene) {
  std::string text;
  if (scene.skipped_triangles > 0)
    text = counted(scene.skipped_triangles, "triangle", "triangles") +
           " not drawn: a vertex index out of range or not finite";
  if (scene.non_finite_points > 0)
    text += (text.empty() ? "" : "; ") + counted(scene.non_finite_points, "point", "points") +
            " not finite, not drawn";
  return text;
}

// Characters of a font size that fit across the canvas (sans-serif averages ~0.55 em a glyph).
std::size_t columns(double width, double font_size) {
  return static_cast<std::size_t>(std::max(10.0, (width - 2 * margin) / (0.55 * font_size)));
}

// The plot: plain triangles under the highlights, points and labels on top. Returns, for each
// highlight, how many of its indices could not be drawn.
std::vector<std::size_t> append_plot(std::string& out, const Scene& scene,
                                     const std::vector<SvgHighlight>& highlights) {
  append_plain_triangles(out, scene);
  append_segments(out, scene);
  HighlightWriter writer(out, scene);
  std::vector<std::size_t> skipped;
  for (std::size_t h = 0; h < highlights.size(); ++h) {
    const std::size_t before = writer.skipped();
    writer.append(highlights[h], h);
    skipped.push_back(writer.skipped() - before);
  }
  append_vertex_dots(out, scene);
  append_holes(out, scene);
  append_vertex_labels(out, scene);
  if (scene.vertices.empty() && scene.input.holes.empty()) {
    append_text_line(out, scene.plot_left + scene.plot_width / 2 - 30,
                     scene.plot_top + scene.layout().height() / 2, "(no points)");
  }
  return skipped;
}

// One swatch and label per highlight, from baseline `y`; returns the next baseline.
double append_legend(std::string& out, const Scene& scene,
                     const std::vector<SvgHighlight>& highlights,
                     const std::vector<std::size_t>& skipped, double y) {
  if (highlights.empty()) return y;
  out += "<g class=\"legend\" font-size=\"13\" fill=\"#111\">\n";
  for (std::size_t h = 0; h < highlights.size(); ++h) {
    std::string label = highlight_label(highlights[h], h);
    if (skipped[h] > 0)
      label += " (" + counted(skipped[h], "index", "indices") + " out of range, not drawn)";
    out += "<rect class=\"swatch\" x=\"" + number(margin) + "\" y=\"" + number(y - 11) +
           "\" width=\"12\" height=\"12\" fill=\"" + std::string(palette[h % palette.size()]) +
           "\"/>\n";
    for (const std::string& line : wrap(label, columns(scene.width - 18, 13))) {
      append_text_line(out, margin + 18, y, line);
      y += legend_line;
    }
  }
  out += "</g>\n";
  return y;
}

double append_caption(std::string& out, const Scene& scene, double y) {
  std::vector<std::string> entries = {caption_counts(scene), layout_caption(scene.chosen)};
  if (std::string skipped = caption_skipped(scene); !skipped.empty())
    entries.push_back(std::move(skipped));
  entries.insert(entries.end(), scene.options.notes.begin(), scene.options.notes.end());
  out += "<g class=\"caption\" font-size=\"12\" fill=\"#444\">\n";
  for (const std::string& entry : entries)
    for (const std::string& line : wrap(entry, columns(scene.width, 12))) {
      append_text_line(out, margin, y, line);
      y += caption_line;
    }
  out += "</g>\n";
  return y;
}

void append_title(std::string& out, const std::vector<std::string>& lines) {
  if (lines.empty()) return;
  out += "<g class=\"title\" font-size=\"15\" font-weight=\"bold\" fill=\"#111\">\n";
  for (std::size_t k = 0; k < lines.size(); ++k)
    append_text_line(out, margin, margin + 14 + title_line * static_cast<double>(k), lines[k]);
  out += "</g>\n";
}

}  // namespace

std::string render_svg(const Input& input, const Mesh* mesh,
                       const std::vector<SvgHighlight>& highlights, const SvgOptions& options) {
  const int width = std::clamp(options.width, 200, 8192);
  const std::vector<std::string> title_lines =
      options.title.empty() ? std::vector<std::string>{} : wrap(options.title, columns(width, 16));
  const Scene scene(input, mesh, options, width,
                    margin + title_line * static_cast<double>(title_lines.size()) + plot_padding);

  // The plot and the texts below it first: the canvas height is known only after them.
  std::string body;
  body.reserve(1024 + 48 * scene.drawable_triangles);
  append_title(body, title_lines);
  const std::vector<std::size_t> skipped = append_plot(body, scene, highlights);
  double y = scene.plot_top + scene.layout().height() + plot_padding + margin;
  y = append_legend(body, scene, highlights, skipped, y);
  y = append_caption(body, scene, y);
  const std::string w = std::to_string(width);
  const std::string h = std::to_string(static_cast<long>(std::ceil(y - caption_line + margin)));

  std::string out;
  out.reserve(body.size() + 512);
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h +
         "\" viewBox=\"0 0 " + w + ' ' + h + "\" font-family=\"sans-serif\">\n<title>";
  append_text(out, options.title.empty() ? "circumspect picture" : options.title);
  out += "</title>\n<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
  out += body;
  out += "</svg>\n";
  return out;
}

std::string xml_escape(std::string_view text, bool keep_newlines) {
  std::string out;
  append_text(out, text, keep_newlines);
  return out;
}

}  // namespace circumspect
