#include "planner/symbolic/pair_filtered_heuristic.h"

namespace attache::symbolic {

double PairFilteredHeuristic::evaluate(const StateView& state, std::vector<OperatorId>* preferred) {
  const double h = inner_.evaluate(state, preferred);
  if (!(h < kInfinity)) {
    if (!armed_) {
      armed_ = true;
      dense_until_ = evaluations_ + kDenseWindow;
      pairs_ = std::make_unique<PairReachability>(task_);
    }
    return h;
  }
  if (!armed_ || pairs_->num_pairs() == 0) return h;
  ++evaluations_;
  const bool dense = evaluations_ <= dense_until_;
  if (!dense && evaluations_ % kSampleEvery != 0) return h;
  ++checks_;
  if (pairs_->goal_reachable(state)) return h;
  ++pruned_;
  // A dead end FF missed: there are more of its kind nearby (its siblings, its subtree), so
  // check every state again for a while.
  dense_until_ = evaluations_ + kDenseWindow;
  return kInfinity;
}

}  // namespace attache::symbolic
