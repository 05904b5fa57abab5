#include "planner/modules/module_options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace attache::manipulation {
namespace {

double parse_double(const std::string& key, const std::string& value) {
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || end == nullptr || *end != '\0' || !(v >= 0) || v == HUGE_VAL)
    throw std::invalid_argument("module option " + key + "=" + value +
                                ": expected a non-negative number");
  return v;
}

std::uint64_t parse_unsigned(const std::string& key, const std::string& value,
                             std::uint64_t max = std::numeric_limits<std::uint64_t>::max()) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(value.c_str(), &end, 10);
  if (value.empty() || value[0] == '-' || end == nullptr || *end != '\0')
    throw std::invalid_argument("module option " + key + "=" + value +
                                ": expected a non-negative integer");
  // strtoull saturates on overflow; a count cast to int must not wrap to 0 or negative.
  if (errno == ERANGE || v > max)
    throw std::invalid_argument("module option " + key + "=" + value + ": at most " +
                                std::to_string(max));
  return v;
}

constexpr std::uint64_t kMaxCount = std::numeric_limits<int>::max();

}  // namespace

std::vector<double> attempt_shares(int attempts) {
  if (attempts <= 1) return {1.0};
  std::vector<double> shares;
  double share = std::ldexp(1.0, -(attempts - 1));
  shares.push_back(share);
  for (int i = 1; i < attempts; ++i) {
    shares.push_back(share);
    share *= 2;
  }
  return shares;
}

ModuleOptions parse_module_options(const std::vector<std::string>& args) {
  ModuleOptions o;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    const std::size_t eq = a.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("module option '" + a + "': expected key=value");
    const std::string key = a.substr(0, eq);
    const std::string value = a.substr(eq + 1);
    if (key == "scene") {
      if (value.empty()) throw std::invalid_argument("module option scene=: empty path");
      o.scene = value;
    } else if (key == "seed") {
      o.seed = parse_unsigned(key, value);
    } else if (key == "safety") {
      o.safety_distance = parse_double(key, value);
    } else if (key == "budget") {
      o.call_budget_seconds = parse_double(key, value);
    } else if (key == "work") {
      o.call_work = parse_unsigned(key, value);
    } else if (key == "threads") {
      o.threads = static_cast<unsigned>(parse_unsigned(key, value, kMaxCount));
    } else if (key == "nodes") {
      o.initial_nodes = static_cast<int>(parse_unsigned(key, value, kMaxCount));
    } else if (key == "grow") {
      const std::uint64_t n = parse_unsigned(key, value, kMaxCount);
      if (n == 0) throw std::invalid_argument("module option grow=0: expected at least 1 node");
      o.growth_batch = static_cast<int>(n);
    } else if (key == "attempts") {
      const std::uint64_t n = parse_unsigned(key, value, kMaxAttempts);
      if (n == 0)
        throw std::invalid_argument("module option attempts=0: expected at least 1 attempt");
      o.attempts = static_cast<int>(n);
    } else if (key == "goals") {
      const std::uint64_t n = parse_unsigned(key, value, kMaxGoalCandidates);
      if (n == 0) throw std::invalid_argument("module option goals=0: expected at least 1 goal");
      o.goal_candidates = static_cast<int>(n);
    } else if (key == "trees") {
      const double f = parse_double(key, value);
      if (!(f > 0.0 && f <= 1.0))
        throw std::invalid_argument("module option trees=" + value +
                                    ": expected a share of the work budget in (0, 1]");
      o.tree_work_fraction = f;
    } else if (key == "knowledge" || key == "home" || key == "reuse" || key == "prefer" ||
               key == "informed") {
      if (value != "0" && value != "1")
        throw std::invalid_argument("module option " + key + "=" + value + ": expected 0 or 1");
      (key == "home"       ? o.home
       : key == "reuse"    ? o.reuse
       : key == "prefer"   ? o.prefer_known
       : key == "informed" ? o.informed
                           : o.knowledge) = value == "1";
    } else if (key == "dir") {
      o.base_dir = value;
    } else {
      throw std::invalid_argument(
          "module option '" + key +
          "' is unknown (known: scene, seed, safety, budget, work, threads, "
          "nodes, grow, attempts, goals, trees, knowledge, informed, prefer, home, reuse, dir)");
    }
  }
  if (o.scene.empty()) throw std::invalid_argument("module options name no scene (scene=FILE)");
  return o;
}

}  // namespace attache::manipulation
