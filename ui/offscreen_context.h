#pragma once
// A headless OpenGL 3.3 core context (OSMesa, software rasterizer: no display, no GPU).

#include <memory>
#include <string>

#include "ui/gl_loader.h"

namespace attache::ui {

/// Owns one OSMesa context. Move-only; not thread-safe (make_current binds it to the calling
/// thread, and all GL calls must then come from that thread).
class OffscreenContext {
 public:
  /// Creates a core-profile context of at least OpenGL 3.3. Throws RenderError when OSMesa
  /// cannot provide one.
  OffscreenContext();
  ~OffscreenContext();
  OffscreenContext(OffscreenContext&&) noexcept;
  OffscreenContext& operator=(OffscreenContext&&) noexcept;

  /// Binds the context to the calling thread. Rendering goes to framebuffer objects; the
  /// context's own (tiny) default framebuffer is never read.
  void make_current();
  /// OSMesaGetProcAddress, for Renderer::initialize().
  GlProcLoader loader() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace attache::ui
