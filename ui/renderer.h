#pragma once
// The OpenGL 3.3 core renderer shared by the Qt view and the off-screen (OSMesa) path.
// It knows meshes, lines and labels (frame_content.h), not scenes, robots or plans.

#include <memory>
#include <string>

#include "ui/camera.h"
#include "ui/frame_content.h"
#include "ui/gl_loader.h"

namespace attache::ui {

/// Where to draw: a framebuffer object of the current context and its size in pixels.
struct RenderTarget {
  unsigned framebuffer = 0;  ///< GL name; 0 = the context's default framebuffer
  int width = 0;
  int height = 0;
};

/// Not thread-safe: every method must run on the thread whose GL context is current, and the
/// same context must be current for all calls on one Renderer (GL objects belong to it).
class Renderer {
 public:
  Renderer();
  /// Frees GL objects if the context is still current; see release().
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Resolves GL entry points through `loader`, compiles the shaders and creates the shared
  /// buffers. Throws RenderError (missing functions, GL < 3.3, shader errors).
  void initialize(const GlProcLoader& loader);
  bool initialized() const;
  /// "OpenGL <version> on <renderer>" of the context, for about boxes and logs.
  std::string gl_description() const;

  /// Uploads a mesh (in its own frame). Normals are averaged across edges whose faces meet at
  /// less than `crease_angle_deg`, so boxes stay flat-shaded and cylinders look round.
  MeshHandle upload_mesh(const TriangleMesh& mesh, double crease_angle_deg = 35.0);
  /// Local bounding box of an uploaded mesh.
  Aabb mesh_bounds(MeshHandle mesh) const;
  /// Frees every uploaded mesh; all handles become invalid.
  void release_meshes();

  /// Draws `frame` seen through `camera` into `target` (binds it; leaves it bound).
  /// Preconditions: initialized(), target size > 0, every mesh handle valid.
  void render(const FrameContent& frame, const Camera& camera, const RenderTarget& target,
              const RenderOptions& options = {});

  /// Frees all GL objects now; call with the context current before destroying the context.
  void release();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace attache::ui
