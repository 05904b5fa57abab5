#pragma once
// Distance lines (the paper's Fig. 3): closest-point segments between pairs of bodies,
// coloured by distance, optionally labelled. Takes plain segments so that it does not depend
// on the proximity engine that computes them.

#include <string>
#include <vector>

#include "ui/frame_content.h"

namespace attache::ui {

/// Closest points of one pair of bodies, in world.
struct DistanceSegment {
  std::string a, b;  ///< body names, e.g. "link_5" and "table2"
  Vec3 p_W_a = Vec3::Zero();
  Vec3 p_W_b = Vec3::Zero();
  double distance = 0;  ///< [m]; 0 = touching or intersecting
};

struct DistanceStyle {
  double safety_distance = 0.01;   ///< [m] below: red
  double warning_distance = 0.10;  ///< [m] above: green; in between: yellow to orange
  bool labels = false;
  /// Labels go to the pairs nearer than the warning distance, closest first, at most this many
  /// (the closest pair is always labelled); where labels would overlap, the farther pair's is
  /// left out. Keeps crowded views (the dexterity scene's boxes) readable.
  std::size_t max_labels = 4;
  /// Show only the n closest pairs (0 = all).
  std::size_t max_lines = 0;
  float width_px = 2.5f;
};

/// Colour of a distance line: red below the safety distance, then orange to yellow up to the
/// warning distance, green beyond.
Rgba distance_color(double distance, const DistanceStyle& style);

/// "0 mm", "7.4 mm", "3.25 cm", "1.207 m": three significant digits in a readable unit.
std::string format_distance(double metres);

/// Appends one line (with end dots) per segment, closest first when max_lines cuts the list,
/// and the labels `style` asks for (see DistanceStyle::max_labels).
void add_distance_overlay(const std::vector<DistanceSegment>& segments, const DistanceStyle& style,
                          FrameContent& out);

/// The smallest distance, or +infinity for an empty list.
double min_distance(const std::vector<DistanceSegment>& segments);

}  // namespace attache::ui
