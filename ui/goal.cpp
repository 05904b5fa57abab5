#include "ui/goal.h"

#include <algorithm>
#include <cassert>

namespace attache::ui {

namespace {
// Places whose name says they are openings take objects "in" rather than "on".
bool is_hole(const std::string& place) { return place.find("hole") != std::string::npos; }
}  // namespace

std::string Goal::atom() const { return "(on " + object + " " + place + ")"; }

std::string Goal::label() const {
  return "Put " + object + (is_hole(place) ? " in " : " on ") + place;
}

std::string goal_formula(const std::vector<Goal>& goals) {
  assert(!goals.empty());
  if (goals.size() == 1) return goals.front().atom();
  std::string f = "(and";
  for (const auto& g : goals) f += " " + g.atom();
  return f + ")";
}

bool add_goal(std::vector<Goal>& goals, const Goal& goal, std::string* why) {
  for (const auto& g : goals) {
    if (g.place == goal.place && g.object != goal.object) {
      if (why) *why = goal.place + " is already the goal of " + g.object;
      return false;
    }
  }
  auto same_object = std::find_if(goals.begin(), goals.end(),
                                  [&](const Goal& g) { return g.object == goal.object; });
  if (same_object != goals.end()) {
    *same_object = goal;
  } else {
    goals.push_back(goal);
  }
  return true;
}

std::vector<Goal> possible_goals(const Scene& scene) {
  std::vector<Goal> out;
  for (const auto& m : scene.movables)
    for (const auto& p : scene.places)
      if (p.name != m.initial_place) out.push_back(Goal{m.name, p.name});
  return out;
}

}  // namespace attache::ui
