#pragma once
// Geometric knowledge for the symbolic heuristic (beyond the paper, its stated future work):
// which places are occupied in a scene, computed from the objects' geometry, as (free ?p) facts
// for scenes/domains/manipulation_informed.pddl.

#include <vector>

#include "core/scene.h"
#include "planner/modules/domain_encoding.h"
#include "planner/symbolic/pddl_ast.h"

namespace attache::integrated {

/// Height band above a place in which an object's footprint counts as standing on it [m].
inline constexpr double kOccupancyHeightBand = 0.05;

/// Per encoded place: true iff no movable's footprint (the xy bounding box of its mesh at its
/// pose, inflated by the safety distance) covers the place's origin within the height band.
std::vector<bool> free_places(const Scene& scene, const manipulation::DomainEncoding& encoding);

/// Adds (free p) to problem.init for every free place. Throws attache::Error (DataError) if the
/// domain has no `free` predicate (not the informed domain).
void add_free_facts(symbolic::Problem& problem, const symbolic::Domain& domain, const Scene& scene);

}  // namespace attache::integrated
