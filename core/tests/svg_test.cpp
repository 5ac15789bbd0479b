// The picture (core/svg.cpp): a document that parses, highlights in their colour and only there,
// escaped text, the layout choice, positions that stay apart at any magnitude, and broken meshes
// drawn without a crash.
//
// The checks read the SVG back with a small parser of the subset render_svg writes (elements,
// attributes in double quotes, text), which also checks that every tag is closed in order and
// that every '&' starts an entity.

#include "core/svg.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

using namespace circumspect;

namespace {

struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  // raw (still escaped) character data directly inside
  std::optional<std::size_t> parent;
};

bool entities_ok(std::string_view text) {
  for (std::size_t at = text.find('&'); at != std::string_view::npos; at = text.find('&', at + 1)) {
    const std::string_view rest = text.substr(at);
    bool known = false;
    for (const std::string_view entity : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"})
      known = known || rest.substr(0, entity.size()) == entity;
    if (!known) return false;
  }
  return true;
}

// Elements in document order. Fails the test on an unclosed, misnested or stray tag, a raw '<'
// or a bare '&' in text or attributes, or anything after the root element.
std::vector<Element> parse(const std::string& svg) {
  std::vector<Element> elements;
  std::vector<std::size_t> open;
  bool root_closed = false;
  std::size_t i = 0;
  while (i < svg.size()) {
    if (svg[i] != '<') {
      const std::size_t end = std::min(svg.find('<', i), svg.size());
      const std::string text = svg.substr(i, end - i);
      INFO("text: " << text);
      REQUIRE(entities_ok(text));
      if (open.empty())
        REQUIRE(text.find_first_not_of(" \n") == std::string::npos);
      else
        elements[open.back()].text += text;
      i = end;
      continue;
    }
    REQUIRE_FALSE(root_closed);
    const std::size_t end = svg.find('>', i);
    REQUIRE(end != std::string::npos);
    std::string tag = svg.substr(i + 1, end - i - 1);
    i = end + 1;
    INFO("tag: <" << tag << ">");
    REQUIRE(tag.find('<') == std::string::npos);
    if (tag[0] == '/') {
      REQUIRE_FALSE(open.empty());
      REQUIRE(elements[open.back()].name == tag.substr(1));
      open.pop_back();
      root_closed = open.empty();
      continue;
    }
    const bool self_closing = tag.back() == '/';
    if (self_closing) tag.pop_back();
    Element element;
    if (!open.empty()) element.parent = open.back();
    std::size_t k = tag.find_first_of(" \n");
    element.name = tag.substr(0, k);
    while (k < tag.size()) {
      k = tag.find_first_not_of(" \n", k);
      if (k == std::string::npos) break;
      const std::size_t equals = tag.find("=\"", k);
      REQUIRE(equals != std::string::npos);
      const std::size_t close = tag.find('"', equals + 2);
      REQUIRE(close != std::string::npos);
      const std::string value = tag.substr(equals + 2, close - equals - 2);
      REQUIRE(entities_ok(value));
      REQUIRE(element.attributes.emplace(tag.substr(k, equals - k), value).second);
      k = close + 1;
    }
    elements.push_back(std::move(element));
    if (self_closing)
      root_closed = open.empty();
    else
      open.push_back(elements.size() - 1);
  }
  REQUIRE(open.empty());
  REQUIRE(root_closed);
  return elements;
}

// A well-formed picture: starts with <svg, ends with </svg>, and parses.
std::vector<Element> parse_document(const std::string& svg) {
  REQUIRE(svg.rfind("<svg ", 0) == 0);
  REQUIRE(svg.size() > 7);
  REQUIRE(svg.substr(svg.size() - 7) == "</svg>\n");
  REQUIRE(svg.find("nan") == std::string::npos);
  REQUIRE(svg.find("inf") == std::string::npos);
  auto elements = parse(svg);
  REQUIRE(elements.front().name == "svg");
  return elements;
}

// An attribute as it applies to the element: its own, or the nearest ancestor's.
std::string inherited(const std::vector<Element>& elements, std::size_t k,
                      const std::string& name) {
  for (std::optional<std::size_t> at = k; at; at = elements[*at].parent) {
    const auto found = elements[*at].attributes.find(name);
    if (found != elements[*at].attributes.end()) return found->second;
  }
  return "";
}

bool in_group(const std::vector<Element>& elements, std::size_t k, const std::string& group) {
  for (std::optional<std::size_t> at = elements[k].parent; at; at = elements[*at].parent)
    if (elements[*at].name == "g" && elements[*at].attributes.count("class") &&
        elements[*at].attributes.at("class") == group)
      return true;
  return false;
}

struct Xy {
  double x, y;
  friend bool operator<(const Xy& a, const Xy& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }
  friend bool operator==(const Xy&, const Xy&) = default;
};

// Absolute M/L points of a path (render_svg's triangles and edges use no other commands).
std::vector<Xy> path_points(const std::string& d) {
  std::vector<Xy> points;
  const char* at = d.c_str();
  while (*at) {
    if (*at == 'M' || *at == 'L') {
      char* end = nullptr;
      const double x = std::strtod(at + 1, &end);
      REQUIRE(end != at + 1);
      at = end;
      const double y = std::strtod(at, &end);
      REQUIRE(end != at);
      at = end;
      points.push_back({x, y});
    } else {
      REQUIRE((*at == 'Z' || *at == ' '));
      ++at;
    }
  }
  return points;
}

// Centres of the vertex dots, in vertex order.
std::vector<Xy> vertex_dots(const std::vector<Element>& elements) {
  std::vector<Xy> dots;
  for (std::size_t k = 0; k < elements.size(); ++k)
    if (elements[k].name == "circle" && in_group(elements, k, "vertices"))
      dots.push_back(
          {std::stod(elements[k].attributes.at("cx")), std::stod(elements[k].attributes.at("cy"))});
  return dots;
}

std::vector<std::string> texts_in(const std::vector<Element>& elements, const std::string& group) {
  std::vector<std::string> texts;
  for (std::size_t k = 0; k < elements.size(); ++k)
    if (elements[k].name == "text" && in_group(elements, k, group))
      texts.push_back(elements[k].text);
  return texts;
}

// The caption's lines joined by spaces (so a phrase wrapped across two lines is still found).
std::string caption(const std::vector<Element>& elements) {
  std::string joined;
  for (const std::string& line : texts_in(elements, "caption")) joined += line + ' ';
  return joined;
}

std::size_t count_of(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1))
    ++count;
  return count;
}

