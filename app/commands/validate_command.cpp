#include "app/commands/validate_command.h"

#include <iostream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>

#include "app/commands/command.h"
#include "core/error.h"
#include "planner/symbolic/module_runtime.h"
#include "planner/symbolic/pddl_parser.h"
#include "planner/symbolic/plan_reader.h"
#include "planner/symbolic/plan_validator.h"

namespace attache::cli {
namespace {

using namespace attache::symbolic;

constexpr int kJsonIndent = 2;
constexpr const char* kStdinName = "<stdin>";

std::string format(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

nlohmann::json module_stats_json(const Domain& domain, const ModuleRuntime* modules) {
  nlohmann::json list = nlohmann::json::array();
  if (!modules) return list;
  for (std::size_t m = 0; m < domain.modules.size(); ++m) {
    const ModuleStats& s = modules->stats(static_cast<int>(m));
    list.push_back({{"module", domain.modules[m].name},
                    {"library", modules->library_path(static_cast<int>(m))},
                    {"calls", s.calls},
                    {"failures", s.failures},
                    {"seconds", s.seconds}});
  }
  return list;
}

}  // namespace

int run_validate(const ValidateOptions& o, std::istream& in, std::ostream& out, std::ostream& err) {
  std::vector<Warning> warnings;
  const Domain domain = parse_domain_file(o.domain, warnings);
  const Problem problem = parse_problem_file(o.problem, domain, warnings);
  for (const Warning& w : warnings) err << w.str() << "\n";

  Plan plan;
  if (o.plan == "-") {
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    plan = read_plan(text, kStdinName, domain, problem);
  } else {
    plan = read_plan_file(o.plan, domain, problem);
  }

  std::unique_ptr<ModuleRuntime> modules;
  if (!domain.modules.empty() || !problem.module_options.empty()) {
    modules = std::make_unique<ModuleRuntime>(domain, problem, ModuleSearchPath{o.module_path});
    modules->init();
  }
  PlanValidator validator(domain, problem, modules.get());
  const ValidationResult r = validator.validate(plan);
  for (const std::string& w : r.warnings) err << "warning: " << w << "\n";

  std::string step_text;
  if (r.failed_step >= 0) {
    const PlanStep& s = plan.steps[r.failed_step];
    step_text = step_action_string(domain, problem, s);
  }
  if (o.json) {
    nlohmann::json j{{"valid", r.valid},
                     {"steps", plan.steps.size()},
                     {"steps_applied", r.steps_applied},
                     {"makespan", r.makespan},
                     {"modules", module_stats_json(domain, modules.get())},
                     {"warnings", r.warnings}};
    if (r.has_metric) j["metric"] = r.metric;
    if (!r.valid) {
      nlohmann::json f{{"reason", r.reason}, {"location", r.step_where.str()}};
      if (r.failed_step >= 0) {
        f["step"] = r.failed_step + 1;
        f["action"] = step_text;
      } else {
        f["step"] = nullptr;
      }
      if (r.culprit_where.line > 0) f["culprit"] = r.culprit_where.str();
      j["failure"] = f;
    }
    out << j.dump(kJsonIndent) << "\n";
  } else if (r.valid) {
    out << "Plan valid: " << plan.steps.size() << " step" << (plan.steps.size() == 1 ? "" : "s")
        << ", makespan " << format(r.makespan);
    if (r.has_metric) out << ", metric " << format(r.metric);
    out << "\n";
  } else {
    out << r.step_where.str() << ": plan invalid: ";
    if (r.failed_step >= 0) out << "step " << r.failed_step + 1 << " " << step_text << ": ";
    out << r.reason;
    if (r.culprit_where.line > 0) out << " [" << r.culprit_where.str() << "]";
    out << "\n";
  }
  return static_cast<int>(r.valid ? ExitCode::Success : ExitCode::Invalid);
}

void add_validate_command(CLI::App& app, CommandContext& ctx) {
  auto opts = std::make_shared<ValidateOptions>();
  CLI::App* sub = app.add_subcommand(
      "validate",
      "Replay a plan (IPC format) from the initial state and check every condition, module "
      "condition and the goal; exit 0 if valid, 5 if not");
  sub->add_option("domain", opts->domain, "PDDL/M domain file")->required();
  sub->add_option("problem", opts->problem, "PDDL/M problem file")->required();
  sub->add_option("plan", opts->plan, "Plan file in IPC format, or - for standard input")
      ->required();
  sub->add_option("--module-path", opts->module_path,
                  "Folder searched for module libraries (repeatable; after the domain's folder, "
                  "before ATTACHE_MODULE_PATH)");
  sub->add_flag("--json", opts->json, "Print one JSON object instead of text");
  sub->callback([opts, &ctx] { ctx.exit_code = run_validate(*opts, std::cin, ctx.out, ctx.err); });
}

}  // namespace attache::cli
