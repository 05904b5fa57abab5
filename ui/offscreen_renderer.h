#pragma once
// Renders frames to images without a display: an OSMesa context, a multisampled framebuffer
// and the shared Renderer. Used by `attache-cli render` and the screenshot tests.

#include <memory>

#include "ui/image.h"
#include "ui/offscreen_context.h"
#include "ui/renderer.h"

namespace attache::ui {

class OffscreenRenderer {
 public:
  static constexpr int kDefaultSamples = 4;
  static constexpr int kMaxSize = 8192;  ///< [px] per side

  /// Creates the context and renderer. `samples` <= 1 disables multisampling; larger values
  /// are clamped to what the implementation offers. Throws RenderError.
  explicit OffscreenRenderer(int samples = kDefaultSamples);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// For uploading meshes. The context is current on the constructing thread.
  Renderer& renderer();
  /// Renders one frame of width x height pixels (1..kMaxSize) and reads it back.
  Image render(const FrameContent& frame, const Camera& camera, int width, int height,
               const RenderOptions& options = {});
  int samples() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace attache::ui
