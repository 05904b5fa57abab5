#include "planner/symbolic/module_runtime.h"

#define TFDM_INTERFACE_NO_GLOBAL_USING
#include <cxxabi.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <memory>
#include <typeinfo>

#include "planner/symbolic/module_api/tfdm_interface.h"

namespace attache::symbolic {

struct ModuleRuntime::ApiNames {
  /// Per predicate / function: an entry with its name and no parameters yet.
  std::vector<modules::Predicate> predicates;
  std::vector<modules::NumericalFluent> functions;
  /// Per object: the parameter a callback entry names it with (empty name and type).
  std::vector<modules::Parameter> objects;
  /// Sizes of the last whole-state lists, to reserve the next ones.
  mutable std::size_t last_predicates = 0;
  mutable std::size_t last_fluents = 0;
};

namespace {

/// The module call in progress on this thread; the C callbacks have no user-data argument.
struct CallContext {
  const ModuleRuntime* runtime = nullptr;
  const StateAccessor* state = nullptr;
  ReadSet* reads = nullptr;
};

thread_local CallContext* t_call = nullptr;

/// Installs a call context for the duration of one module call (nesting-safe).
class ContextScope {
 public:
  explicit ContextScope(CallContext* c) : previous_(t_call) { t_call = c; }
  ~ContextScope() { t_call = previous_; }
  ContextScope(const ContextScope&) = delete;
  ContextScope& operator=(const ContextScope&) = delete;

