#include "ui/offscreen_renderer.h"

#include <algorithm>
#include <cassert>
#include <cstring>

#include "ui/gl_functions.h"
#include "ui/render_error.h"

namespace attache::ui {

struct OffscreenRenderer::Impl {
  OffscreenContext context;
  GlFunctions gl;
  Renderer renderer;
  int samples = 1;
  int width = 0, height = 0;
  // Multisampled target, and the single-sampled one it resolves into for read-back.
  GLuint msaa_fbo = 0, msaa_color = 0, msaa_depth = 0;
  GLuint resolve_fbo = 0, resolve_color = 0, resolve_depth = 0;

  void resize(int w, int h);
  void delete_targets();
  ~Impl() {
    context.make_current();
    delete_targets();
    renderer.release();
  }
};

namespace {

void check_complete(const GlFunctions& gl, const char* what) {
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw RenderError(std::string(what) + " framebuffer incomplete (status 0x" +
                      std::to_string(static_cast<unsigned>(status)) + ")");
  }
}

}  // namespace

OffscreenRenderer::OffscreenRenderer(int samples) : impl_(std::make_unique<Impl>()) {
  const GlProcLoader loader = impl_->context.loader();
  impl_->gl.load(loader);
  impl_->renderer.initialize(loader);
  GLint max_samples = 1;
  impl_->gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  impl_->samples = std::clamp(samples, 1, std::max(1, int(max_samples)));
}

OffscreenRenderer::~OffscreenRenderer() = default;

Renderer& OffscreenRenderer::renderer() {
  return impl_->renderer;
}

int OffscreenRenderer::samples() const {
  return impl_->samples;
}

void OffscreenRenderer::Impl::delete_targets() {
  if (!gl.DeleteFramebuffers) return;  // entry points never loaded
  const GLuint fbos[] = {msaa_fbo, resolve_fbo};
  gl.DeleteFramebuffers(2, fbos);
  const GLuint rbs[] = {msaa_color, msaa_depth, resolve_color, resolve_depth};
  gl.DeleteRenderbuffers(4, rbs);
  msaa_fbo = resolve_fbo = msaa_color = msaa_depth = resolve_color = resolve_depth = 0;
  width = height = 0;
}

void OffscreenRenderer::Impl::resize(int w, int h) {
  if (w == width && h == height) return;
  delete_targets();
  auto make_target = [&](GLuint& fbo, GLuint& color, GLuint& depth, int n) {
    gl.GenFramebuffers(1, &fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.GenRenderbuffers(1, &color);
    gl.BindRenderbuffer(GL_RENDERBUFFER, color);
    if (n > 1) {
      gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, n, GL_RGBA8, w, h);
    } else {
      gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    }
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    gl.GenRenderbuffers(1, &depth);
    gl.BindRenderbuffer(GL_RENDERBUFFER, depth);
    if (n > 1) {
      gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, n, GL_DEPTH_COMPONENT24, w, h);
    } else {
      gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    }
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  };
  make_target(resolve_fbo, resolve_color, resolve_depth, 1);
  check_complete(gl, "off-screen");
  if (samples > 1) {
    make_target(msaa_fbo, msaa_color, msaa_depth, samples);
    check_complete(gl, "multisampled off-screen");
  }
  gl.BindRenderbuffer(GL_RENDERBUFFER, 0);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  width = w;
  height = h;
}

Image OffscreenRenderer::render(const FrameContent& frame, const Camera& camera, int width,
                                int height, const RenderOptions& options) {
  assert(width >= 1 && height >= 1 && width <= kMaxSize && height <= kMaxSize);
  Impl& r = *impl_;
  r.context.make_current();
  r.resize(width, height);
  const GLuint draw_fbo = r.samples > 1 ? r.msaa_fbo : r.resolve_fbo;
  r.renderer.render(frame, camera, RenderTarget{draw_fbo, width, height}, options);
  if (r.samples > 1) {
    r.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, r.msaa_fbo);
    r.gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, r.resolve_fbo);
    r.gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  r.gl.BindFramebuffer(GL_FRAMEBUFFER, r.resolve_fbo);
  r.gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  r.gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  Image image(width, height);
  std::vector<std::uint8_t> flipped(image.rgba.size());
  r.gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, flipped.data());
  const GLenum error = r.gl.GetError();
  r.gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  if (error != GL_NO_ERROR) {
    throw RenderError("OpenGL error 0x" + std::to_string(static_cast<unsigned>(error)) +
                      " while rendering off-screen");
  }
  // GL rows start at the bottom, PNG rows at the top.
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y) {
    std::memcpy(image.pixel(0, y), &flipped[(static_cast<std::size_t>(height) - 1 - y) * row], row);
  }
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

}  // namespace attache::ui
