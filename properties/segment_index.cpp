#include "properties/segment_index.h"

#include <algorithm>
#include <cmath>

#include "oracle/exact_extra.h"

namespace circumspect::properties::detail {

double tolerance_reach(double m) { return std::ldexp(m, -38) + 0x1p-1058; }

bool in_widened_box(const Point& lo, const Point& hi, double m, const Point& p) {
  const double w = tolerance_reach(m);
  return lo.x - w <= p.x && p.x <= hi.x + w && lo.y - w <= p.y && p.y <= hi.y + w;
}

namespace {

constexpr uint32_t kLeafSize = 4;

}  // namespace

SegmentIndex::SegmentIndex(const Input& input, const FlatVector<uint32_t>& rep) : input_(&input) {
  const std::size_t n = input.points.size();
  boxes_.resize(input.segments.size());
  for (uint32_t s = 0; s < input.segments.size(); ++s) {
    auto [i, j] = input.segments[s];
    if (i >= n || j >= n || rep[i] == rep[j]) continue;
    const Point &a = input.points[i], &b = input.points[j];
    const double w = tolerance_reach(std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x),
                                               std::abs(b.y)}));
    boxes_[s] = {{std::min(a.x, b.x) - w, std::min(a.y, b.y) - w},
                 {std::max(a.x, b.x) + w, std::max(a.y, b.y) + w}};
    items_.push_back(s);
  }
  if (!items_.empty()) build(0, static_cast<uint32_t>(items_.size()));
}

// Splits at the median of the box centres along the wider axis of their spread.
uint32_t SegmentIndex::build(uint32_t begin, uint32_t end) {
  const uint32_t id = static_cast<uint32_t>(nodes_.size());
  nodes_.push_back({boxes_[items_[begin]], begin, end});
  Box box = boxes_[items_[begin]];
  Box centres{{INFINITY, INFINITY}, {-INFINITY, -INFINITY}};
  auto centre = [&](uint32_t s) {
    const Box& b = boxes_[s];
    return Point{b.lo.x / 2 + b.hi.x / 2, b.lo.y / 2 + b.hi.y / 2};
  };
  for (uint32_t k = begin; k < end; ++k) {
    const Box& b = boxes_[items_[k]];
    box.lo = {std::min(box.lo.x, b.lo.x), std::min(box.lo.y, b.lo.y)};
    box.hi = {std::max(box.hi.x, b.hi.x), std::max(box.hi.y, b.hi.y)};
    const Point c = centre(items_[k]);
    centres.lo = {std::min(centres.lo.x, c.x), std::min(centres.lo.y, c.y)};
    centres.hi = {std::max(centres.hi.x, c.x), std::max(centres.hi.y, c.y)};
  }
  nodes_[id].box = box;
  if (end - begin <= kLeafSize) return id;
  const bool by_x = centres.hi.x - centres.lo.x >= centres.hi.y - centres.lo.y;
  const uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(items_.begin() + begin, items_.begin() + mid, items_.begin() + end,
                   [&](uint32_t s, uint32_t t) {
                     return by_x ? centre(s).x < centre(t).x : centre(s).y < centre(t).y;
                   });
  const uint32_t left = build(begin, mid);
  const uint32_t right = build(mid, end);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

std::vector<uint32_t> SegmentIndex::near(const Point& p) const {
  std::vector<uint32_t> found;
  if (nodes_.empty()) return found;
  auto holds = [&](const Box& b) {
    return b.lo.x <= p.x && p.x <= b.hi.x && b.lo.y <= p.y && p.y <= b.hi.y;
  };
  std::vector<uint32_t> stack = {0};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if (!holds(node.box)) continue;
    if (node.left == UINT32_MAX) {
      for (uint32_t k = node.begin; k < node.end; ++k)
        if (holds(boxes_[items_[k]])) found.push_back(items_[k]);
    } else {
      stack.push_back(node.left);
      stack.push_back(node.right);
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

std::vector<uint32_t> SegmentIndex::within(const Point& p) const {
  std::vector<uint32_t> found = near(p);
  std::erase_if(found, [&](uint32_t s) {
    const auto [i, j] = input_->segments[s];
    return !oracle::within_tolerance(input_->points[i], input_->points[j], p);
  });
  return found;
}

}  // namespace circumspect::properties::detail