Input unit_square() { return Input{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {}, {}}; }

// The square split by its diagonal 0–2: triangle 0 below it (lower right), 1 above (upper left).
Mesh split_square() { return Mesh{unit_square().points, {{0, 1, 2}, {0, 2, 3}}, {}}; }

// Kettner et al.'s configuration: a grid of ulp steps around (0.5, 0.5) and two far points on
// the same diagonal.
Input kettner() {
  Input input;
  const double ulp = std::ldexp(1.0, -53);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) input.points.push_back({0.5 + i * ulp, 0.5 + j * ulp});
  input.points.push_back({12, 12});
  input.points.push_back({24, 24});
  return input;
}

}  // namespace

TEST_CASE("svg: every picture is a document with balanced tags", "[svg]") {
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double huge = std::numeric_limits<double>::max();
  Input everything = unit_square();
  everything.segments = {{0, 1}, {1, 2}};
  everything.holes = {{0.25, 0.75}};
  Mesh steiner = split_square();
  steiner.vertices.push_back({0.5, 0.5});
  steiner.segments = {{0, 1}};
  const std::vector<SvgHighlight> highlights = {
      {{0}, {1, 4}, {{0, 2}}, "delaunay: edge"}, {{1}, {3}, {}, ""}, {{}, {}, {{1, 3}}, "edge"}};
  struct Case {
    const char* name;
    Input input;
    std::optional<Mesh> mesh;
  };
  const std::vector<Case> cases = {
      {"empty", {}, std::nullopt},
      {"empty with an empty mesh", {}, Mesh{}},
      {"one point", Input{{{3, 4}}, {}, {}}, std::nullopt},
      {"all equal", Input{{{7, 7}, {7, 7}, {7, 7}}, {}, {}}, std::nullopt},
      {"collinear", Input{{{0, 0}, {1, 1}, {2, 2}, {3, 3}}, {}, {}}, std::nullopt},
      {"vertical", Input{{{5, 0}, {5, 1}, {5, 9}}, {}, {}}, std::nullopt},
      {"everything", everything, steiner},
      {"subnormal", Input{{{0, 0}, {tiny, 0}, {0, 3 * tiny}}, {}, {}},
       Mesh{{{0, 0}, {tiny, 0}, {0, 3 * tiny}}, {{0, 1, 2}}, {}}},
      {"extremes", Input{{{-huge, -huge}, {huge, -huge}, {0, huge}}, {}, {}}, std::nullopt},
      {"non-finite", Input{{{0, 0}, {NAN, 1}, {1, INFINITY}, {1, 1}}, {}, {}}, std::nullopt},
  };
  for (const Case& c : cases) {
    for (const SvgLayout layout : {SvgLayout::automatic, SvgLayout::exact, SvgLayout::rank}) {
      INFO(c.name << ", layout " << static_cast<int>(layout));
      SvgOptions options;
      options.title = c.name;
      options.layout = layout;
      const std::string svg = render_svg(c.input, c.mesh ? &*c.mesh : nullptr, highlights, options);
      const auto elements = parse_document(svg);
      // A dark dot for every finite input point (Steiner points are hollow), inside the canvas.
      const std::vector<Point>& vertices = c.input.points;
      const auto finite = std::count_if(vertices.begin(), vertices.end(), [](const Point& p) {
        return std::isfinite(p.x) && std::isfinite(p.y);
      });
      const std::vector<Xy> dots = vertex_dots(elements);
      CHECK(dots.size() == static_cast<std::size_t>(finite));
      const double width = std::stod(elements[0].attributes.at("width"));
      const double height = std::stod(elements[0].attributes.at("height"));
      for (const Xy& dot : dots) {
        CHECK((dot.x >= 0 && dot.x <= width && dot.y >= 0 && dot.y <= height));
      }
      if (finite < static_cast<std::ptrdiff_t>(vertices.size()))
        CHECK(caption(elements).find(std::to_string(vertices.size() - finite) +
                                     " points not finite") != std::string::npos);
    }
  }
}

