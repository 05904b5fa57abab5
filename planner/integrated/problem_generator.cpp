#include "planner/integrated/problem_generator.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "core/error.h"
#include "planner/symbolic/pddl_parser.h"

namespace attache::integrated {
namespace {

namespace fs = std::filesystem;

constexpr const char* kGoalMarker = "(:goal";

std::string number(double v) {
  if (v == 0) return "0";  // also turns -0 into 0
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string sanitized_name(const std::string& raw) {
  std::string out;
  for (char c : raw) {
    const unsigned char u = static_cast<unsigned char>(c);
    out += std::isalnum(u) || c == '-' || c == '_' ? static_cast<char>(std::tolower(u)) : '-';
  }
  if (out.empty() || !std::isalpha(static_cast<unsigned char>(out[0]))) out = "p-" + out;
  return out;
}

}  // namespace

std::string generate_problem(const Scene& scene, const manipulation::DomainEncoding& enc,
                             const ProblemOptions& options) {
  std::ostringstream s;
  if (!options.comment.empty()) {
    std::istringstream lines(options.comment);
    for (std::string line; std::getline(lines, line);) s << "; " << line << "\n";
  }
  const std::string name =
      sanitized_name(options.name.empty() ? scene.name + "-problem" : options.name);
  s << "(define (problem " << name << ")\n  (:domain manipulation)\n";

  s << "  (:objects\n";
  if (!enc.movables().empty()) {
    s << "   ";
    for (const std::string& m : enc.movables()) s << " " << m;
    s << " - movable\n";
  }
  if (!enc.places().empty()) {
    s << "   ";
    for (const manipulation::EncodedPlace& p : enc.places()) s << " " << p.name;
    s << " - place\n";
  }
  if (!enc.grasps().empty()) {
    s << "   ";
    for (const std::string& g : enc.grasps()) s << " " << g;
    s << " - grasp\n";
  }
  s << "  )\n";

  s << "  (:init\n    (handempty)\n";
  for (std::size_t m = 0; m < enc.movables().size(); ++m)
    s << "    (on " << enc.movables()[m] << " " << enc.places()[enc.initial_place(m)].name << ")\n";
  for (std::size_t m = 0; m < enc.movables().size(); ++m)
    for (int g : enc.grasp_ids(static_cast<int>(m)))
      s << "    (graspable " << enc.movables()[m] << " " << enc.grasps()[g] << ")\n";
  const std::vector<std::string> arm = enc.arm_fluents();
  for (std::size_t i = 0; i < arm.size(); ++i)
    s << "    (= (" << arm[i] << ") "
      << number(i < static_cast<std::size_t>(scene.q_initial.size()) ? scene.q_initial[i] : 0.0)
      << ")\n";
  for (std::size_t m = 0; m < enc.movables().size(); ++m) {
    const auto v = manipulation::encode_pose(scene.movables[m].X_WO);
    s << "   ";
    for (int k = 0; k < manipulation::kPoseFluents; ++k)
      s << " (= (" << manipulation::pose_fluent(k) << " " << enc.movables()[m] << ") "
        << number(v[k]) << ")";
    s << "\n";
  }
  s << "  )\n";

  s << "  " << kGoalMarker << "\n" << std::string(kGoalColumn - 1, ' ') << options.goal << ")\n";
  s << "  (:metric minimize (total-time))\n";

  s << "  (:moduleoptions\n    (initManipulation@" << kModuleLibrary
    << " scene=" << options.scene_reference << " seed=" << options.seed;
  if (options.safety_distance) s << " safety=" << number(*options.safety_distance);
  if (options.call_budget_seconds > 0) s << " budget=" << number(options.call_budget_seconds);
  s << "))\n";
  s << "  (:moduleexitoptions (exitManipulation@" << kModuleLibrary << ")))\n";
  return s.str();
}

int goal_line(const std::string& text) {
  const std::size_t at = text.find(kGoalMarker);
  if (at == std::string::npos) return 0;
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n';
  return line + 1;
}

symbolic::Problem parse_generated_problem(const std::string& text, const std::string& source,
                                          const symbolic::Domain& domain,
                                          std::vector<symbolic::Warning>& warnings) {
  try {
    return symbolic::parse_problem(text, source, domain, warnings);
  } catch (const ParseError& e) {
    if (e.where().file == source && e.where().line == goal_line(text)) {
      const int column = std::max(1, e.where().column - (kGoalColumn - 1));
      throw ParseError(SourceLocation{"--goal", 1, column}, e.message());
    }
    throw;
  }
}

std::string scene_reference_for(const std::string& scene_path) {
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(fs::absolute(scene_path), ec);
  if (ec) return scene_path;
  std::vector<fs::path> roots;
  if (const char* data = std::getenv("ATTACHE_DATA_DIR")) roots.emplace_back(data);
  roots.emplace_back(ATTACHE_SOURCE_DIR);
  for (const fs::path& root : roots) {
    const fs::path canonical_root = fs::weakly_canonical(root, ec);
    if (ec) continue;
    const fs::path rel = file.lexically_relative(canonical_root);
    if (!rel.empty() && *rel.begin() != "..") return rel.generic_string();
  }
  return file.string();
}

}  // namespace attache::integrated