 private:
  CallContext* previous_;
};

void record(ReadSet& reads, StateRead r) {
  for (const StateRead& old : reads.reads) {
    if (old.kind == r.kind && old.symbol == r.symbol && old.args == r.args) return;
  }
  reads.reads.push_back(std::move(r));
}

/// Object indices for a callback entry's parameters, or false if any object or the arity is
/// unknown.
bool lookup_args(const ModuleRuntime& rt, const modules::ParameterList& params, std::size_t arity,
                 std::vector<int>& out) {
  if (params.size() != arity) return false;
  out.clear();
  for (const modules::Parameter& p : params) {
    const int o = rt.object_index(p.value);
    if (o < 0) return false;
    out.push_back(o);
  }
  return true;
}

/// Appends `prototype` (its name prepared once) with the objects `args` as its parameters.
template <class List>
typename List::value_type& append_entry(List& list, const typename List::value_type& prototype,
                                        const std::vector<int>& args,
                                        const std::vector<modules::Parameter>& objects) {
  list.push_back(prototype);
  modules::ParameterList& params = list.back().parameters;
  params.reserve(args.size());
  for (int a : args) params.push_back(objects[a]);
  return list.back();
}

/// Answers a callback given a null list pointer: a new list of the whole state, filled by `fill`
/// and reserved at `size_hint` (the previous such list's size, updated). TFD/M contract: the
/// module owns the list and deletes it.
template <class List, class Fill>
void hand_over_whole_state(List*& list, std::size_t& size_hint, Fill&& fill) {
  auto whole = std::make_unique<List>();
  whole->reserve(size_hint);
  fill(*whole);
  size_hint = whole->size();
  list = whole.release();
}

/// What both C callbacks do around their own part: false without a call in progress on this
/// thread; a null list pointer gets the whole state (`whole`, which fills a new list reserved at
/// `size_hint(names)`, the last such list's size); otherwise `requested` fills the entries the
/// module asked for. No planner-side exception may unwind through module code: one answers false.
template <class List, class Hint, class Whole, class Requested>
bool answer_callback(List*& list, Hint&& size_hint, Whole&& whole, Requested&& requested) {
  CallContext* c = t_call;
  if (!c) return false;
  try {
    if (!list) {
      const auto& names = c->runtime->api_names();
      hand_over_whole_state(list, size_hint(names), [&](List& out) { whole(*c, names, out); });
      return true;
    }
    return requested(*c, *list);
  } catch (...) {
    return false;
  }
}

bool predicate_callback(modules::PredicateList*& list) {
  return answer_callback(
      list, [](const ModuleRuntime::ApiNames& n) -> std::size_t& { return n.last_predicates; },
      [](CallContext& c, const ModuleRuntime::ApiNames& names, modules::PredicateList& whole) {
        c.state->for_each_true_atom([&](int predicate, const std::vector<int>& args) {
          append_entry(whole, names.predicates[predicate], args, names.objects);
        });
        c.reads->whole_predicates = true;
      },
      [](CallContext& c, modules::PredicateList& requested) {
        const ModuleRuntime& rt = *c.runtime;
        std::vector<int> args;
        for (modules::Predicate& p : requested) {
          const int pred = rt.predicate_index(p.name);
          if (pred < 0 ||
              !lookup_args(rt, p.parameters, rt.domain().predicates[pred].params.size(), args)) {
            // TFD/M answers "false" for atoms it does not know; the answer cannot depend on the
            // state.
            p.value = false;
            continue;
          }
          p.value = c.state->predicate_value(pred, args);
          record(*c.reads, StateRead{StateRead::Kind::Predicate, pred, args, p.value ? 1.0 : 0.0});
        }
        return true;
      });
}

bool fluent_callback(modules::NumericalFluentList*& list) {
  return answer_callback(
      list, [](const ModuleRuntime::ApiNames& n) -> std::size_t& { return n.last_fluents; },
      [](CallContext& c, const ModuleRuntime::ApiNames& names,
         modules::NumericalFluentList& whole) {
        c.state->for_each_fluent([&](int function, const std::vector<int>& args, double value) {
          append_entry(whole, names.functions[function], args, names.objects).value = value;
        });
        c.reads->whole_fluents = true;
      },
      [](CallContext& c, modules::NumericalFluentList& requested) {
        const ModuleRuntime& rt = *c.runtime;
        bool all_known = true;
        std::vector<int> args;
        for (modules::NumericalFluent& f : requested) {
          const int fn = rt.function_index(f.name);
          if (fn < 0 ||
              !lookup_args(rt, f.parameters, rt.domain().functions[fn].params.size(), args)) {
            f.value = 0.0;
            all_known = false;
            continue;
          }
          double v = 0.0;
          if (!c.state->fluent_value(fn, args, v)) v = 0.0;  // uninitialised reads 0 (TFD/M)
          f.value = v;
          record(*c.reads, StateRead{StateRead::Kind::Fluent, fn, args, v});
        }
        return all_known;
      });
}

std::string type_name(const std::type_info& t) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> name(
      abi::__cxa_demangle(t.name(), nullptr, nullptr, &status), std::free);
  return status == 0 && name ? name.get() : t.name();
}

/// Describes the exception being handled; call only inside a catch block.
std::string describe_exception() {
  try {
    throw;
  } catch (const std::exception& e) {
    return "threw " + type_name(typeid(e)) + ": " + e.what();
  } catch (...) {
    return "threw a non-standard exception";
  }
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// argv storage for init/exit functions: {"fn@lib", args..., nullptr}, mutable as C expects.
class ArgV {
 public:
  explicit ArgV(const ModuleOption& o) {
    strings_.push_back(o.function + "@" + o.library);
    for (const std::string& a : o.args) strings_.push_back(a);
    for (std::string& s : strings_) pointers_.push_back(s.data());
    pointers_.push_back(nullptr);
  }
  int argc() const { return static_cast<int>(strings_.size()); }
  char** argv() { return pointers_.data(); }

 private:
  std::vector<std::string> strings_;
  std::vector<char*> pointers_;
};

std::string option_label(const ModuleOption& o) {
  return o.where.str() + ": " + o.function + "@" + o.library;
}

}  // namespace

bool CheckResult::holds() const {
  return status == ModuleCallStatus::Ok && cost < modules::INFINITE_COST;
}

ModuleRuntime::ModuleRuntime(const Domain& domain, const Problem& problem, ModuleSearchPath path)
    : domain_(domain),
      problem_(problem),
      names_(std::make_unique<ApiNames>()),
      loader_(std::move(path)) {
  for (std::size_t i = 0; i < domain.predicates.size(); ++i) {
    predicates_[domain.predicates[i].name] = int(i);
    names_->predicates.emplace_back(domain.predicates[i].name, modules::ParameterList{}, true);
  }
  for (std::size_t i = 0; i < domain.functions.size(); ++i) {
    functions_[domain.functions[i].name] = int(i);
    names_->functions.emplace_back(domain.functions[i].name, modules::ParameterList{}, 0.0);
  }
  for (std::size_t i = 0; i < problem.objects.size(); ++i) {
    objects_[problem.objects[i].name] = int(i);
    names_->objects.emplace_back("", "", problem.objects[i].name);
  }

  for (const ModuleDecl& m : domain.modules) {
    Entry e;
    e.label = "module '" + m.name + "' (" + m.function + "@" + m.library + ")";
    const std::string who = m.where.str() + ": " + e.label;
    e.fn = loader_.resolve(m.library, m.function, domain.file, who);
    e.path = loader_.opened_path(m.library, domain.file);
    if (void* f = loader_.resolve_optional(m.library, "attacheModuleFlags", domain.file, who)) {
      e.flags = reinterpret_cast<modules::attacheModuleFlagsType>(f)(m.function.c_str());
    }
    modules_.push_back(std::move(e));
  }
  auto resolve_options = [&](const std::vector<ModuleOption>& options, const char* what,
                             std::vector<OptionEntry>& out) {
    for (const ModuleOption& o : options) {
      const std::string who = o.where.str() + ": " + what + " " + o.function + "@" + o.library;
      out.push_back(OptionEntry{loader_.resolve(o.library, o.function, domain.file, who), &o});
    }
  };
  resolve_options(problem.module_options, "module init function", inits_);
  resolve_options(problem.module_exit_options, "module exit function", exits_);
}

ModuleRuntime::~ModuleRuntime() = default;

int ModuleRuntime::predicate_index(const std::string& n) const {
  auto it = predicates_.find(n);
  return it == predicates_.end() ? -1 : it->second;
}

int ModuleRuntime::function_index(const std::string& n) const {
  auto it = functions_.find(n);
  return it == functions_.end() ? -1 : it->second;
}

int ModuleRuntime::object_index(const std::string& n) const {
  auto it = objects_.find(n);
  return it == objects_.end() ? -1 : it->second;
}

bool ModuleRuntime::cacheable(int module) const {
  return (modules_[module].flags & modules::ATTACHE_MODULE_NO_CACHE) == 0;
}

bool ModuleRuntime::supports_relaxed(int module) const {
  return (modules_[module].flags & modules::ATTACHE_MODULE_RELAXED) != 0;
}

void ModuleRuntime::init() {
  if (initialised_) return;
  initialised_ = true;
  for (OptionEntry& o : inits_) {
    ArgV args(*o.option);
    try {
      reinterpret_cast<modules::moduleInitType>(o.fn)(args.argc(), args.argv());
    } catch (...) {
      throw ModuleLoadError(option_label(*o.option) + ": module init function " +
                            describe_exception());
    }
  }
}

namespace {

modules::ParameterList call_params(const ModuleRuntime& rt, const ModuleDecl& decl,
                                   const std::vector<int>& args) {
  modules::ParameterList out;
  out.reserve(args.size());
  for (std::size_t i = 0; i < args.size(); ++i) {
    const TypedName& p = decl.params[i];
    out.emplace_back(p.name, rt.domain().types[p.types[0]].name,
                     rt.problem().objects[args[i]].name);
  }
  return out;
}

std::string call_string(const ModuleRuntime& rt, const ModuleDecl& decl,
                        const std::vector<int>& args) {
  std::string s = "[" + decl.name;
  for (int a : args) s += " " + rt.problem().objects[a].name;
  return s + "]";
}

}  // namespace

CheckResult ModuleRuntime::check(int module, const std::vector<int>& args,
                                 const StateAccessor& state, int relaxed) {
  const ModuleDecl& decl = domain_.modules[module];
  Entry& e = modules_[module];
  // Programmer errors (the parser guarantees kind and arity for the calls it produced); abort
  // rather than hand a module out-of-range parameters in a release build.
  if (decl.kind == ModuleKind::Effect || args.size() != decl.params.size()) std::abort();
  CheckResult r;
  CallContext ctx{this, &state, &r.reads};
  const modules::ParameterList params = call_params(*this, decl, args);
  const auto t0 = std::chrono::steady_clock::now();
  {
    ContextScope scope(&ctx);
    try {
      r.cost = reinterpret_cast<modules::conditionCheckerType>(e.fn)(params, &predicate_callback,
                                                                     &fluent_callback, relaxed);
    } catch (...) {
      r.status = ModuleCallStatus::Threw;
      r.error = e.label + " " + describe_exception() + " on " + call_string(*this, decl, args);
    }
  }
  r.seconds = seconds_since(t0);
  if (r.status == ModuleCallStatus::Ok && std::isnan(r.cost)) {
    r.status = ModuleCallStatus::BadResult;
    r.error = e.label + " returned NaN on " + call_string(*this, decl, args);
  }
  if (r.status != ModuleCallStatus::Ok) {
    r.cost = modules::INFINITE_COST;
    ++e.stats.failures;
    if (e.stats.first_error.empty()) e.stats.first_error = r.error;
  }
  ++e.stats.calls;
  e.stats.seconds += r.seconds;
  return r;
}

std::vector<std::pair<int, std::vector<int>>> ModuleRuntime::written_fluents(
    int module, const std::vector<int>& args) const {
  std::vector<std::pair<int, std::vector<int>>> out;
  for (const FluentTerm& f : domain_.modules[module].written) {
    std::vector<int> ground;
    for (const Term& t : f.args)
      ground.push_back(t.kind == Term::Kind::Variable ? args[t.slot] : t.object);
    out.emplace_back(f.function, std::move(ground));
  }
  return out;
}

EffectResult ModuleRuntime::apply_effect(int module, const std::vector<int>& args,
                                         const StateAccessor& state, std::vector<double>& written,
                                         int relaxed) {
  const ModuleDecl& decl = domain_.modules[module];
  Entry& e = modules_[module];
  if (decl.kind != ModuleKind::Effect || args.size() != decl.params.size() ||
      written.size() != decl.written.size()) {
    std::abort();  // programmer error, see the contract
  }
  EffectResult r;
  // The incoming values are an input the module may use.
  const auto targets = written_fluents(module, args);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    record(r.reads,
           StateRead{StateRead::Kind::Fluent, targets[i].first, targets[i].second, written[i]});
  }
  CallContext ctx{this, &state, &r.reads};
  const modules::ParameterList params = call_params(*this, decl, args);
  const std::size_t expected = written.size();
  const auto t0 = std::chrono::steady_clock::now();
  int applied = 0;
  {
    ContextScope scope(&ctx);
    try {
      applied = reinterpret_cast<modules::applyEffectType>(e.fn)(
          params, &predicate_callback, &fluent_callback, relaxed, written);
    } catch (...) {
      r.status = ModuleCallStatus::Threw;
      r.error = e.label + " " + describe_exception() + " on " + call_string(*this, decl, args);
    }
  }
  r.seconds = seconds_since(t0);
  if (r.status == ModuleCallStatus::Ok && written.size() != expected) {
    r.status = ModuleCallStatus::BadResult;
    r.error = e.label + " resized writtenVars from " + std::to_string(expected) + " to " +
              std::to_string(written.size()) + " on " + call_string(*this, decl, args);
    written.resize(expected);
  }
  r.apply = r.status == ModuleCallStatus::Ok && applied != 0;
  if (r.status != ModuleCallStatus::Ok) {
    ++e.stats.failures;
    if (e.stats.first_error.empty()) e.stats.first_error = r.error;
  }
  ++e.stats.calls;
  e.stats.seconds += r.seconds;
  return r;
}

std::vector<std::string> ModuleRuntime::exit(const std::vector<ExitPlanStep>& plan,
                                             const StateAccessor& initial) {
  std::vector<std::string> errors;
  if (exits_.empty()) return errors;
  modules::RawPlan raw;
  for (const ExitPlanStep& s : plan) {
    const Action& a = domain_.actions[s.action];
    modules::ParameterList params;
    for (std::size_t i = 0; i < s.args.size(); ++i) {
      params.emplace_back(a.params[i].name, domain_.types[a.params[i].types[0]].name,
                          problem_.objects[s.args[i]].name);
    }
    raw.emplace_back(a.name, params, s.start, s.duration);
  }
  ReadSet ignored;
  CallContext ctx{this, &initial, &ignored};
  ContextScope scope(&ctx);
  for (OptionEntry& o : exits_) {
    ArgV args(*o.option);
    try {
      reinterpret_cast<modules::moduleExitType>(o.fn)(raw, args.argc(), args.argv(),
                                                      &predicate_callback, &fluent_callback);
    } catch (...) {
      errors.push_back(option_label(*o.option) + ": module exit function " + describe_exception());
    }
  }
  return errors;
}

}  // namespace attache::symbolic
