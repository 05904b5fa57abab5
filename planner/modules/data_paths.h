#pragma once
// Finding bundled data (scenes, domains) and user files named relative to another file.

#include <string>
#include <vector>

namespace attache::manipulation {

/// Where a relative `path` is looked for, in order: `base_dir/path` (if base_dir is not empty),
/// the working directory, $ATTACHE_DATA_DIR/path, then the source tree the program was built
/// from. An absolute path is the only candidate.
std::vector<std::string> data_path_candidates(const std::string& path,
                                              const std::string& base_dir = "");

/// The first candidate that exists. Throws attache::FileNotFoundError naming every path tried.
std::string resolve_data_path(const std::string& path, const std::string& base_dir = "");

/// The bundled manipulation domain, scenes/domains/manipulation.pddl.
std::string default_domain_path();

}  // namespace attache::manipulation
