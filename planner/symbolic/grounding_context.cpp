#include "planner/symbolic/grounding_context.h"

#include <algorithm>

namespace attache::symbolic {

namespace {

void mark_effect_symbols(const Effect& e, std::vector<char>& preds, std::vector<char>& funcs,
                         const Domain& d) {
  switch (e.kind) {
    case Effect::Kind::Add:
    case Effect::Kind::Delete:
      preds[e.atom.predicate] = 1;
      break;
    case Effect::Kind::Assign:
    case Effect::Kind::Increase:
    case Effect::Kind::Decrease:
    case Effect::Kind::ScaleUp:
    case Effect::Kind::ScaleDown:
      funcs[e.fluent.function] = 1;
      break;
    case Effect::Kind::Module:
      for (const FluentTerm& w : d.modules[e.module.module].written) funcs[w.function] = 1;
      break;
    default:
      break;
  }
  for (const Effect& c : e.children) mark_effect_symbols(c, preds, funcs, d);
}

}  // namespace

GroundingContext::GroundingContext(const Domain& d, const Problem& p)
    : domain(d), problem(p), num_objects(static_cast<int>(p.objects.size())) {
  fluent_predicate.assign(d.predicates.size(), 0);
  fluent_function.assign(d.functions.size(), 0);
  for (const Action& a : d.actions) {
    for (const TimedEffect& te : a.effects) {
      mark_effect_symbols(te.effect, fluent_predicate, fluent_function, d);
    }
  }
  std::vector<int> args;
  for (const Atom& atom : p.init) {
    args.clear();
    for (const Term& t : atom.args) args.push_back(t.object);
    const int f = fact(atom.predicate, args.data());
    fact_init[f] = 1;
  }
  for (const FluentValue& v : p.init_values) {
    args.clear();
    for (const Term& t : v.fluent.args) args.push_back(t.object);
    const int fi = function_instance(v.fluent.function, args.data());
    function_init_[fi] = v.value;
    function_has_init_[fi] = 1;
  }
}

int GroundingContext::domain_index(const std::vector<int>& types) {
  for (std::size_t i = 0; i < domain_cache_keys_.size(); ++i) {
    if (domain_cache_keys_[i] == types) return static_cast<int>(i);
  }
  std::vector<char> mask(num_objects, 0);
  std::vector<int> objs;
  for (int o = 0; o < num_objects; ++o) {
    bool ok = false;
    for (int ot : problem.objects[o].types) {
      for (int t : types) ok = ok || domain.is_subtype(ot, t);
    }
    if (ok) {
      mask[o] = 1;
      objs.push_back(o);
    }
  }
  domain_cache_keys_.push_back(types);
  domain_cache_objects_.push_back(std::move(objs));
  domain_cache_mask_.push_back(std::move(mask));
  return static_cast<int>(domain_cache_keys_.size()) - 1;
}

const std::vector<int>& GroundingContext::objects_of(const std::vector<int>& types) {
  return domain_cache_objects_[domain_index(types)];
}

const std::vector<char>& GroundingContext::object_mask(const std::vector<int>& types) {
  return domain_cache_mask_[domain_index(types)];
}

int GroundingContext::fact(int predicate, const int* args) {
  const int arity = static_cast<int>(domain.predicates[predicate].params.size());
  scratch_.assign(1, predicate);
  scratch_.insert(scratch_.end(), args, args + arity);
  const auto [id, inserted] = facts_.intern(scratch_.data(), arity + 1);
  if (inserted) {
    fact_init.push_back(0);
    fact_reached.push_back(0);
  }
  return id;
}

int GroundingContext::find_fact(int predicate, const int* args) const {
  const int arity = static_cast<int>(domain.predicates[predicate].params.size());
  int buf[16];
  std::vector<int> big;
  int* key = buf;
  if (arity + 1 > 16) {
    big.resize(arity + 1);
    key = big.data();
  }
  key[0] = predicate;
  std::copy(args, args + arity, key + 1);
  return facts_.find(key, arity + 1);
}

int GroundingContext::function_instance(int function, const int* args) {
  const int arity = static_cast<int>(domain.functions[function].params.size());
  scratch_.assign(1, function);
  scratch_.insert(scratch_.end(), args, args + arity);
  const auto [id, inserted] = functions_.intern(scratch_.data(), arity + 1);
  if (inserted) {
    function_init_.push_back(0.0);
    function_has_init_.push_back(0);
  }
  return id;
}

int GroundingContext::find_function_instance(int function, const int* args) const {
  const int arity = static_cast<int>(domain.functions[function].params.size());
  std::vector<int> key(args, args + arity);
  key.insert(key.begin(), function);
  return functions_.find(key.data(), arity + 1);
}

double GroundingContext::initial_value(int fi) const {
  return function_init_[fi];
}

}  // namespace attache::symbolic