TEST_CASE("svg: a highlighted triangle is filled in its colour, the others are not", "[svg]") {
  const Input input = unit_square();
  const Mesh mesh = split_square();
  const std::string svg = render_svg(input, &mesh, {{{1}, {}, {}, "delaunay: triangle 2"}}, {});
  const auto elements = parse_document(svg);

  std::string colour;
  for (const Element& e : elements)
    if (e.name == "rect" && e.attributes.count("class") && e.attributes.at("class") == "swatch")
      colour = e.attributes.at("fill");
  REQUIRE_FALSE(colour.empty());
  REQUIRE(texts_in(elements, "legend") == std::vector<std::string>{"delaunay: triangle 2"});

  // Paths filled with the colour: exactly one, the upper-left triangle 1. On screen y grows
  // downward, so its corners are two on the left edge and two on the top edge.
  std::size_t filled = 0, plain = 0;
  for (std::size_t k = 0; k < elements.size(); ++k) {
    if (elements[k].name != "path") continue;
    const std::string fill = inherited(elements, k, "fill");
    const std::vector<Xy> points = path_points(elements[k].attributes.at("d"));
    if (fill == colour) {
      ++filled;
      REQUIRE(points.size() == 3);
      const auto [left, right] = std::minmax({points[0].x, points[1].x, points[2].x});
      const auto [top, bottom] = std::minmax({points[0].y, points[1].y, points[2].y});
      CHECK(right > left);
      CHECK(bottom > top);
      CHECK(std::count_if(points.begin(), points.end(), [&](Xy p) { return p.x == left; }) == 2);
      CHECK(std::count_if(points.begin(), points.end(), [&](Xy p) { return p.y == top; }) == 2);
      CHECK(elements[k].text.empty());
    } else if (in_group(elements, k, "triangles")) {
      // Plain triangles: light outline, no fill, never the highlight colour.
      CHECK(fill == "none");
      CHECK(inherited(elements, k, "stroke") != colour);
      plain += points.size() / 3;
    }
  }
  CHECK(filled == 1);
  CHECK(plain == 2);

  // Without the highlight nothing has the colour.
  const std::string unhighlighted = render_svg(input, &mesh, {}, {});
  CHECK(unhighlighted.find(colour) == std::string::npos);
}

