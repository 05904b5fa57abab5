#pragma once
// Scene-level proximity: distances between the robot's links, what it holds, the static
// environment and the movable objects of a Scene (paper §IV, Fig. 3's distance lines). One
// abstract interface, two implementations chosen at run time: ours (proximity/mesh_distance.h)
// and an FCL 0.7 reference (OBBRSS). Both share the body/pair model and the AABB broad phase
// (proximity/scene_bodies.h), so they differ only in the narrow phase.
//
// Model/Data split: an engine is immutable after construction and all its methods are const and
// thread-safe; everything a query writes lives in a Workspace, one per thread.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/scene.h"
#include "proximity/mesh_distance.h"

namespace attache::proximity {

enum class EngineKind { Ours, Fcl };

/// "ours" / "fcl".
const char* engine_name(EngineKind kind);
/// Inverse of engine_name(); nullopt for anything else.
std::optional<EngineKind> parse_engine_kind(const std::string& name);

enum class BodyKind { RobotLink, Static, Movable };

/// A rigid body with collision geometry. `index` is into RobotModel::links(), Scene::statics or
/// Scene::movables by `kind`. Links without collision geometry are not bodies.
struct Body {
  std::string name;
  BodyKind kind = BodyKind::Static;
  int index = -1;
};

/// Which body pairs a query covers.
enum class PairSet {
  /// Robot links and the held object against statics and the other movables.
  RobotEnvironment,
  /// RobotEnvironment plus robot self-pairs (non-adjacent links, and the held object against
  /// links other than the gripper it sits in): everything a configuration's validity depends on.
  Robot,
  /// Robot plus movable objects against statics and each other. Static–static pairs never
  /// change and are left out.
  All,
};

/// What changes between queries: the arm configuration, where the movable objects are and which
/// one (if any) is attached to the robot's tool link.
struct SceneState {
  Eigen::VectorXd q;                       ///< size robot dof
  std::vector<Isometry3> X_WO;             ///< per movable (index-aligned with Scene::movables)
  int attached = -1;                       ///< movable held by the tool link, -1 = none
  Isometry3 X_TO = Isometry3::Identity();  ///< held object in the tool link frame T

  /// The scene as loaded: q_initial, every movable at its file pose, nothing held.
  static SceneState initial(const Scene& scene);
};

/// One pair's exact distance. Points in world: p_W on body_a, q_W on body_b.
struct PairDistance {
  int body_a = -1, body_b = -1;  ///< indices into DistanceEngine::bodies()
  double distance = 0;
  Vec3 p_W = Vec3::Zero(), q_W = Vec3::Zero();
  bool intersecting = false;
};

/// Minimum over a pair set. `result` follows the QueryRequest contract of mesh_distance() for
/// the union of the pairs (exact minimum / bounded answer / certified lower bound L with
/// L <= min <= L + tolerance); body_a/body_b name the pair holding result's points (-1 if none).
struct MinimumDistance {
  DistanceResult result;
  int body_a = -1, body_b = -1;
  int pairs_total = 0;   ///< pairs in the set
  int pairs_tested = 0;  ///< pairs the narrow phase ran on (the rest culled by their AABBs)
};

class DistanceEngine {
 public:
  /// Per-thread query scratch (poses, boxes, narrow-phase memory). Made by make_workspace() of
  /// the engine that uses it; not thread-safe.
  class Workspace {
   public:
    virtual ~Workspace() = default;
  };

  virtual ~DistanceEngine() = default;

  virtual EngineKind kind() const = 0;
  virtual const Scene& scene() const = 0;
  /// Every body, robot links first, then statics, then movables.
  virtual const std::vector<Body>& bodies() const = 0;
  /// The pairs a query with `set` covers in `state` (depends on what is attached), each (a, b)
  /// with a robot-side body first. Throws nothing; precondition: state valid (see below).
  virtual std::vector<std::pair<int, int>> pairs(PairSet set, const SceneState& state) const = 0;

  virtual std::unique_ptr<Workspace> make_workspace() const = 0;

  /// Exact distance and closest points of every pair of `set` whose world AABBs are closer than
  /// `max_distance` (the others are culled and not reported), in pairs() order.
  /// Preconditions for every query: state.q.size() == dof, state.X_WO empty or one per movable,
  /// state.attached in [-1, movables), `ws` made by this engine. Thread-safe with distinct `ws`.
  virtual void all_distances(const SceneState& state, PairSet set, double max_distance,
                             Workspace& ws, std::vector<PairDistance>& out) const = 0;

  /// Minimum distance over `set` in the mode of `request` (Exact, Bounded, LowerBound; the
  /// request's cutoff is ignored). Pairs are visited nearest-AABB first and culled by the
  /// running bound.
  virtual MinimumDistance minimum_distance(const SceneState& state, PairSet set,
                                           const QueryRequest& request, Workspace& ws) const = 0;

  /// True iff some pair of `set` touches or interpenetrates.
  virtual bool in_collision(const SceneState& state, PairSet set, Workspace& ws) const = 0;

  /// Convenience overloads with a workspace made for the call (allocates).
  std::vector<PairDistance> all_distances(const SceneState& state, PairSet set,
                                          double max_distance) const;
  MinimumDistance minimum_distance(const SceneState& state, PairSet set,
                                   const QueryRequest& request) const;
};

struct EngineOptions {
  /// Ours: the narrow phase's options (cache on/off, leaf sizes).
  MeshDistanceOptions mesh;
};

/// The engine of `kind` for `scene`. The scene is shared read-only for the engine's lifetime.
/// Precondition: scene->robot non-null.
std::unique_ptr<DistanceEngine> make_distance_engine(EngineKind kind,
                                                     std::shared_ptr<const Scene> scene,
                                                     const EngineOptions& options = {});

}  // namespace attache::proximity
