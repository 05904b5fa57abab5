#pragma once
// Finds the operators whose propositional precondition holds in a state, with a decision tree over
// atoms (the binary-variable version of Fast Downward's successor generator): a state descends
// only into the branches its atom values select, so the cost grows with the number of applicable
// operators and the tree depth, not with the number of operators.

#include <vector>

#include "planner/symbolic/state.h"
#include "planner/symbolic/task.h"

namespace attache::symbolic {

class SuccessorGenerator {
 public:
  explicit SuccessorGenerator(const GroundTask& task);

  /// Appends the ids of all operators whose pre_pos/pre_neg hold in `state` to `out`, in
  /// increasing id order within each tree leaf (deterministic). Runtime conditions (numeric,
  /// modules) are not checked. Thread-safe.
  void applicable(const StateView& state, std::vector<OperatorId>& out) const;

  int num_nodes() const { return static_cast<int>(nodes_.size()); }

 private:
  struct Node {
    AtomId atom = -1;
    std::int32_t if_true = -1;
    std::int32_t if_false = -1;
    std::int32_t dont_care = -1;
    std::int32_t ops_begin = 0;  ///< operators whose whole precondition is decided on the path
    std::int32_t ops_end = 0;
  };
  struct Cond {
    AtomId atom;
    bool value;
  };

  int build(std::vector<OperatorId>& ops, std::size_t begin, std::size_t end,
            std::vector<std::size_t>& pos);
  void visit(int node, const StateView& state, std::vector<OperatorId>& out) const;

  std::vector<std::vector<Cond>> conds_;  // only during construction
  std::vector<Node> nodes_;
  std::vector<OperatorId> leaf_ops_;
};

}  // namespace attache::symbolic
