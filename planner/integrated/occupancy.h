#pragma once
// Geometric knowledge for the symbolic heuristic (beyond the paper, its stated future work):
// which places are occupied in a scene, computed from the objects' geometry
// (planner/modules/place_occupancy.h), as (free ?p) facts for
// scenes/domains/manipulation_informed.pddl.

#include "core/scene.h"
#include "planner/symbolic/pddl_ast.h"

namespace attache::integrated {

/// Adds (free p) to problem.init for every place manipulation::free_places() calls free with
/// `safety_distance` (the modules' safety=; the module library's informed=1 derives the places
/// that can become free from the same function). Throws attache::Error (DataError) if the domain
/// has no `free` predicate (not the informed domain).
void add_free_facts(symbolic::Problem& problem, const symbolic::Domain& domain, const Scene& scene,
                    double safety_distance);

}  // namespace attache::integrated