TEST_CASE("svg: named edges are thick, named vertices ringed, each highlight its colour", "[svg]") {
  const Input input = unit_square();
  const Mesh mesh = split_square();
  const std::string svg =
      render_svg(input, &mesh, {{{}, {}, {{0, 2}}, "an edge"}, {{}, {3}, {}, "a vertex"}}, {});
  const auto elements = parse_document(svg);
  std::vector<std::string> swatches;
  for (const Element& e : elements)
    if (e.name == "rect" && e.attributes.count("class"))
      swatches.push_back(e.attributes.at("fill"));
  REQUIRE(swatches.size() == 2);
  CHECK(swatches[0] != swatches[1]);
  const std::vector<Xy> dots = vertex_dots(elements);
  REQUIRE(dots.size() == 4);

  std::size_t edges = 0, rings = 0;
  for (std::size_t k = 0; k < elements.size(); ++k) {
    if (!in_group(elements, k, "highlight")) continue;
    if (elements[k].name == "path") {
      ++edges;
      CHECK(inherited(elements, k, "stroke") == swatches[0]);
      CHECK(std::stod(inherited(elements, k, "stroke-width")) >= 3);
      std::vector<Xy> ends = path_points(elements[k].attributes.at("d"));
      std::sort(ends.begin(), ends.end());
      std::vector<Xy> expected = {dots[0], dots[2]};
      std::sort(expected.begin(), expected.end());
      CHECK(ends == expected);
    } else if (elements[k].name == "circle") {
      ++rings;
      CHECK(inherited(elements, k, "stroke") == swatches[1]);
      CHECK(inherited(elements, k, "fill") == "none");
      CHECK(Xy{std::stod(elements[k].attributes.at("cx")),
               std::stod(elements[k].attributes.at("cy"))} == dots[3]);
    }
  }
  CHECK(edges == 1);
  CHECK(rings == 1);
}

TEST_CASE("svg: text is escaped everywhere", "[svg]") {
  const Input input = unit_square();
  const Mesh mesh = split_square();
  SvgOptions options;
  options.title = "a<b & \"c\" >d";
  options.notes = {"note <i>&amp;</i>", std::string("bad bytes \x01\xff end")};
  const std::string svg = render_svg(input, &mesh, {{{0}, {1}, {{0, 1}}, "x<y&z \"q\""}}, options);
  const auto elements = parse_document(svg);  // fails on a raw '<' or a bare '&'
  CHECK(count_of(svg, "a&lt;b &amp; &quot;c&quot; &gt;d") == 2);  // <title> and the heading
  CHECK(svg.find("x&lt;y&amp;z &quot;q&quot;") != std::string::npos);
  CHECK(svg.find("note &lt;i&gt;&amp;amp;&lt;/i&gt;") != std::string::npos);
  CHECK(svg.find('\x01') == std::string::npos);
  CHECK(svg.find("bad bytes  \xEF\xBF\xBD end") != std::string::npos);
  CHECK(svg.find("<i>") == std::string::npos);
}

TEST_CASE("svg: automatic layout is exact for a square and rank for ulp-near points", "[svg]") {
  const std::string rank_caption =
      "layout: rank of coordinates \xE2\x80\x94 order kept, distances not";
  {
    const auto elements = parse_document(render_svg(unit_square(), nullptr, {}, {}));
    CHECK(caption(elements).find("layout: exact coordinates") != std::string::npos);
    // Exact and uniformly scaled: the square is drawn square.
    const std::vector<Xy> dots = vertex_dots(elements);
    REQUIRE(dots.size() == 4);
    CHECK(dots[1].x - dots[0].x == Approx(dots[0].y - dots[3].y));
  }
  const Input input = kettner();
  {
    const auto elements = parse_document(render_svg(input, nullptr, {}, {}));
    INFO(caption(elements));
    CHECK(caption(elements).find(rank_caption) != std::string::npos);
    // Rank keeps the order of every coordinate, and draws all nine grid points apart.
    const std::vector<Xy> dots = vertex_dots(elements);
    REQUIRE(dots.size() == input.points.size());
    for (std::size_t a = 0; a < dots.size(); ++a)
      for (std::size_t b = 0; b < dots.size(); ++b) {
        const Point &p = input.points[a], &q = input.points[b];
        if (p.x < q.x) CHECK(dots[a].x < dots[b].x);
        if (p.y < q.y) CHECK(dots[a].y > dots[b].y);  // y flips
        if (a != b) CHECK_FALSE(dots[a] == dots[b]);
      }
  }
  {
    // Asked for, the exact layout draws the grid as one spot and says so.
    SvgOptions options;
    options.layout = SvgLayout::exact;
    const auto elements = parse_document(render_svg(input, nullptr, {}, options));
    CHECK(caption(elements).find("9 distinct points share a pixel") != std::string::npos);
    CHECK(caption(elements).find(rank_caption) == std::string::npos);
  }
}

