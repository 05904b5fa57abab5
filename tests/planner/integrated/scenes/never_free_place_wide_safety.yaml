# Test scene (tests/planner/integrated): never_free_place with a safety distance wide enough that
# the target's footprint (standing 0.13 m behind goal_place, half a box width 0.03 m, inflated by
# the safety distance) covers goal_place. With this scene's own safety distance goal_place is
# neither free nor anybody's initial place, so the informed domain has no way to put the target
# there; with safety=0.01 (the base scene's) it is free again. Occupancy.TheFreeFactsUseTheModules
# SafetyDistance checks that the (free ...) facts follow the modules' safety=, not this file's.
name: never_free_place_wide_safety
extends: never_free_place.yaml

options:
  safety_distance: 0.11
  default_goal: "(on target goal_place)"
