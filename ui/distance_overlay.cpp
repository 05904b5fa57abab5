#include "ui/distance_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace attache::ui {

namespace {
const Rgba kRed(0.90f, 0.12f, 0.10f, 1.0f);
const Rgba kOrange(0.98f, 0.55f, 0.08f, 1.0f);
const Rgba kYellow(0.95f, 0.85f, 0.15f, 1.0f);
const Rgba kGreen(0.15f, 0.80f, 0.25f, 1.0f);
constexpr float kDotScale = 2.2f;           // end dots relative to the line width
constexpr int kDistanceLabelPriority = 10;  // above scene labels (priority 0)
constexpr double kSameLabelRadius = 0.10;   // [m] equal labels this close are shown once
}  // namespace

Rgba distance_color(double distance, const DistanceStyle& style) {
  if (distance < style.safety_distance) return kRed;
  if (distance >= style.warning_distance) return kGreen;
  const double span = std::max(style.warning_distance - style.safety_distance, 1e-12);
  const auto t = static_cast<float>((distance - style.safety_distance) / span);
  return kOrange + (kYellow - kOrange) * t;
}

std::string format_distance(double metres) {
  char buf[32];
  const double d = std::abs(metres);
  if (d == 0.0) return "0 mm";
  if (d < 0.01) {
    std::snprintf(buf, sizeof buf, "%.2g mm", metres * 1e3);
    if (d >= 0.001) std::snprintf(buf, sizeof buf, "%.1f mm", metres * 1e3);
  } else if (d < 1.0) {
    std::snprintf(buf, sizeof buf, d < 0.1 ? "%.2f cm" : "%.1f cm", metres * 1e2);
  } else {
    std::snprintf(buf, sizeof buf, "%.3f m", metres);
  }
  return buf;
}

double min_distance(const std::vector<DistanceSegment>& segments) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : segments) best = std::min(best, s.distance);
  return best;
}

void add_distance_overlay(const std::vector<DistanceSegment>& segments, const DistanceStyle& style,
                          FrameContent& out) {
  std::vector<const DistanceSegment*> order;
  order.reserve(segments.size());
  for (const auto& s : segments) order.push_back(&s);
  std::stable_sort(
      order.begin(), order.end(),
      [](const DistanceSegment* x, const DistanceSegment* y) { return x->distance < y->distance; });
  if (style.max_lines > 0 && order.size() > style.max_lines) order.resize(style.max_lines);
  std::size_t labelled = 0;
  for (const DistanceSegment* s : order) {
    const Rgba c = distance_color(s->distance, style);
    LineSegment line;
    line.a_W = s->p_W_a;
    line.b_W = s->p_W_b;
    line.rgba = c;
    line.width_px = style.width_px;
    out.lines.push_back(line);
    for (const Vec3* p : {&s->p_W_a, &s->p_W_b}) {
      LineSegment dot;
      dot.a_W = dot.b_W = *p;
      dot.rgba = c;
      dot.width_px = style.width_px * kDotScale;
      out.lines.push_back(dot);
    }
    const bool closest = s == order.front();
    const Vec3 anchor_W = 0.5 * (s->p_W_a + s->p_W_b);
    // Both fingers to the same wall: one label says it.
    const bool repeated =
        std::any_of(out.labels.end() - long(labelled), out.labels.end(), [&](const TextLabel& l) {
          return l.text == format_distance(s->distance) &&
                 (l.anchor_W - anchor_W).norm() < kSameLabelRadius;
        });
    if (style.labels && labelled < style.max_labels && !repeated &&
        (closest || s->distance < style.warning_distance)) {
      TextLabel label;
      label.anchor_W = anchor_W;
      label.text = format_distance(s->distance);
      label.text_rgba = c;
      // Above object and place names; the closest pair first. Only the closest one insists on
      // being shown when the view is crowded.
      label.priority = kDistanceLabelPriority + int(style.max_labels - labelled);
      label.optional = !closest;
      out.labels.push_back(label);
      ++labelled;
    }
  }
}

}  // namespace attache::ui
