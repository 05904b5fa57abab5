#include "planner/symbolic/module_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace attache::symbolic {

namespace fs = std::filesystem;

namespace {

constexpr const char* kEnvironmentVariable = "ATTACHE_MODULE_PATH";

std::vector<std::string> split_path_list(const char* value) {
  std::vector<std::string> out;
  if (!value) return out;
  std::string s(value);
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t end = s.find(':', start);
    const std::string part = s.substr(start, end == std::string::npos ? end : end - start);
    if (!part.empty()) out.push_back(part);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

std::string dl_error() {
  const char* e = dlerror();
  return e ? e : "unknown error";
}

std::string domain_folder(const std::string& domain_file) {
  if (domain_file.empty()) return "";
  fs::path folder = fs::path(domain_file).parent_path();
  return folder.empty() ? std::string(".") : folder.string();
}

}  // namespace

struct ModuleLoader::Library {
  void* handle = nullptr;
  std::string path;
  ~Library() {
    if (handle) dlclose(handle);
  }
};

ModuleLoader::ModuleLoader(ModuleSearchPath path) : path_(std::move(path)) {}

ModuleLoader::~ModuleLoader() = default;

std::vector<std::string> ModuleLoader::candidates(const std::string& library,
                                                  const std::string& domain_file) const {
  std::vector<std::string> out;
  const fs::path lib(library);
  if (lib.is_absolute()) {
    out.push_back(library);
    return out;
  }
  const std::string folder = domain_folder(domain_file);
  if (!folder.empty()) out.push_back((fs::path(folder) / lib).string());
  for (const std::string& d : path_.dirs) out.push_back((fs::path(d) / lib).string());
  if (path_.use_environment) {
    for (const std::string& d : split_path_list(std::getenv(kEnvironmentVariable))) {
      out.push_back((fs::path(d) / lib).string());
    }
  }
  return out;
}

ModuleLoader::Library& ModuleLoader::open(const std::string& library,
                                          const std::string& domain_file, const std::string& who) {
  const auto key = std::make_pair(library, domain_folder(domain_file));
  auto known = resolved_.find(key);
  if (known != resolved_.end()) return *libraries_.at(known->second);

  std::string file;
  for (const std::string& c : candidates(library, domain_file)) {
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) {
      file = fs::weakly_canonical(c, ec).string();
      if (ec) file = c;
      break;
    }
  }
  const bool linker_search = file.empty() && library.find('/') == std::string::npos;
  if (file.empty() && !linker_search) {
    std::string tried;
    for (const std::string& c : candidates(library, domain_file)) tried += "\n  " + c;
    throw ModuleLoadError(who + ": library '" + library + "' not found; tried:" + tried +
                          "\n(add a directory with --module-path or " + kEnvironmentVariable + ")");
  }
  const std::string target = linker_search ? library : file;
  auto it = libraries_.find(target);
  if (it == libraries_.end()) {
    dlerror();
    void* handle = dlopen(target.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const std::string why = dl_error();
      std::string message = who + ": cannot load library '" + library + "': " + why;
      if (linker_search) {
        message += "\nnot found in:";
        for (const std::string& c : candidates(library, domain_file)) message += "\n  " + c;
        message += "\n  the system library path (LD_LIBRARY_PATH)";
        message +=
            std::string("\n(add a directory with --module-path or ") + kEnvironmentVariable + ")";
      }
      throw ModuleLoadError(message);
    }
    auto lib = std::make_unique<Library>();
    lib->handle = handle;
    lib->path = target;
    it = libraries_.emplace(target, std::move(lib)).first;
  }
  resolved_[key] = target;
  return *it->second;
}

void* ModuleLoader::resolve_optional(const std::string& library, const std::string& function,
                                     const std::string& domain_file, const std::string& who) {
  Library& lib = open(library, domain_file, who);
  dlerror();
  void* sym = dlsym(lib.handle, function.c_str());
  dlerror();
  return sym;
}

void* ModuleLoader::resolve(const std::string& library, const std::string& function,
                            const std::string& domain_file, const std::string& who) {
  void* sym = resolve_optional(library, function, domain_file, who);
  if (!sym) {
    throw ModuleLoadError(who + ": function '" + function + "' not found in " +
                          opened_path(library, domain_file) +
                          " (module functions must be exported with extern \"C\"; names are "
                          "case-sensitive)");
  }
  return sym;
}

std::string ModuleLoader::opened_path(const std::string& library,
                                      const std::string& domain_file) const {
  auto it = resolved_.find(std::make_pair(library, domain_folder(domain_file)));
  return it == resolved_.end() ? std::string() : it->second;
}

}  // namespace attache::symbolic
