#include "planner/symbolic/numeric_eval.h"

#include <cassert>
#include <cmath>
#include <limits>

namespace attache::symbolic {

namespace {
// Typical expressions are a handful of nodes; a fixed stack avoids heap traffic.
constexpr int kMaxStackDepth = 64;
}  // namespace

double evaluate(const NumericExpression& e, const StateView& state, double duration,
                ModuleOracle* modules) {
  using Op = NumericExpression::Op;
  if (e.code.size() == 1 && e.code[0].op == Op::Constant) return e.code[0].value;
  double stack[kMaxStackDepth];
  int top = 0;
  for (const NumericExpression::Instr& in : e.code) {
    switch (in.op) {
      case Op::Constant:
        stack[top++] = in.value;
        break;
      case Op::Fluent:
        stack[top++] = state.value(in.index);
        break;
      case Op::Duration:
        stack[top++] = duration;
        break;
      case Op::Module:
        assert(modules != nullptr);
        stack[top++] = modules->evaluate(in.index, state, 0);
        break;
      case Op::Add:
        --top;
        stack[top - 1] += stack[top];
        break;
      case Op::Sub:
        --top;
        stack[top - 1] -= stack[top];
        break;
      case Op::Mul:
        --top;
        stack[top - 1] *= stack[top];
        break;
      case Op::Div:
        --top;
        stack[top - 1] = stack[top] == 0.0 ? std::numeric_limits<double>::quiet_NaN()
                                           : stack[top - 1] / stack[top];
        break;
      case Op::Neg:
        stack[top - 1] = -stack[top - 1];
        break;
    }
    assert(top > 0 && top < kMaxStackDepth);
  }
  return top > 0 ? stack[top - 1] : 0.0;
}

bool numeric_conditions_hold(const RuntimeCondition& c, const StateView& state, double duration,
                             ModuleOracle* modules) {
  for (const NumericCondition& n : c.numeric) {
    if (!compare(n.op, evaluate(n.lhs, state, duration, modules),
                 evaluate(n.rhs, state, duration, modules))) {
      return false;
    }
  }
  return true;
}

bool module_conditions_hold(const RuntimeCondition& c, const StateView& state,
                            ModuleOracle* modules) {
  for (ModuleCallId m : c.modules) {
    if (!(modules->evaluate(m, state, 0) < kInfinity)) return false;
  }
  for (ModuleCallId m : c.modules_neg) {
    if (modules->evaluate(m, state, 0) < kInfinity) return false;
  }
  return true;
}

double apply_numeric_op(NumericEffectOp op, double current, double v) {
  switch (op) {
    case NumericEffectOp::Assign:
      return v;
    case NumericEffectOp::Increase:
      return current + v;
    case NumericEffectOp::Decrease:
      return current - v;
    case NumericEffectOp::ScaleUp:
      return current * v;
    case NumericEffectOp::ScaleDown:
      return v == 0.0 ? std::numeric_limits<double>::quiet_NaN() : current / v;
  }
  return current;
}

}  // namespace attache::symbolic
