#include "ui/offscreen_context.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <string>
#include <vector>

#include "ui/render_error.h"

namespace attache::ui {

namespace {
// The default framebuffer only has to exist; everything renders into FBOs.
constexpr int kDummySize = 16;
constexpr int kDepthBits = 24;

/// libOSMesa, opened on first use rather than linked: it pulls in libLLVM, whose relocations
/// alone cost every attache-cli process ~45 MB of resident memory, rendering or not.
struct OsMesa {
  decltype(&OSMesaCreateContextAttribs) create = nullptr;
  decltype(&OSMesaDestroyContext) destroy = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
  std::string error;  ///< why it could not be loaded ("" if it was)

  OsMesa() {
    void* lib = nullptr;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"})
      if ((lib = dlopen(name, RTLD_NOW | RTLD_LOCAL)) != nullptr) break;
    if (lib == nullptr) {
      const char* e = dlerror();
      error = std::string("cannot load libOSMesa.so.8 (install libosmesa6): ") +
              (e ? e : "unknown error");
      return;
    }
    create = reinterpret_cast<decltype(create)>(dlsym(lib, "OSMesaCreateContextAttribs"));
    destroy = reinterpret_cast<decltype(destroy)>(dlsym(lib, "OSMesaDestroyContext"));
    make_current = reinterpret_cast<decltype(make_current)>(dlsym(lib, "OSMesaMakeCurrent"));
    get_proc_address =
        reinterpret_cast<decltype(get_proc_address)>(dlsym(lib, "OSMesaGetProcAddress"));
    if (!create || !destroy || !make_current || !get_proc_address)
      error = "libOSMesa lacks OSMesaCreateContextAttribs (Mesa >= 12 is needed)";
  }
};

/// Loaded once, kept for the process's lifetime (contexts and GL function pointers point
/// into it). Throws RenderError if it cannot be loaded.
const OsMesa& osmesa() {
  static const OsMesa lib;
  if (!lib.error.empty()) throw RenderError(lib.error);
  return lib;
}

}  // namespace

struct OffscreenContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer = std::vector<unsigned char>(kDummySize * kDummySize * 4);
  ~Impl() {
    if (context) osmesa().destroy(context);
  }
};

OffscreenContext::OffscreenContext() : impl_(std::make_unique<Impl>()) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            kDepthBits,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  impl_->context = osmesa().create(attributes, nullptr);
  if (!impl_->context) {
    throw RenderError(
        "OSMesa could not create an OpenGL 3.3 core context (is libosmesa6 from Mesa >= 12 "
        "installed?)");
  }
  make_current();
}

OffscreenContext::~OffscreenContext() = default;

OffscreenContext::OffscreenContext(OffscreenContext&&) noexcept = default;
OffscreenContext& OffscreenContext::operator=(OffscreenContext&&) noexcept = default;

void OffscreenContext::make_current() {
  if (!osmesa().make_current(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, kDummySize,
                             kDummySize)) {
    throw RenderError("OSMesaMakeCurrent failed");
  }
}

GlProcLoader OffscreenContext::loader() const {
  return [](const char* name) { return reinterpret_cast<GlProc>(osmesa().get_proc_address(name)); };
}

}  // namespace attache::ui
