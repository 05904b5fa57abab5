#pragma once
// Which places are occupied in a scene, from the objects' geometry: the initial (free ?p) facts of
// scenes/domains/manipulation_informed.pddl (planner/integrated/occupancy.h writes them into a
// problem), and from them the places a put-down can ever use in that domain
// (ManipulationSession passes them to FailureMemo::set_freeable_places). One definition for both
// sides of the module boundary, like the domain encoding, so they cannot disagree.

#include <vector>

#include "core/scene.h"
#include "planner/modules/domain_encoding.h"

namespace attache::manipulation {

/// Height band above a place in which an object's footprint counts as standing on it [m].
inline constexpr double kOccupancyHeightBand = 0.05;

/// Per encoded place: true iff no movable's footprint (the xy bounding box of its mesh at its
/// initial pose, inflated by `safety_distance` — the one the modules plan with, which a
/// problem's safety= may set apart from the scene file's) covers the place's origin within the
/// height band.
std::vector<bool> free_places(const Scene& scene, const DomainEncoding& encoding,
                              double safety_distance);

}  // namespace attache::manipulation
