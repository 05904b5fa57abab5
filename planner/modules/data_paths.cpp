#include "planner/modules/data_paths.h"

#include <cstdlib>
#include <filesystem>

#include "core/error.h"

namespace attache::manipulation {
namespace {
namespace fs = std::filesystem;
constexpr const char* kDomainFile = "scenes/domains/manipulation.pddl";
}  // namespace

std::vector<std::string> data_path_candidates(const std::string& path,
                                              const std::string& base_dir) {
  if (fs::path(path).is_absolute()) return {path};
  std::vector<std::string> out;
  if (!base_dir.empty()) out.push_back((fs::path(base_dir) / path).string());
  out.push_back(path);
  if (const char* data = std::getenv("ATTACHE_DATA_DIR"); data && *data)
    out.push_back((fs::path(data) / path).string());
  out.push_back((fs::path(ATTACHE_SOURCE_DIR) / path).string());
  return out;
}

std::string resolve_data_path(const std::string& path, const std::string& base_dir) {
  const std::vector<std::string> candidates = data_path_candidates(path, base_dir);
  std::error_code ec;
  for (const std::string& c : candidates)
    if (fs::is_regular_file(c, ec)) return c;
  std::string tried;
  for (const std::string& c : candidates) tried += (tried.empty() ? "" : ", ") + c;
  throw FileNotFoundError(path, "no such file (tried " + tried + ")");
}

std::string default_domain_path() {
  return resolve_data_path(kDomainFile);
}

}  // namespace attache::manipulation
