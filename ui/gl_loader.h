#pragma once
// How a host hands the renderer its OpenGL entry points. Free of GL headers so that hosts
// (the Qt view, the OSMesa context) can include it next to their own GL headers.

#include <functional>

namespace attache::ui {

/// Generic function pointer as returned by getProcAddress implementations.
using GlProc = void (*)();

/// Returns the address of the named GL function ("glClear") for the current context, or
/// nullptr. Called only during Renderer::initialize(), on the thread owning the context.
using GlProcLoader = std::function<GlProc(const char* name)>;

}  // namespace attache::ui
