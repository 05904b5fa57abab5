#pragma once
// Finds and opens PDDL/M module libraries and resolves their functions. Knows nothing about
// states or calling conventions; planner/symbolic/module_runtime.h builds on it.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"

namespace attache::symbolic {

/// Where module libraries are searched, in this order, for a library written as `lib`:
///  1. `lib` itself if it is an absolute path;
///  2. `<folder of the domain file>/lib`;
///  3. `<dir>/lib` for each dir in `dirs` (the CLI's --module-path, in the order given);
///  4. `<dir>/lib` for each dir of the ATTACHE_MODULE_PATH environment variable (':'-separated),
///     when `use_environment`;
///  5. if `lib` contains no '/': the dynamic linker's own search (LD_LIBRARY_PATH, rpath,
///     system directories) — what TFD/M relies on.
struct ModuleSearchPath {
  std::vector<std::string> dirs;
  bool use_environment = true;
};

/// Opens each library once (dlopen with RTLD_NOW | RTLD_LOCAL) and keeps it loaded for the
/// loader's lifetime. Not thread-safe; one loader per planning run.
class ModuleLoader {
 public:
  explicit ModuleLoader(ModuleSearchPath path = {});
  ~ModuleLoader();
  ModuleLoader(const ModuleLoader&) = delete;
  ModuleLoader& operator=(const ModuleLoader&) = delete;

  /// The candidate paths for `library` in search order (step 5 is not listed).
  std::vector<std::string> candidates(const std::string& library,
                                      const std::string& domain_file) const;

  /// Resolves `function` in `library`. `who` names the requester for messages, e.g.
  /// "domain.pddl:7:5: module 'checkTransit'". Throws ModuleLoadError when the library cannot be
  /// found or opened (listing every path tried and the linker's message) or the symbol is
  /// missing. Returns a non-null address.
  void* resolve(const std::string& library, const std::string& function,
                const std::string& domain_file, const std::string& who);

  /// Like resolve, but returns nullptr when the symbol is missing (optional entry points).
  /// Still throws if the library itself cannot be opened.
  void* resolve_optional(const std::string& library, const std::string& function,
                         const std::string& domain_file, const std::string& who);

  /// The file actually opened for `library` (after a successful resolve), else "".
  std::string opened_path(const std::string& library, const std::string& domain_file) const;

 private:
  struct Library;
  Library& open(const std::string& library, const std::string& domain_file, const std::string& who);

  ModuleSearchPath path_;
  /// Keyed by the resolved file (or the bare name for linker search), so two spellings of one
  /// file share a handle.
  std::map<std::string, std::unique_ptr<Library>> libraries_;
  /// (library as written, domain folder) → key into libraries_.
  std::map<std::pair<std::string, std::string>, std::string> resolved_;
};

}  // namespace attache::symbolic
