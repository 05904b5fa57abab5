// Pair-reachability dead-end detection (planner/symbolic/pair_reachability.h): it finds the dead
// ends FF's delete relaxation misses, and it is sound — checked exhaustively on the whole
// reachable state space of small tasks against the true goal distance.
#include <gtest/gtest.h>

#include <deque>
#include <string>
#include <vector>

#include "planner/symbolic/ff_heuristic.h"
#include "planner/symbolic/pair_filtered_heuristic.h"
#include "planner/symbolic/pair_reachability.h"
#include "planner/symbolic/state_registry.h"
#include "planner/symbolic/successor_generator.h"
#include "tests/planner/symbolic/search_test_util.h"

namespace attache::symbolic {
namespace {

using test::find_atom;
using test::find_operators;
using test::ground_text;

// A crew member's days in miniature (crew planning's structure): work needs the member
// available on the current day; sleeping ends availability, which only waking up on the next
// day gives back. Sleeping before the day's work is a dead end FF does not see.
const char* kDays = R"(
(define (domain days)
  (:requirements :strips :typing)
  (:types day)
  (:predicates (available) (today ?d - day) (next ?a ?b - day) (done ?d - day) (slept ?d - day))
  (:action work
    :parameters (?d - day)
    :precondition (and (available) (today ?d))
    :effect (done ?d))
  (:action sleep
    :parameters (?d - day)
    :precondition (and (available) (today ?d))
    :effect (and (not (available)) (slept ?d)))
  (:action wake
    :parameters (?a ?b - day)
    :precondition (and (slept ?a) (today ?a) (next ?a ?b))
    :effect (and (not (today ?a)) (today ?b) (available))))
)";

const char* kDaysProblem = R"(
(define (problem p) (:domain days)
  (:objects d1 d2 d3 - day)
  (:init (available) (today d1) (next d1 d2) (next d2 d3))
  (:goal (and (done d1) (done d2) (done d3))))
)";

// Reversible moves with a one-way door: the pair test must not call a state with a way back a
// dead end, and must find the one-way dead end only where it is one.
const char* kRooms = R"(
(define (domain rooms)
  (:requirements :strips :typing)
  (:types room)
  (:predicates (at ?r - room) (door ?a ?b - room) (oneway ?a ?b - room) (holding) (key-in ?r - room))
  (:action move
    :parameters (?a ?b - room)
    :precondition (and (at ?a) (door ?a ?b))
    :effect (and (not (at ?a)) (at ?b)))
  (:action drop-through
    :parameters (?a ?b - room)
    :precondition (and (at ?a) (oneway ?a ?b))
    :effect (and (not (at ?a)) (at ?b)))
  (:action take
    :parameters (?r - room)
    :precondition (and (at ?r) (key-in ?r))
    :effect (and (holding) (not (key-in ?r))))
  (:action put
    :parameters (?r - room)
    :precondition (and (at ?r) (holding))
    :effect (and (key-in ?r) (not (holding)))))
)";

const char* kRoomsProblem = R"(
(define (problem p) (:domain rooms)
  (:objects a b c d - room)
  (:init (at a) (key-in b) (door a b) (door b a) (door c d) (door d c) (oneway b c))
  (:goal (and (key-in a) (at d))))
)";

// The reviewer's counterexample for conditional effects: applying o from the initial state
// adds b and (because c holds) a, which is the goal. A relaxation that splits o into "o adds b"
// and "o with c adds a" never adds the tracked pair {a, b} together and declared the initial
// state a dead end.
const char* kWhen = R"(
(define (domain when)
  (:requirements :strips :conditional-effects)
  (:predicates (r) (c) (a) (b))
  (:action o
    :parameters ()
    :precondition (r)
    :effect (and (not (r)) (b) (when (c) (a))))
  (:action sep
    :parameters ()
    :precondition (b)
    :effect (and (a) (not (b))))
  (:action drop
    :parameters ()
    :precondition (c)
    :effect (not (c))))
)";

const char* kWhenProblem = R"(
(define (problem p) (:domain when)
  (:init (r) (c))
  (:goal (and (a) (b))))
)";

