#include "app/commands/problem_command.h"

#include <memory>

#include "app/commands/command.h"
#include "app/commands/option_checks.h"
#include "core/error.h"
#include "core/output_file.h"
#include "core/scene_loader.h"
#include "planner/integrated/problem_generator.h"
#include "planner/modules/data_paths.h"
#include "planner/modules/domain_encoding.h"
#include "planner/symbolic/pddl_parser.h"

namespace attache::cli {

void add_problem_command(CLI::App& app, CommandContext& ctx) {
  struct Options {
    std::string scene;
    std::string goal;
    std::string name;
    std::string output;
    std::string domain;
    std::string comment;
    std::uint64_t seed = 1;
    double safety = -1;
    double budget = 0;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "problem", "Write the manipulation problem (PDDL/M) for a scene and a goal formula");
  sub->add_option("scene", opts->scene, "Scene file (YAML)")->required();
  sub->add_option("--goal", opts->goal,
                  "PDDL goal, e.g. \"(and (on red_box table2_p1))\"; default: the scene's "
                  "default_goal");
  sub->add_option("--name", opts->name, "Problem name (default: <scene>-problem)");
  sub->add_option("-o,--output", opts->output, "Write to FILE instead of stdout");
  sub->add_option(
      "--domain", opts->domain,
      "Domain to check the problem against (default: scenes/domains/manipulation.pddl)");
  sub->add_option("--seed", opts->seed, "Seed the module options give the geometric planner");
  sub->add_option("--safety-distance", opts->safety,
                  "Safety distance [m] for the module (default: the scene's)")
      ->check(non_negative_number());
  sub->add_option("--budget", opts->budget,
                  "Planning budget per module call [s] (default: the module's)")
      ->check(non_negative_number());
  sub->add_option("--comment", opts->comment, "Comment written at the top of the file");
  sub->callback([opts, &ctx] {
    const Scene scene = load_scene(opts->scene);
    const manipulation::DomainEncoding encoding(scene);
    integrated::ProblemOptions p;
    p.name = opts->name.empty() ? scene.name + "-problem" : opts->name;
    p.goal = opts->goal.empty() ? scene.options.default_goal : opts->goal;
    if (p.goal.empty())
      throw UsageError("problem: " + opts->scene + " has no default_goal; pass --goal");
    p.scene_reference = integrated::scene_reference_for(opts->scene);
    p.seed = opts->seed;
    if (opts->safety >= 0) p.safety_distance = opts->safety;
    p.call_budget_seconds = opts->budget;
    p.comment = opts->comment;
    const std::string text = integrated::generate_problem(scene, encoding, p);

    // Never write a problem the planner would reject: parse it against the domain first.
    std::vector<symbolic::Warning> warnings;
    const std::string domain_path =
        opts->domain.empty() ? manipulation::default_domain_path() : opts->domain;
    const symbolic::Domain domain = symbolic::parse_domain_file(domain_path, warnings);
    integrated::parse_generated_problem(text, "<problem generated from " + opts->scene + ">",
                                        domain, warnings);
    for (const symbolic::Warning& w : warnings) ctx.err << w.str() << "\n";

    if (opts->output.empty()) {
      ctx.out << text;
    } else {
      write_file_atomically(opts->output, text);
    }
    ctx.exit_code = static_cast<int>(ExitCode::Success);
  });
}

}  // namespace attache::cli
