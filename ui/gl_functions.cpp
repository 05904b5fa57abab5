#include "ui/gl_functions.h"

#include <cstdio>
#include <string>

#include "ui/render_error.h"

namespace attache::ui {

namespace {
constexpr int kRequiredMajor = 3;
constexpr int kRequiredMinor = 3;
}  // namespace

void GlFunctions::load(const GlProcLoader& loader) {
  std::string missing;
#define ATTACHE_GL_RESOLVE(ret, name, params)                  \
  name = reinterpret_cast<decltype(name)>(loader("gl" #name)); \
  if (!name) missing += (missing.empty() ? "gl" : ", gl") + std::string(#name);
  ATTACHE_GL_FUNCTIONS(ATTACHE_GL_RESOLVE)
#undef ATTACHE_GL_RESOLVE
  if (!missing.empty()) {
    throw RenderError("the OpenGL context lacks required functions: " + missing);
  }
  GLint major = 0, minor = 0;
  GetIntegerv(GL_MAJOR_VERSION, &major);
  GetIntegerv(GL_MINOR_VERSION, &minor);
  if (major < kRequiredMajor || (major == kRequiredMajor && minor < kRequiredMinor)) {
    const auto* version = GetString(GL_VERSION);
    throw RenderError("OpenGL 3.3 core is required, the context provides " +
                      std::string(version ? reinterpret_cast<const char*>(version) : "unknown"));
  }
}

}  // namespace attache::ui