// A durative action whose at-end condition (m) only its own at-start conditional effect adds, and
// whose at-end conditional effect (a) needs m in the state after the start: the end conditions
// hold in that mid state, not before the action, so they must not be required before it.
const char* kDurative = R"(
(define (domain dur)
  (:requirements :strips :durative-actions :conditional-effects)
  (:predicates (r) (c) (m) (a) (b))
  (:durative-action o
    :parameters ()
    :duration (= ?duration 1)
    :condition (and (at start (r)) (at end (m)))
    :effect (and (at start (not (r))) (at start (when (c) (m)))
                 (at end (b)) (at end (when (m) (a)))))
  (:action sep
    :parameters ()
    :precondition (b)
    :effect (and (a) (not (b))))
  (:action drop
    :parameters ()
    :precondition (c)
    :effect (not (c))))
)";

const char* kDurativeProblem = R"(
(define (problem p) (:domain dur)
  (:init (r) (c))
  (:goal (and (a) (b))))
)";

// Durative actions with an over-all condition the start adds, start effects the end undoes and a
// one-way step: `go` moves the robot while carrying (over all (moving)); `fetch` is the only
// way to (have) and needs the robot in the far room, which `go` leaves behind for good.
const char* kDurativeRooms = R"(
(define (domain durrooms)
  (:requirements :strips :typing :durative-actions)
  (:types room)
  (:predicates (at ?r - room) (link ?a ?b - room) (moving) (have) (stored ?r - room) (far ?r - room))
  (:durative-action go
    :parameters (?a ?b - room)
    :duration (= ?duration 2)
    :condition (and (at start (at ?a)) (at start (link ?a ?b)) (over all (moving)))
    :effect (and (at start (moving)) (at start (not (at ?a)))
                 (at end (at ?b)) (at end (not (moving)))))
  (:durative-action fetch
    :parameters (?r - room)
    :duration (= ?duration 1)
    :condition (and (at start (at ?r)) (at start (far ?r)) (at end (at ?r)))
    :effect (and (at end (have))))
  (:durative-action store
    :parameters (?r - room)
    :duration (= ?duration 1)
    :condition (and (at start (at ?r)) (over all (have)))
    :effect (and (at start (stored ?r)) (at end (not (have))))))
)";

const char* kDurativeRoomsProblem = R"(
(define (problem p) (:domain durrooms)
  (:objects a b c - room)
  (:init (at a) (link a b) (link b a) (link b c) (far b))
  (:goal (and (stored a) (stored c))))
)";

// The counterexample with a forall-when over more objects than kMaxGroupTransitions: the
// operator then gets one coarser transition for all its groups.
const char* kForallWhen = R"(
(define (domain forallwhen)
  (:requirements :strips :typing :conditional-effects)
  (:types thing)
  (:predicates (r) (c ?x - thing) (a ?x - thing) (b))
  (:action o
    :parameters ()
    :precondition (r)
    :effect (and (not (r)) (b) (forall (?x - thing) (when (c ?x) (a ?x)))))
  (:action sep
    :parameters (?x - thing)
    :precondition (b)
    :effect (and (a ?x) (not (b))))
  (:action drop-all
    :parameters ()
    :precondition (r)
    :effect (forall (?x - thing) (not (c ?x)))))
)";

const char* kForallWhenProblem = R"(
(define (problem p) (:domain forallwhen)
  (:objects t01 t02 t03 t04 t05 t06 t07 t08 t09 t10 t11 t12 t13 t14 t15 t16 t17 t18 - thing)
  (:init (r) (c t01) (c t02) (c t03) (c t04) (c t05) (c t06) (c t07) (c t08) (c t09) (c t10)
         (c t11) (c t12) (c t13) (c t14) (c t15) (c t16) (c t17) (c t18))
  (:goal (and (b) (a t01) (a t02) (a t03) (a t04) (a t05) (a t06) (a t07) (a t08) (a t09)
              (a t10) (a t11) (a t12) (a t13) (a t14) (a t15) (a t16) (a t17) (a t18))))
)";