TEST_CASE("svg: points at a large offset or extreme magnitude draw apart, in proportion", "[svg]") {
  const double tiny = std::numeric_limits<double>::denorm_min();
  for (const auto& [offset, step] : std::vector<std::pair<double, double>>{{1e15, 0.125},
                                                                           {1e15, 1},
                                                                           {-3e17, 64},
                                                                           {0, 1e-300},
                                                                           {0, tiny},
                                                                           {1e300, 1e290},
                                                                           {0, 1e300}}) {
    INFO("offset " << offset << ", step " << step);
    // An L of three points, legs of 4 and 2 steps: exactly representable for each pair above.
    const Input input{
        {{offset, offset}, {offset + 4 * step, offset}, {offset, offset + 2 * step}}, {}, {}};
    const auto elements = parse_document(render_svg(input, nullptr, {}, {}));
    CHECK(caption(elements).find("layout: exact coordinates") != std::string::npos);
    const std::vector<Xy> dots = vertex_dots(elements);
    REQUIRE(dots.size() == 3);
    CHECK(dots[0].y == Approx(dots[1].y));
    CHECK(dots[0].x == Approx(dots[2].x));
    const double horizontal = dots[1].x - dots[0].x, vertical = dots[0].y - dots[2].y;
    CHECK(horizontal > 100);
    CHECK(horizontal == Approx(2 * vertical).epsilon(0.01));
  }
}

TEST_CASE("svg: out-of-range indices are skipped, reported, and do not crash", "[svg]") {
  const Input input = unit_square();
  Mesh mesh = split_square();
  mesh.triangles.push_back({0, 1, 99});  // corner past the vertices
  mesh.triangles.push_back({0xFFFFFFFFu, 0xFFFFFFFFu, 2});
  mesh.segments = {{0, 77}, {1, 2}};
  Input with_segments = input;
  with_segments.segments = {{0, 40}, {2, 3}};
  const std::vector<SvgHighlight> highlights = {
      {{0, 2, 3, 1000, 0xFFFFFFFFu}, {4, 0xFFFFFFFFu, 2}, {{0, 99}, {1, 3}}, "broken"}};
  const std::string svg = render_svg(with_segments, &mesh, highlights, {});
  const auto elements = parse_document(svg);

  std::size_t plain = 0, filled = 0, edges = 0, rings = 0;
  for (std::size_t k = 0; k < elements.size(); ++k) {
    if (elements[k].name == "path" && in_group(elements, k, "triangles"))
      plain += path_points(elements[k].attributes.at("d")).size() / 3;
    if (in_group(elements, k, "highlight")) {
      if (elements[k].name == "circle") ++rings;
      if (elements[k].name == "path") {
        const std::size_t corners = path_points(elements[k].attributes.at("d")).size();
        ++(corners == 3 ? filled : edges);
      }
    }
  }
  CHECK(plain == 2);
  CHECK(filled == 1);
  CHECK(edges == 1);
  CHECK(rings == 1);
  CHECK(caption(elements).find("2 triangles not drawn") != std::string::npos);
  const auto legend = texts_in(elements, "legend");
  REQUIRE(legend.size() == 1);
  CHECK(legend[0] == "broken (7 indices out of range, not drawn)");

  // A highlight with no mesh at all names triangles that do not exist.
  const auto no_mesh = parse_document(render_svg(input, nullptr, {{{0}, {}, {}, "t"}}, {}));
  CHECK(texts_in(no_mesh, "legend") ==
        std::vector<std::string>{"t (1 index out of range, not drawn)"});
}

TEST_CASE("svg: empty input yields a valid document that says so", "[svg]") {
  const auto elements = parse_document(render_svg({}, nullptr, {}, {}));
  CHECK(caption(elements).find("input: 0 points, 0 segments, 0 holes") != std::string::npos);
  CHECK(vertex_dots(elements).empty());
  bool said = false;
  for (const Element& e : elements) said = said || (e.name == "text" && e.text == "(no points)");
  CHECK(said);
}

