#pragma once
// The part of a scene-level distance engine that does not depend on the narrow phase: which
// bodies and pairs a scene has, where the bodies are in a SceneState, the AABB broad phase, and
// how per-pair answers combine into the scene's minimum (exact / bounded / lower bound).
// Implementations (ours, FCL) supply the per-pair narrow phase only, so benchmarks compare
// narrow phases under an identical broad phase.

#include <memory>
#include <utility>
#include <vector>

#include "core/kinematics.h"
#include "proximity/distance_engine.h"

namespace attache::proximity {

class ScenePairEngine : public DistanceEngine {
 public:
  /// Scratch every implementation's workspace starts with.
  class BaseWorkspace : public Workspace {
   public:
    BaseWorkspace(const RobotModel& model, std::size_t bodies);
    KinematicsData kin;
    std::vector<Isometry3> X_WB;             ///< per body, valid after pose_bodies()
    std::vector<Aabb> box_W;                 ///< per body, world AABB
    std::vector<std::pair<int, int>> pairs;  ///< pair list when something is attached
    struct Candidate {
      int pair;
      double lower_bound;  ///< distance of the pair's world AABBs
    };
    std::vector<Candidate> order;
  };

  EngineKind kind() const override { return kind_; }
  const Scene& scene() const override { return *scene_; }
  const std::vector<Body>& bodies() const override { return bodies_; }
  std::vector<std::pair<int, int>> pairs(PairSet set, const SceneState& state) const override;

  void all_distances(const SceneState& state, PairSet set, double max_distance, Workspace& ws,
                     std::vector<PairDistance>& out) const override;
  MinimumDistance minimum_distance(const SceneState& state, PairSet set,
                                   const QueryRequest& request, Workspace& ws) const override;
  bool in_collision(const SceneState& state, PairSet set, Workspace& ws) const override;

 protected:
  ScenePairEngine(EngineKind kind, std::shared_ptr<const Scene> scene);

  const std::shared_ptr<const Scene>& scene_ptr() const { return scene_; }
  /// Collision mesh of `body` in the body's own frame.
  const TriangleMesh& body_mesh(int body) const;

  /// Narrow phase of one pair at the poses in ws.X_WB, following mesh_distance()'s contract for
  /// `request` (including its cutoff); points in world.
  virtual DistanceResult pair_distance(int pair_key, int a, int b, const QueryRequest& request,
                                       BaseWorkspace& ws) const = 0;
  /// True iff bodies a and b touch or interpenetrate at the poses in ws.X_WB.
  virtual bool pair_collide(int a, int b, BaseWorkspace& ws) const = 0;
  /// A key in [0, bodies()^2) unique per ordered pair (for per-pair workspace memory).
  int pair_key(int a, int b) const { return a * static_cast<int>(bodies_.size()) + b; }

 private:
  /// Fills ws.X_WB and ws.box_W for `state`.
  void pose_bodies(const SceneState& state, BaseWorkspace& ws) const;
  /// The pair list of `set` for `state` (precomputed when nothing is attached).
  const std::vector<std::pair<int, int>>& pair_list(PairSet set, const SceneState& state,
                                                    BaseWorkspace& ws) const;
  void build_pairs(PairSet set, int attached, std::vector<std::pair<int, int>>& out) const;
  /// Poses, then candidates with their AABB lower bounds, nearest first if `sorted`.
  const std::vector<std::pair<int, int>>& prepare(const SceneState& state, PairSet set,
                                                  BaseWorkspace& ws, bool sorted) const;

  EngineKind kind_;
  std::shared_ptr<const Scene> scene_;
  std::vector<Body> bodies_;
  std::vector<Aabb> box_local_;       ///< per body, in its own frame
  std::vector<int> link_body_;        ///< per robot link: body index or -1
  std::vector<int> movable_body_;     ///< per movable: body index
  std::vector<bool> grips_attached_;  ///< per body: a link the held object may touch
  std::vector<std::pair<int, int>> unattached_pairs_[3];  ///< per PairSet, nothing attached
};

}  // namespace attache::proximity