StateBuffer state_with(const GroundTask& t, const StateLayout& layout,
                       const std::vector<std::string>& atoms) {
  StateBuffer s = make_initial_state(t, &layout);
  for (AtomId a = 0; a < t.num_atoms(); ++a) s.clear_atom(a);
  for (const std::string& name : atoms) {
    const AtomId a = find_atom(t, name);
    EXPECT_GE(a, 0) << name;
    if (a >= 0) s.set_atom(a);
  }
  return s;
}

TEST(PairReachability, FindsTheDeadEndFFMisses) {
  const auto g = ground_text(kDays, kDaysProblem);
  StateLayout layout(g.task);
  PairReachability pairs(g.task);
  FFHeuristic ff(g.task, HeuristicCost::One, nullptr);
  EXPECT_GT(pairs.num_pairs(), 0);

  const StateBuffer init = make_initial_state(g.task, &layout);
  EXPECT_TRUE(pairs.goal_reachable(init.view()));

  // Slept on day 1 without working: (done d1) needs (available) and (today d1) together again.
  const StateBuffer dead = state_with(g.task, layout, {"(today d1)", "(slept d1)"});
  EXPECT_LT(ff.evaluate(dead.view(), nullptr), kInfinity) << "FF is expected to miss this one";
  EXPECT_FALSE(pairs.goal_reachable(dead.view()));

  // Worked, then slept: waking up on day 2 leads on.
  const StateBuffer alive = state_with(g.task, layout, {"(today d1)", "(slept d1)", "(done d1)"});
  EXPECT_TRUE(pairs.goal_reachable(alive.view()));

  PairFilteredHeuristic filtered(ff, g.task);
  // Off until FF itself has seen a dead end (on day 3 with day 1's work undone).
  EXPECT_EQ(filtered.evaluate(dead.view(), nullptr), ff.evaluate(dead.view(), nullptr));
  EXPECT_EQ(filtered.checks(), 0);
  const StateBuffer ff_dead = state_with(g.task, layout, {"(today d3)", "(available)"});
  EXPECT_EQ(filtered.evaluate(ff_dead.view(), nullptr), kInfinity);
  EXPECT_EQ(filtered.evaluate(dead.view(), nullptr), kInfinity);
  EXPECT_EQ(filtered.evaluate(alive.view(), nullptr), ff.evaluate(alive.view(), nullptr));
  EXPECT_EQ(filtered.pruned(), 1);
  EXPECT_EQ(filtered.checks(), 2);
}

/// `t` plus `num_ops` operators that can never apply (each needs an atom nothing adds) and add
/// and delete `atoms_per_list` fresh atoms each: no effect on which states are solvable, only on
/// the size of the pair check's tables. The new atoms come after t's, so t's states keep their
/// bits.
GroundTask padded(const GroundTask& t, int num_ops, int atoms_per_list) {
  GroundTask p = t;
  const AtomId never = p.num_atoms();
  const AtomId first_add = never + 1;
  const AtomId first_del = first_add + atoms_per_list;
  for (int i = 0; i < 1 + 2 * atoms_per_list; ++i) p.atoms.push_back(GroundName{0, {}});
  for (int o = 0; o < num_ops; ++o) {
    GroundOperator op;
    op.name = "(padding " + std::to_string(o) + ")";
    op.pre_pos = {never};
    for (int i = 0; i < atoms_per_list; ++i) {
      op.start.unconditional.add.push_back(first_add + i);
      op.start.unconditional.del.push_back(first_del + i);
    }
    p.operators.push_back(std::move(op));
  }
  return p;
}

