#include "tests/planner/motion/support/static_certifier.h"

#include <utility>

#include "planner/motion/scene_bodies.h"

namespace attache::motion::testing {

StaticCertifier::StaticCertifier(const Scene& scene, const MotionBounds& bounds,
                                 const ClearanceWorld& world, double safety_distance)
    : model_(world.make_model(moving_pairs(static_pairs(scene), bounds), initial_geometry(scene))),
      certifier_(*model_, bounds, safety_distance) {}

StaticCertifierScene::StaticCertifierScene(Scene loaded)
    : scene(std::move(loaded)),
      bounds(*scene.robot),
      world(scene),
      static_certifier(scene, bounds, world, scene.options.safety_distance) {}

}  // namespace attache::motion::testing
