#pragma once
// Operator goals: "Put <object> on <place>", i.e. the PDDL atom (on object place) of the
// manipulation domain (scenes/domains/manipulation.pddl).

#include <string>
#include <vector>

#include "core/scene.h"

namespace attache::ui {

struct Goal {
  std::string object;
  std::string place;

  /// "(on red_box table2_p1)"
  std::string atom() const;
  /// "Put red_box on table2_p1" ("in" for places that are holes).
  std::string label() const;
  bool operator==(const Goal& o) const { return object == o.object && place == o.place; }
};

/// The conjunction the planner gets: "(and (on a p) (on b q))"; a single goal stays bare.
/// Precondition: !goals.empty().
std::string goal_formula(const std::vector<Goal>& goals);

/// Adds `goal` to `goals` with the rules the Goals menu follows: an object has at most one
/// goal (a new one replaces the old), a place takes one object. Returns false (and leaves
/// `goals` unchanged) when the place is already another object's goal; `why` then says so.
bool add_goal(std::vector<Goal>& goals, const Goal& goal, std::string* why = nullptr);

/// Every goal the scene allows, object by object in scene order, places in scene order,
/// without the place an object already stands on.
std::vector<Goal> possible_goals(const Scene& scene);

}  // namespace attache::ui
