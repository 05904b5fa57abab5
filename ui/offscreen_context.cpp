#include "ui/offscreen_context.h"

#include <GL/osmesa.h>

#include <vector>

#include "ui/render_error.h"

namespace attache::ui {

namespace {
// The default framebuffer only has to exist; everything renders into FBOs.
constexpr int kDummySize = 16;
constexpr int kDepthBits = 24;
}  // namespace

struct OffscreenContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer = std::vector<unsigned char>(kDummySize * kDummySize * 4);
  ~Impl() {
    if (context) OSMesaDestroyContext(context);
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
  impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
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
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, kDummySize,
                         kDummySize)) {
    throw RenderError("OSMesaMakeCurrent failed");
  }
}

GlProcLoader OffscreenContext::loader() const {
  return [](const char* name) { return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name)); };
}

}  // namespace attache::ui