TEST(PairReachability, TablesOverTheBudgetAreNotBuiltAndTheCheckAnswersReachable) {
  const auto g = ground_text(kDays, kDaysProblem);
  // Just enough padding operators that their preconditions, adds and deletes alone exceed the
  // construction budget.
  constexpr int kAtomsPerList = 2048;
  const int over =
      static_cast<int>(PairReachability::kMaxTableEntries / (2 * kAtomsPerList + 1)) + 1;
  // Below the budget the padding changes nothing: the dead end is still found.
  {
    const GroundTask small = padded(g.task, 1, 64);
    StateLayout layout(small);
    PairReachability pairs(small);
    EXPECT_FALSE(pairs.over_budget());
    EXPECT_GT(pairs.num_pairs(), 0);
    const StateBuffer dead = state_with(small, layout, {"(today d1)", "(slept d1)"});
    EXPECT_FALSE(pairs.goal_reachable(dead.view()));
  }
  const GroundTask big = padded(g.task, over, kAtomsPerList);
  StateLayout layout(big);
  PairReachability pairs(big);
  EXPECT_TRUE(pairs.over_budget());
  EXPECT_EQ(pairs.num_pairs(), 0);
  // Not built, the check cannot prove anything: every state, the dead end too, is "reachable".
  const StateBuffer dead = state_with(big, layout, {"(today d1)", "(slept d1)"});
  EXPECT_TRUE(pairs.goal_reachable(dead.view()));
  EXPECT_TRUE(pairs.goal_reachable(make_initial_state(big, &layout).view()));
  // And the filtered heuristic falls back to FF's value once armed.
  FFHeuristic ff(big, HeuristicCost::One, nullptr);
  PairFilteredHeuristic filtered(ff, big);
  const StateBuffer ff_dead = state_with(big, layout, {"(today d3)", "(available)"});
  EXPECT_EQ(filtered.evaluate(ff_dead.view(), nullptr), kInfinity);
  EXPECT_EQ(filtered.evaluate(dead.view(), nullptr), ff.evaluate(dead.view(), nullptr));
  EXPECT_LT(filtered.evaluate(dead.view(), nullptr), kInfinity);
  EXPECT_EQ(filtered.pruned(), 0);
}

/// Every reachable state of `t` (breadth-first), with whether a goal state is reachable from it.
struct StateSpace {
  std::vector<StateBuffer> states;
  std::vector<char> solvable;
};

StateSpace explore(const GroundTask& t, const StateLayout& layout) {
  StateRegistry registry(layout);
  SuccessorGenerator gen(t);
  OperatorApplier applier(t, layout, nullptr);
  StateBuffer init = make_initial_state(t, &layout);
  StateBuffer next(&layout);
  std::vector<std::vector<StateId>> succ;
  std::deque<StateId> queue{registry.insert(init.data()).first};
  succ.emplace_back();
  std::vector<OperatorId> ops;
  while (!queue.empty()) {
    const StateId id = queue.front();
    queue.pop_front();
    const StateView s = registry.view(id);
    ops.clear();
    gen.applicable(s, ops);
    for (OperatorId o : ops) {
      if (!applier.apply(t.operators[o], s, next, nullptr)) continue;
      const auto [nid, is_new] = registry.insert(next.data());
      if (is_new) {
        succ.emplace_back();
        queue.push_back(nid);
      }
      succ[id].push_back(nid);
    }
  }
  StateSpace space;
  const int n = registry.size();
  space.solvable.assign(n, 0);
  for (StateId id = 0; id < n; ++id) {
    space.states.emplace_back(&layout);
    space.states.back().assign(registry.view(id).data());
    bool goal = true;
    for (AtomId a : t.goal_pos) goal = goal && registry.view(id).atom(a);
    space.solvable[id] = goal;
  }
  // Backward fixpoint: solvable if some successor is.
  for (bool changed = true; changed;) {
    changed = false;
    for (StateId id = 0; id < n; ++id) {
      if (space.solvable[id]) continue;
      for (StateId s : succ[id]) {
        if (space.solvable[s]) {
          space.solvable[id] = 1;
          changed = true;
          break;
        }
      }
    }
  }
  return space;
}

void expect_sound_and_count(const char* domain, const char* problem, int* pruned_dead_ends,
                            int* dead_ends) {
  const auto g = ground_text(domain, problem);
  StateLayout layout(g.task);
  PairReachability pairs(g.task);
  const StateSpace space = explore(g.task, layout);
  ASSERT_GT(space.states.size(), 5u);
  *pruned_dead_ends = 0;
  *dead_ends = 0;
  for (std::size_t i = 0; i < space.states.size(); ++i) {
    const bool reachable = pairs.goal_reachable(space.states[i].view());
    if (space.solvable[i]) {
      EXPECT_TRUE(reachable) << "a solvable state was declared a dead end (state " << i << ")";
    } else {
      ++*dead_ends;
      *pruned_dead_ends += !reachable;
    }
  }
}

