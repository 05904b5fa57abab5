#include "planner/symbolic/successor_generator.h"

#include <algorithm>

namespace attache::symbolic {

SuccessorGenerator::SuccessorGenerator(const GroundTask& task) {
  const int n = task.num_operators();
  conds_.resize(n);
  for (OperatorId o = 0; o < n; ++o) {
    const GroundOperator& op = task.operators[o];
    auto& c = conds_[o];
    for (AtomId a : op.pre_pos) c.push_back({a, true});
    for (AtomId a : op.pre_neg) c.push_back({a, false});
    std::sort(c.begin(), c.end(), [](const Cond& x, const Cond& y) { return x.atom < y.atom; });
  }
  std::vector<OperatorId> ops(n);
  for (OperatorId o = 0; o < n; ++o) ops[o] = o;
  std::vector<std::size_t> pos(n, 0);
  nodes_.reserve(std::size_t(n) + 1);
  build(ops, 0, ops.size(), pos);
  if (nodes_.empty()) nodes_.push_back(Node{});
  conds_.clear();
  conds_.shrink_to_fit();
}

// Builds the subtree for ops[begin, end), where pos[o] is how many of o's conditions the path has
// decided. Returns the node index or -1 for an empty set.
int SuccessorGenerator::build(std::vector<OperatorId>& ops, std::size_t begin, std::size_t end,
                              std::vector<std::size_t>& pos) {
  if (begin == end) return -1;
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(Node{});
  // Operators with nothing left to test are applicable at this node.
  auto mid = std::stable_partition(ops.begin() + begin, ops.begin() + end,
                                   [&](OperatorId o) { return pos[o] == conds_[o].size(); });
  const std::size_t first_open = mid - ops.begin();
  nodes_[index].ops_begin = static_cast<std::int32_t>(leaf_ops_.size());
  for (std::size_t i = begin; i < first_open; ++i) leaf_ops_.push_back(ops[i]);
  nodes_[index].ops_end = static_cast<std::int32_t>(leaf_ops_.size());
  std::sort(leaf_ops_.begin() + nodes_[index].ops_begin, leaf_ops_.end());
  if (first_open == end) return index;

  AtomId atom = conds_[ops[first_open]][pos[ops[first_open]]].atom;
  for (std::size_t i = first_open; i < end; ++i) {
    atom = std::min(atom, conds_[ops[i]][pos[ops[i]]].atom);
  }
  // Group: requires true, requires false, does not test `atom` here.
  auto rank = [&](OperatorId o) {
    const Cond& c = conds_[o][pos[o]];
    if (c.atom != atom) return 2;
    return c.value ? 0 : 1;
  };
  std::stable_sort(ops.begin() + first_open, ops.begin() + end,
                   [&](OperatorId x, OperatorId y) { return rank(x) < rank(y); });
  std::size_t t_end = first_open;
  while (t_end < end && rank(ops[t_end]) == 0) ++t_end;
  std::size_t f_end = t_end;
  while (f_end < end && rank(ops[f_end]) == 1) ++f_end;
  for (std::size_t i = first_open; i < f_end; ++i) ++pos[ops[i]];
  nodes_[index].atom = atom;
  const int t = build(ops, first_open, t_end, pos);
  const int f = build(ops, t_end, f_end, pos);
  const int d = build(ops, f_end, end, pos);
  nodes_[index].if_true = t;
  nodes_[index].if_false = f;
  nodes_[index].dont_care = d;
  return index;
}

void SuccessorGenerator::visit(int node, const StateView& state,
                               std::vector<OperatorId>& out) const {
  while (node >= 0) {
    const Node& n = nodes_[node];
    for (int i = n.ops_begin; i < n.ops_end; ++i) out.push_back(leaf_ops_[i]);
    if (n.atom < 0) return;
    const int branch = state.atom(n.atom) ? n.if_true : n.if_false;
    if (branch >= 0) {
      if (n.dont_care >= 0) visit(n.dont_care, state, out);
      node = branch;
    } else {
      node = n.dont_care;
    }
  }
}

void SuccessorGenerator::applicable(const StateView& state, std::vector<OperatorId>& out) const {
  if (!nodes_.empty()) visit(0, state, out);
}

}  // namespace attache::symbolic
