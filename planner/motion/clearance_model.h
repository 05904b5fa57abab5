#pragma once
// The motion planner's only window on geometry: certified distance lower bounds for a fixed set
// of body pairs at a robot configuration. The proximity engine (proximity/) implements it through
// an adapter (planner/motion/proximity_clearance_world.h); tests and benchmarks may plug in others.
//
// Validity of a configuration and certification of straight edges need nothing but, per pair,
// a number η with η <= true distance — so that is all this interface promises.

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "core/mesh.h"

namespace attache::motion {

/// Which body of the scene a pair side refers to.
enum class BodyKind {
  Link,      ///< robot link, index into RobotModel::links(); moves with q
  Static,    ///< index into Scene::statics
  Movable,   ///< index into Scene::movables, standing still at the pose in GeometryState
  Attached,  ///< the held movable (GeometryState::attached), rigidly moving with its link
};

struct BodyId {
  BodyKind kind = BodyKind::Static;
  int index = -1;
  bool operator==(const BodyId& o) const { return kind == o.kind && index == o.index; }
  bool operator!=(const BodyId& o) const { return !(*this == o); }
};

struct BodyPair {
  BodyId a, b;
};

/// A movable object held rigidly by a robot link.
struct Attachment {
  int movable = -1;                        ///< index into Scene::movables (its mesh is used)
  int link = -1;                           ///< robot link it moves with (the tool link)
  Isometry3 X_LO = Isometry3::Identity();  ///< object frame O in the link frame L
};

/// Poses of everything that is not the robot: the movables' current poses (index = movable index;
/// the held one's entry is ignored) and the attachment, if any.
struct GeometryState {
  std::vector<Isometry3> X_WM;
  std::optional<Attachment> attached;
};

/// Per-thread evaluator of one ClearanceModel. Not thread-safe: give each thread its own
/// (ClearanceModel::new_query). Owns its scratch (kinematics, transforms); allocation-free after
/// construction in the implementations we ship.
class ClearanceQuery {
 public:
  virtual ~ClearanceQuery() = default;

  /// Moves the robot (and the attached object) to q. Precondition: q.size() == robot dof.
  virtual void set_configuration(const Eigen::VectorXd& q) = 0;

  /// Certified lower bound η on the distance of pair `i` at the current configuration:
  /// always η <= d (d = true distance, 0 if they intersect), and η >= min(d, want) - tolerance()
  /// — the implementation may stop refining once it has proven d >= want.
  /// Precondition: set_configuration() was called; i < model.num_pairs().
  virtual double lower_bound(std::size_t i, double want) = 0;

  /// A lower bound on pair `i`'s distance that needs no distance query (the implementation's
  /// first, cheapest test, e.g. of bounding spheres), with the promise that lower_bound(i, want)
  /// returns exactly this value, and changes no warm-start state, for every want at or below it.
  /// Lets a caller whose `want` is costly to compute (EdgeCertifier::clearance_for_motion's
  /// configuration-dependent motion bounds) settle the pairs that clear an upper bound of it
  /// first. Engines without such a test return -infinity (the default). Same preconditions.
  virtual double cheap_lower_bound(std::size_t i) {
    (void)i;
    return -std::numeric_limits<double>::infinity();
  }

  /// True only if pair `i` is proven closer than `d` at the current configuration (a real
  /// connecting segment shorter than d, contact, or containment); false proves nothing. One
  /// bounded "distance >= d?" question without the refinement lower_bound() adds below `want`,
  /// so a validity check that needs only the yes/no for a pair that fails is far cheaper this
  /// way. Engines without such proofs return false (the default). Same preconditions.
  virtual bool closer_than(std::size_t i, double d) {
    (void)i;
    (void)d;
    return false;
  }

  /// True iff every pair is at least `d` apart (early exit on the first pair that is not, and on
  /// pairs whose cheap bound already clears d). Same preconditions.
  virtual bool all_at_least(double d) = 0;

  /// Bound on how far below the true distance a lower_bound() answer may be (see above) [m].
  virtual double tolerance() const = 0;

  /// Drops warm-start state carried between calls (e.g. last separating directions), so the next
  /// answers depend only on the configuration, not on what this evaluator did before. Parallel
  /// loops call it per work item, so results do not depend on which thread took which item.
  virtual void reset_warm_start() {}
};

/// A fixed list of body pairs with the non-robot geometry frozen at creation. Immutable; all
/// methods are thread-safe. Created by a ClearanceWorld.
class ClearanceModel {
 public:
  virtual ~ClearanceModel() = default;
  virtual std::size_t num_pairs() const = 0;
  virtual const BodyPair& pair(std::size_t i) const = 0;
  /// A fresh evaluator; the caller owns it and keeps it on one thread. The model must outlive it.
  virtual std::unique_ptr<ClearanceQuery> new_query() const = 0;
};

/// Factory of ClearanceModels over one scene (robot, statics, movables). Immutable and
/// thread-safe; the scene it was made for must outlive it and every model it makes.
class ClearanceWorld {
 public:
  virtual ~ClearanceWorld() = default;
  /// A model over exactly `pairs`, with movable poses and attachment taken from `state` (copied).
  /// Preconditions: every BodyId is valid for the scene; Attached appears only if
  /// state.attached is set; Movable indices have an entry in state.X_WM.
  virtual std::unique_ptr<ClearanceModel> make_model(std::vector<BodyPair> pairs,
                                                     const GeometryState& state) const = 0;
  /// Builds now what the world would otherwise build on first use inside a query (our engine:
  /// the distance meshes' decomposition trees and hulls), so that later queries run at their
  /// steady cost. Stops early when `should_stop` says so (what is not built stays lazy, answers
  /// are the same). Optional (the default does nothing); idempotent; thread-safe like the rest.
  virtual void precompute(const std::function<bool()>& should_stop) const { (void)should_stop; }
};

}  // namespace attache::motion