TEST(PairReachability, SoundOnEveryReachableStateOfTheDaysTask) {
  int pruned = 0, dead = 0;
  expect_sound_and_count(kDays, kDaysProblem, &pruned, &dead);
  EXPECT_GT(dead, 0);
  EXPECT_EQ(pruned, dead) << "every dead end of this task is a pair dead end";
}

TEST(PairReachability, SoundOnEveryReachableStateOfTheRoomsTask) {
  int pruned = 0, dead = 0;
  expect_sound_and_count(kRooms, kRoomsProblem, &pruned, &dead);
  EXPECT_GT(dead, 0);  // through the one-way door without the key
}

TEST(PairReachability, SoundWithConditionalEffects) {
  int pruned = 0, dead = 0;
  expect_sound_and_count(kWhen, kWhenProblem, &pruned, &dead);
  const auto g = ground_text(kWhen, kWhenProblem);
  EXPECT_GT(PairReachability(g.task).num_pairs(), 0) << "{a, b} is separated by sep";
  EXPECT_GT(dead, 0);  // (drop) before (o): a is gone for good
}

TEST(PairReachability, SoundWithDurativeEndConditionsOnStartEffects) {
  int pruned = 0, dead = 0;
  expect_sound_and_count(kDurative, kDurativeProblem, &pruned, &dead);
  const auto g = ground_text(kDurative, kDurativeProblem);
  EXPECT_GT(PairReachability(g.task).num_pairs(), 0);
  EXPECT_GT(dead, 0);  // (drop) before (o): the end condition (m) fails
}

TEST(PairReachability, SoundOnEveryReachableStateOfADurativeTask) {
  int pruned = 0, dead = 0;
  expect_sound_and_count(kDurativeRooms, kDurativeRoomsProblem, &pruned, &dead);
  const auto g = ground_text(kDurativeRooms, kDurativeRoomsProblem);
  EXPECT_GT(PairReachability(g.task).num_pairs(), 0);
  EXPECT_GT(dead, 0);  // on to c before storing in a
}

TEST(PairReachability, SoundWithManyConditionalGroups) {
  const auto g = ground_text(kForallWhen, kForallWhenProblem);
  std::size_t groups = 0;
  for (const GroundOperator& op : g.task.operators) {
    if (op.name == "(o)") groups = op.start.conditional.size();
  }
  ASSERT_GT(groups, PairReachability::kMaxGroupTransitions);
  EXPECT_GT(PairReachability(g.task).num_pairs(), 0);
  int pruned = 0, dead = 0;
  expect_sound_and_count(kForallWhen, kForallWhenProblem, &pruned, &dead);
  EXPECT_GT(dead, 0);  // (drop-all) first
}

TEST(PairReachability, AdaptiveCheckingSamplesWhenNothingIsPruned) {
  const auto g = ground_text(kRooms, kRoomsProblem);
  StateLayout layout(g.task);
  ASSERT_GT(PairReachability(g.task).num_pairs(), 0);
  FFHeuristic ff(g.task, HeuristicCost::One, nullptr);
  PairFilteredHeuristic filtered(ff, g.task);
  const StateBuffer init = make_initial_state(g.task, &layout);
  // Through the one-way door without the key: FF sees this dead end, which arms the check.
  const StateBuffer ff_dead = state_with(g.task, layout, {"(at c)", "(key-in b)"});
  EXPECT_EQ(filtered.evaluate(ff_dead.view(), nullptr), kInfinity);
  EXPECT_EQ(filtered.checks(), 0);
  const std::int64_t n =
      PairFilteredHeuristic::kDenseWindow + 10 * PairFilteredHeuristic::kSampleEvery;
  for (std::int64_t i = 0; i < n; ++i) filtered.evaluate(init.view(), nullptr);
  EXPECT_EQ(filtered.pruned(), 0);
  EXPECT_EQ(filtered.checks(), PairFilteredHeuristic::kDenseWindow + 10);
}

}  // namespace
}  // namespace attache::symbolic