TEST_CASE("svg: vertex labels use index_base, join duplicates, and only when few", "[svg]") {
  Input input = unit_square();
  input.points.push_back({1, 0});  // a duplicate of point 1
  SvgOptions options;
  options.index_base = 1;
  CHECK(texts_in(parse_document(render_svg(input, nullptr, {}, options)), "labels") ==
        std::vector<std::string>{"1", "4", "2,5", "3"});
  options.index_base = 0;
  CHECK(texts_in(parse_document(render_svg(input, nullptr, {}, options)), "labels") ==
        std::vector<std::string>{"0", "3", "1,4", "2"});
  options.label_vertices = false;
  CHECK(texts_in(parse_document(render_svg(input, nullptr, {}, options)), "labels").empty());

  // Highlight tooltips number triangles and vertices in the same base.
  const Mesh mesh = split_square();
  options.index_base = 1;
  const std::string svg = render_svg(unit_square(), &mesh, {{{1}, {3}, {}, "h"}}, options);
  CHECK(svg.find("triangle 2: vertices 1, 3, 4") != std::string::npos);
  CHECK(svg.find("vertex 4 ") != std::string::npos);

  Input many;
  for (int k = 0; k < 61; ++k) many.points.push_back({double(k % 8), double(k / 8)});
  CHECK(texts_in(parse_document(render_svg(many, nullptr, {}, {})), "labels").empty());
  many.points.pop_back();
  CHECK(texts_in(parse_document(render_svg(many, nullptr, {}, {})), "labels").size() == 60);
}

TEST_CASE("svg: a large mesh is lines only, about 50 bytes a triangle", "[svg]") {
  constexpr uint32_t n = 101;  // 100 × 100 squares, 20000 triangles
  Input input;
  for (uint32_t j = 0; j < n; ++j)
    for (uint32_t i = 0; i < n; ++i) input.points.push_back({double(i), double(j)});
  Mesh mesh{input.points, {}, {}};
  for (uint32_t j = 0; j + 1 < n; ++j)
    for (uint32_t i = 0; i + 1 < n; ++i) {
      const uint32_t a = j * n + i;
      mesh.triangles.push_back({a, a + 1, a + n + 1});
      mesh.triangles.push_back({a, a + n + 1, a + n});
    }
  SvgHighlight every;  // every triangle highlighted: tooltips must stop after a few thousand
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t) every.triangles.push_back(t);
  every.label = "all";
  const std::string plain = render_svg(input, &mesh, {}, {});
  const std::string highlighted = render_svg(input, &mesh, {every}, {});
  INFO("bytes: " << plain.size() << " plain, " << highlighted.size() << " highlighted");
  CHECK(plain.size() < 60 * mesh.triangles.size());
  CHECK(highlighted.size() < 100 * mesh.triangles.size() * 2);
  CHECK(count_of(highlighted, "<title>") <= 3000);
  const auto elements = parse_document(highlighted);
  CHECK(vertex_dots(elements).empty());
  CHECK(texts_in(elements, "labels").empty());
  std::size_t filled = 0;
  for (std::size_t k = 0; k < elements.size(); ++k)
    if (elements[k].name == "path" && in_group(elements, k, "highlight"))
      filled += path_points(elements[k].attributes.at("d")).size() / 3;
  CHECK(filled == mesh.triangles.size());
}

TEST_CASE("svg: the caption has the title, the counts, the layout and the notes", "[svg]") {
  Input input = unit_square();
  input.segments = {{0, 1}};
  input.holes = {{0.5, 0.5}};
  const Mesh mesh = split_square();
  SvgOptions options;
  options.title = "dnc on square";
  options.notes = {"shrunk from 812 points", "seed 7"};
  const auto elements = parse_document(render_svg(input, &mesh, {}, options));
  CHECK(texts_in(elements, "title") == std::vector<std::string>{"dnc on square"});
  const std::string text = caption(elements);
  CHECK(
      text.find("input: 4 points, 1 segment, 1 hole; mesh: 4 vertices, 2 triangles, 0 segments") !=
      std::string::npos);
  CHECK(text.find("layout: exact coordinates, scaled to fit; x from 0 to 1, y from 0 to 1") !=
        std::string::npos);
  CHECK(text.find(" shrunk from 812 points seed 7 ") != std::string::npos);
  std::size_t crosses = 0, segments = 0;
  for (std::size_t k = 0; k < elements.size(); ++k) {
    crosses += elements[k].name == "path" && in_group(elements, k, "holes");
    segments += elements[k].name == "path" && in_group(elements, k, "segments");
  }
  CHECK(crosses == 1);
  CHECK(segments == 1);
}

TEST_CASE("svg: xml_escape escapes markup and keeps newlines only when asked", "[svg]") {
  CHECK(circumspect::xml_escape("a<b & \"c\">") == "a&lt;b &amp; &quot;c&quot;&gt;");
  CHECK(circumspect::xml_escape("one\ntwo\x01") == "one two ");
  CHECK(circumspect::xml_escape("one\ntwo\tthree", true) == "one\ntwo\tthree");
  CHECK(circumspect::xml_escape("bad \xff byte") == "bad \xEF\xBF\xBD byte");
}
