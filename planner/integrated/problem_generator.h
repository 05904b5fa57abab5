#pragma once
// PDDL/M problems for the manipulation domain, generated from a scene and a goal formula: the
// objects, the initial predicates and every numeric fluent come from the scene (encoded as
// planner/modules/domain_encoding.h defines), the module options name the scene file, seed,
// safety distance and per-call budget for the module library.

#include <cstdint>
#include <optional>
#include <string>

#include "core/scene.h"
#include "planner/modules/domain_encoding.h"
#include "planner/symbolic/pddl_ast.h"

namespace attache::integrated {

/// File name of the manipulation module library as the domain names it.
inline constexpr const char* kModuleLibrary = "libattache_manipulation.so";

struct ProblemOptions {
  std::string name;  ///< (problem NAME); empty = derived from the scene name
  std::string goal;  ///< a PDDL goal description, e.g. "(and (on red_box table2_p1))"
  /// How the module options refer to the scene file (as written into the problem). Relative
  /// paths are resolved by the module against the problem's folder (when the integrated planner
  /// runs it), the working directory, $ATTACHE_DATA_DIR and the source tree.
  std::string scene_reference;
  std::uint64_t seed = 1;
  std::optional<double> safety_distance;  ///< unset: the scene's own
  double call_budget_seconds = 0;         ///< per module call; <= 0: the module's default
  std::string comment;                    ///< optional header comment (one or more lines)
};

/// Problem text in PDDL/M. Does not check the goal (parse the text against the domain for that).
/// Numbers are written with 17 significant digits, so fluents read back bit-exact.
std::string generate_problem(const Scene& scene, const manipulation::DomainEncoding& encoding,
                             const ProblemOptions& options);

/// 1-based line on which generate_problem() writes the goal formula, which starts at column
/// kGoalColumn; lets callers map parse errors back to the user's --goal text.
int goal_line(const std::string& problem_text);
inline constexpr int kGoalColumn = 5;

/// Parses generated problem text against `domain`. A ParseError inside the goal is rethrown located
/// in the user's goal text ("--goal:1:COLUMN: error: ..."), anything else names `source`.
symbolic::Problem parse_generated_problem(const std::string& text, const std::string& source,
                                          const symbolic::Domain& domain,
                                          std::vector<symbolic::Warning>& warnings);

/// A string as a scene reference for ProblemOptions: relative to the source tree / data dir when
/// the file lies inside it (so bundled problems work from any working directory), else absolute.
std::string scene_reference_for(const std::string& scene_path);

}  // namespace attache::integrated
