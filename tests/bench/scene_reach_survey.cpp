// Reach survey of a scene: which grasps pick each movable from where it stands, and where each
// picked movable can then be put down. One motion planner (one roadmap) answers every query, so
// a whole scene is surveyed in about a minute, where `attache-cli move` rebuilds the roadmap for
// each pick/place. Used to lay out scenes/tables.yaml and the dexterity scenes (docs/scenes.md).
//
//   scene_reach_survey SCENE [--object O]... [--place P]... [--at O=P]... [--seed S]
//                            [--time-limit T]
//
// --at moves object O to place P before surveying (to check the intermediate states of class
// II/III problems). Output: one line per pick and per put-down, "ok" or the planner's status
// and message; exit 0.
#include <Eigen/Geometry>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/scene.h"
#include "core/scene_loader.h"
#include "planner/motion/motion_planner.h"
#include "planner/motion/proximity_clearance_world.h"

namespace {

using namespace attache;

struct Args {
  std::string scene;
  std::set<std::string> objects, places;
  std::vector<std::pair<std::string, std::string>> at;
  std::uint64_t seed = 1;
  double time_limit = 5.0;
  bool matrix = false;
};

[[noreturn]] void usage() {
  std::cerr << "usage: scene_reach_survey SCENE [--object O]... [--place P]... [--at O=P]... "
               "[--matrix] [--seed S] [--time-limit T]\n";
  std::exit(64);
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc) usage();
      return argv[++i];
    };
    if (s == "--object") {
      a.objects.insert(next());
    } else if (s == "--place") {
      a.places.insert(next());
    } else if (s == "--at") {
      const std::string v = next();
      const auto eq = v.find('=');
      if (eq == std::string::npos) usage();
      a.at.emplace_back(v.substr(0, eq), v.substr(eq + 1));
    } else if (s == "--matrix") {
      a.matrix = true;
    } else if (s == "--seed") {
      a.seed = std::stoull(next());
    } else if (s == "--time-limit") {
      a.time_limit = std::stod(next());
    } else if (!s.empty() && s[0] == '-') {
      usage();
    } else if (a.scene.empty()) {
      a.scene = s;
    } else {
      usage();
    }
  }
  if (a.scene.empty()) usage();
  return a;
}

std::string verdict(const motion::MotionResult& r) {
  return r.ok() ? std::string("ok")
                : std::string(motion::to_string(r.status)) + " (" + r.message + ")";
}

/// Far outside the scene (beyond the floor), where a movable is out of every query's way.
Isometry3 park(std::ptrdiff_t k) {
  constexpr double kAway = 10.0;
  return Isometry3(Eigen::Translation3d(kAway + static_cast<double>(k), kAway, 0.0));
}

/// For each surveyed object alone in the scene (the others parked away): the grasps that pick it
/// at every place. An object goes from A to B with grasp g (roughly) when g picks it at both.
int matrix(const Args& a, const Scene& scene, motion::MotionPlanner& planner,
           const motion::WorldState& start, const motion::QueryOptions& query) {
  for (int m = 0; m < static_cast<int>(scene.movables.size()); ++m) {
    const MovableObject& obj = scene.movables[m];
    if (!a.objects.empty() && !a.objects.count(obj.name)) continue;
    motion::WorldState alone = start;
    for (int k = 0; k < static_cast<int>(scene.movables.size()); ++k) {
      if (k != m) alone.X_WM[k] = park(k);
    }
    for (const Place& p : scene.places) {
      if (!a.places.empty() && !a.places.count(p.name)) continue;
      alone.X_WM[m] = p.X_WP;
      std::cout << obj.name << " @" << p.name << ":";
      for (const Grasp& g : obj.grasps) {
        const motion::MotionResult r = planner.plan_transit(alone, obj.name, g.name, query);
        if (r.ok()) std::cout << " " << g.name;
      }
      std::cout << "\n" << std::flush;
    }
  }
  return 0;
}

int run(const Args& a) {
  auto scene = std::make_shared<const Scene>(load_scene(a.scene));
  motion::PlannerOptions po;
  po.roadmap.seed = a.seed;
  motion::MotionPlanner planner(scene, motion::make_proximity_clearance_world(scene), po);
  planner.prepare();  // outside the per-query time limit
  motion::QueryOptions query;
  query.seed = a.seed;
  query.time_budget = a.time_limit;
  motion::WorldState start = planner.initial_state();
  for (const auto& [o, p] : a.at) {
    const MovableObject* m = scene->find_movable(o);
    const Place* place = scene->find_place(p);
    if (m != nullptr && p == "away") {
      start.X_WM[m - scene->movables.data()] = park(m - scene->movables.data());
      continue;
    }
    if (m == nullptr || place == nullptr) {
      std::cerr << "unknown object or place in --at " << o << "=" << p << "\n";
      return 64;
    }
    start.X_WM[m - scene->movables.data()] = place->X_WP;
  }
  if (a.matrix) return matrix(a, *scene, planner, start, query);
  // The place each movable stands on (within 1 mm), to skip putting it back where it is.
  const auto place_of = [&](const Isometry3& X) {
    for (const Place& p : scene->places) {
      if ((p.X_WP.translation() - X.translation()).norm() < 1e-3) return p.name;
    }
    return std::string("?");
  };
  const auto occupied = [&](const std::string& place, int except) {
    for (int k = 0; k < static_cast<int>(scene->movables.size()); ++k) {
      if (k != except && place_of(start.X_WM[k]) == place) return true;
    }
    return false;
  };
  for (int m = 0; m < static_cast<int>(scene->movables.size()); ++m) {
    const MovableObject& obj = scene->movables[m];
    if (!a.objects.empty() && !a.objects.count(obj.name)) continue;
    const std::string from = place_of(start.X_WM[m]);
    for (const Grasp& g : obj.grasps) {
      const motion::MotionResult pick = planner.plan_transit(start, obj.name, g.name, query);
      std::cout << obj.name << " " << g.name << " pick@" << from << ": " << verdict(pick) << "\n"
                << std::flush;
      if (!pick.ok()) continue;
      motion::WorldState held = start;
      held.q = pick.q_final;
      held.held = m;
      held.held_grasp = g.name;
      for (const Place& p : scene->places) {
        if (p.name == from || occupied(p.name, m)) continue;
        if (!a.places.empty() && !a.places.count(p.name)) continue;
        const motion::MotionResult put = planner.plan_transfer(held, p.name, query);
        std::cout << obj.name << " " << g.name << " place@" << p.name << ": " << verdict(put)
                  << "\n"
                  << std::flush;
      }
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse(argc, argv));
  } catch (const attache::Error& e) {
    std::cerr << "scene_reach_survey: " << e.what() << "\n";
    return 65;
  }
}
