#include "ui/renderer.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

#include "ui/bitmap_font.h"
#include "ui/gl_functions.h"
#include "ui/mesh_normals.h"
#include "ui/render_error.h"
#include "ui/shader_program.h"
#include "ui/shader_sources.h"

namespace attache::ui {

namespace {

constexpr int kShadowMapSize = 2048;
// Slope-scaled and constant depth offset of the shadow pass against self-shadowing acne.
constexpr float kShadowOffsetFactor = 2.0f;
constexpr float kShadowOffsetUnits = 4.0f;
// NDC depth by which lines are pulled towards the eye so segments ending on surfaces show.
constexpr float kLineDepthBias = 2e-4f;
// Opacity of the parts of lines hidden behind geometry.
constexpr float kOccludedLineAlpha = 0.28f;
// Label box padding around the text, in screen pixels.
constexpr int kLabelPadding = 3;
// Labels sit this far above their anchor point, in screen pixels.
constexpr int kLabelLift = 6;
// Rows a crowded label may move up or down (each way) before trying the sides.
constexpr int kMaxLabelShifts = 2;
// The floor extends this many times the scene's horizontal size (plus a margin) around it.
constexpr double kFloorScale = 1.6;
constexpr double kFloorMargin = 1.5;  // [m]

const char* const kGlslVersion = "#version 330 core\n";

struct GpuMesh {
  GLuint vao = 0;
  GLuint vbo = 0;
  GLsizei vertex_count = 0;
  Aabb bounds;
};

struct LineVertex {
  float a[3];
  float b[3];
  float corner[2];
  float color[4];
  float width;
};

struct TextVertex {
  float anchor[3];
  float offset[2];
  float uv[2];
  float color[4];
};

Eigen::Matrix4f look_at_matrix(const Vec3& eye, const Vec3& target, const Vec3& up_hint) {
  const Vec3 f = (target - eye).normalized();
  Vec3 up = up_hint;
  if (std::abs(f.dot(up.normalized())) > 0.99) up = Vec3::UnitX();
  const Vec3 r = f.cross(up).normalized();
  const Vec3 u = r.cross(f);
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.row(0).head<3>() = r.transpose();
  V.row(1).head<3>() = u.transpose();
  V.row(2).head<3>() = -f.transpose();
  V(0, 3) = -r.dot(eye);
  V(1, 3) = -u.dot(eye);
  V(2, 3) = f.dot(eye);
  return V.cast<float>();
}

Eigen::Matrix4f ortho_matrix(double half_width, double near_m, double far_m) {
  Eigen::Matrix4d P = Eigen::Matrix4d::Identity();
  P(0, 0) = 1.0 / half_width;
  P(1, 1) = 1.0 / half_width;
  P(2, 2) = -2.0 / (far_m - near_m);
  P(2, 3) = -(far_m + near_m) / (far_m - near_m);
  return P.cast<float>();
}

void copy3(float* dst, const Vec3& v) {
  dst[0] = static_cast<float>(v.x());
  dst[1] = static_cast<float>(v.y());
  dst[2] = static_cast<float>(v.z());
}

void copy4(float* dst, const Rgba& c) {
  for (int i = 0; i < 4; ++i) dst[i] = c[i];
}

bool translucent(const MeshInstance& m) {
  return m.ghost || m.rgba.w() < 1.0f;
}

}  // namespace

struct Renderer::Impl {
  GlFunctions gl;
  bool ready = false;
  std::unique_ptr<ShaderProgram> mesh_program, shadow_program, grid_program, line_program,
      text_program, background_program;
  std::vector<GpuMesh> meshes;
  GLuint grid_vao = 0, grid_vbo = 0;
  GLuint line_vao = 0, line_vbo = 0;
  GLuint text_vao = 0, text_vbo = 0;
  GLuint empty_vao = 0;
  GLuint atlas = 0;
  GLuint shadow_fbo = 0, shadow_depth = 0;

  void create_shared_objects();
  void release_all();
  Aabb frame_bounds(const FrameContent& frame) const;
  Eigen::Matrix4f render_shadow_map(const FrameContent& frame, const Aabb& bounds,
                                    const Vec3& key_dir);
  void draw_background(const RenderOptions& options);
  /// Opaque meshes when `see_through` is false, otherwise the translucent ones.
  void draw_meshes(const FrameContent& frame, const Camera& camera, const Eigen::Matrix4f& VP,
                   const Eigen::Matrix4f& light_VP, const Vec3& key_dir, bool shadows,
                   bool see_through_pass);
  void draw_floor(const Aabb& bounds, const RenderOptions& options, const Camera& camera,
                  const Eigen::Matrix4f& VP, const Eigen::Matrix4f& light_VP, const Vec3& key_dir);
  void draw_lines(const FrameContent& frame, const Eigen::Matrix4f& V, const Eigen::Matrix4f& P,
                  const RenderTarget& target, double near_m);
  void draw_labels(const FrameContent& frame, const Eigen::Matrix4f& VP, const RenderTarget& target,
                   int scale);
  void set_lighting(const ShaderProgram& p, const Camera& camera, const Vec3& key_dir,
                    const Eigen::Matrix4f& light_VP, bool shadows);
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}

Renderer::~Renderer() {
  // GL objects die with their context; deleting them here is only valid while it is current,
  // which the hosts guarantee by calling release() first. Nothing to do otherwise.
}

bool Renderer::initialized() const {
  return impl_->ready;
}

void Renderer::initialize(const GlProcLoader& loader) {
  if (impl_->ready) return;
  impl_->gl.load(loader);
  const std::string lit_prefix = std::string(kGlslVersion) + shader_source::lighting_glsl;
  auto& gl = impl_->gl;
  impl_->mesh_program = std::make_unique<ShaderProgram>(gl, "mesh", shader_source::mesh_vert,
                                                        lit_prefix + shader_source::mesh_frag);
  impl_->shadow_program = std::make_unique<ShaderProgram>(gl, "shadow", shader_source::shadow_vert,
                                                          shader_source::shadow_frag);
  impl_->grid_program = std::make_unique<ShaderProgram>(gl, "grid", shader_source::grid_vert,
                                                        lit_prefix + shader_source::grid_frag);
  impl_->line_program = std::make_unique<ShaderProgram>(gl, "line", shader_source::line_vert,
                                                        shader_source::line_frag);
  impl_->text_program = std::make_unique<ShaderProgram>(gl, "text", shader_source::text_vert,
                                                        shader_source::text_frag);
  impl_->background_program = std::make_unique<ShaderProgram>(
      gl, "background", shader_source::background_vert, shader_source::background_frag);
  impl_->create_shared_objects();
  impl_->ready = true;
}

std::string Renderer::gl_description() const {
  if (!impl_->ready) return "OpenGL not initialized";
  auto str = [&](GLenum name) {
    const GLubyte* s = impl_->gl.GetString(name);
    return std::string(s ? reinterpret_cast<const char*>(s) : "?");
  };
  return "OpenGL " + str(GL_VERSION) + " on " + str(GL_RENDERER);
}

void Renderer::Impl::create_shared_objects() {
  // Floor quad.
  const float corners[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
  gl.GenVertexArrays(1, &grid_vao);
  gl.GenBuffers(1, &grid_vbo);
  gl.BindVertexArray(grid_vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, grid_vbo);
  gl.BufferData(GL_ARRAY_BUFFER, sizeof(corners), corners, GL_STATIC_DRAW);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);

  // Lines: attributes as in line.vert.
  gl.GenVertexArrays(1, &line_vao);
  gl.GenBuffers(1, &line_vbo);
  gl.BindVertexArray(line_vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, line_vbo);
  const auto stride = static_cast<GLsizei>(sizeof(LineVertex));
  auto at = [](std::size_t offset) { return reinterpret_cast<const void*>(offset); };
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, at(offsetof(LineVertex, a)));
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, at(offsetof(LineVertex, b)));
  gl.EnableVertexAttribArray(2);
  gl.VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, at(offsetof(LineVertex, corner)));
  gl.EnableVertexAttribArray(3);
  gl.VertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, stride, at(offsetof(LineVertex, color)));
  gl.EnableVertexAttribArray(4);
  gl.VertexAttribPointer(4, 1, GL_FLOAT, GL_FALSE, stride, at(offsetof(LineVertex, width)));

  // Labels.
  gl.GenVertexArrays(1, &text_vao);
  gl.GenBuffers(1, &text_vbo);
  gl.BindVertexArray(text_vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, text_vbo);
  const auto tstride = static_cast<GLsizei>(sizeof(TextVertex));
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, tstride, at(offsetof(TextVertex, anchor)));
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, tstride, at(offsetof(TextVertex, offset)));
  gl.EnableVertexAttribArray(2);
  gl.VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, tstride, at(offsetof(TextVertex, uv)));
  gl.EnableVertexAttribArray(3);
  gl.VertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, tstride, at(offsetof(TextVertex, color)));

  // The core profile draws nothing without a bound VAO, even for attribute-less draws.
  gl.GenVertexArrays(1, &empty_vao);
  gl.BindVertexArray(0);

  // Font atlas.
  const std::vector<std::uint8_t> texels = BitmapFont::atlas();
  gl.GenTextures(1, &atlas);
  gl.BindTexture(GL_TEXTURE_2D, atlas);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, BitmapFont::atlas_width(), BitmapFont::atlas_height(), 0,
                GL_RED, GL_UNSIGNED_BYTE, texels.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

  // Shadow map: a depth texture compared in the shader (hardware PCF with linear filtering).
  gl.GenTextures(1, &shadow_depth);
  gl.BindTexture(GL_TEXTURE_2D, shadow_depth);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, kShadowMapSize, kShadowMapSize, 0,
                GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float white[] = {1, 1, 1, 1};
  gl.TexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, white);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  gl.GenFramebuffers(1, &shadow_fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_depth, 0);
  gl.DrawBuffer(GL_NONE);
  gl.ReadBuffer(GL_NONE);
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw RenderError("shadow-map framebuffer incomplete (status 0x" +
                      std::to_string(static_cast<unsigned>(status)) + ")");
  }
}

MeshHandle Renderer::upload_mesh(const TriangleMesh& mesh, double crease_angle_deg) {
  assert(impl_->ready);
  auto& gl = impl_->gl;
  const std::vector<ShadedVertex> vertices = shaded_vertices(mesh, crease_angle_deg);
  GpuMesh g;
  g.vertex_count = static_cast<GLsizei>(vertices.size());
  g.bounds = mesh.aabb();
  gl.GenVertexArrays(1, &g.vao);
  gl.GenBuffers(1, &g.vbo);
  gl.BindVertexArray(g.vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, g.vbo);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(ShadedVertex)),
                vertices.data(), GL_STATIC_DRAW);
  const auto stride = static_cast<GLsizei>(sizeof(ShadedVertex));
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                         reinterpret_cast<const void*>(offsetof(ShadedVertex, position)));
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                         reinterpret_cast<const void*>(offsetof(ShadedVertex, normal)));
  gl.BindVertexArray(0);
  impl_->meshes.push_back(g);
  return MeshHandle{static_cast<int>(impl_->meshes.size()) - 1};
}

Aabb Renderer::mesh_bounds(MeshHandle mesh) const {
  assert(mesh.valid() && mesh.id < static_cast<int>(impl_->meshes.size()));
  return impl_->meshes[mesh.id].bounds;
}

void Renderer::release_meshes() {
  auto& gl = impl_->gl;
  for (auto& m : impl_->meshes) {
    gl.DeleteBuffers(1, &m.vbo);
    gl.DeleteVertexArrays(1, &m.vao);
  }
  impl_->meshes.clear();
}

void Renderer::release() {
  if (!impl_->ready) return;
  impl_->release_all();
}

void Renderer::Impl::release_all() {
  for (auto& m : meshes) {
    gl.DeleteBuffers(1, &m.vbo);
    gl.DeleteVertexArrays(1, &m.vao);
  }
  meshes.clear();
  const GLuint buffers[] = {grid_vbo, line_vbo, text_vbo};
  gl.DeleteBuffers(3, buffers);
  const GLuint arrays[] = {grid_vao, line_vao, text_vao, empty_vao};
  gl.DeleteVertexArrays(4, arrays);
  const GLuint textures[] = {atlas, shadow_depth};
  gl.DeleteTextures(2, textures);
  gl.DeleteFramebuffers(1, &shadow_fbo);
  mesh_program.reset();
  shadow_program.reset();
  grid_program.reset();
  line_program.reset();
  text_program.reset();
  background_program.reset();
  ready = false;
}

Aabb Renderer::Impl::frame_bounds(const FrameContent& frame) const {
  if (!frame.bounds.empty()) return frame.bounds;
  Aabb b;
  for (const auto& m : frame.meshes) b.extend(meshes[m.mesh.id].bounds.transformed(m.X_WM));
  for (const auto& l : frame.lines) {
    b.extend(l.a_W);
    b.extend(l.b_W);
  }
  if (b.empty()) {
    b.extend(Vec3(-1, -1, 0));
    b.extend(Vec3(1, 1, 1));
  }
  return b;
}

Eigen::Matrix4f Renderer::Impl::render_shadow_map(const FrameContent& frame, const Aabb& bounds,
                                                  const Vec3& key_dir) {
  const Vec3 c = bounds.center();
  const double r = std::max(0.5 * bounds.extent().norm(), 0.1);
  const Eigen::Matrix4f light_VP =
      ortho_matrix(r, 0.01, 4.0 * r) * look_at_matrix(c + 2.0 * r * key_dir, c, Vec3::UnitZ());

  gl.BindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  gl.Viewport(0, 0, kShadowMapSize, kShadowMapSize);
  gl.ClearDepth(1.0);
  gl.Clear(GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  gl.DepthMask(GL_TRUE);
  gl.Enable(GL_POLYGON_OFFSET_FILL);
  gl.PolygonOffset(kShadowOffsetFactor, kShadowOffsetUnits);
  shadow_program->use();
  shadow_program->set("u_light_view_proj", light_VP);
  for (const auto& m : frame.meshes) {
    if (!m.casts_shadow || m.ghost || m.rgba.w() <= 0.0f) continue;
    const GpuMesh& g = meshes[m.mesh.id];
    shadow_program->set("u_model", Eigen::Matrix4f(m.X_WM.matrix().cast<float>()));
    gl.BindVertexArray(g.vao);
    gl.DrawArrays(GL_TRIANGLES, 0, g.vertex_count);
  }
  gl.Disable(GL_POLYGON_OFFSET_FILL);
  return light_VP;
}

void Renderer::Impl::set_lighting(const ShaderProgram& p, const Camera& camera, const Vec3& key_dir,
                                  const Eigen::Matrix4f& light_VP, bool shadows) {
  p.set("u_eye_W", Eigen::Vector3f(camera.eye_W().cast<float>()));
  p.set("u_key_dir_W", Eigen::Vector3f(key_dir.cast<float>()));
  p.set("u_light_view_proj", light_VP);
  p.set("u_shadows", shadows ? 1 : 0);
  p.set("u_shadow_texel", Eigen::Vector2f(Eigen::Vector2f::Constant(1.0f / kShadowMapSize)));
  p.set("u_shadow_map", 0);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, shadow_depth);
}

void Renderer::Impl::draw_background(const RenderOptions& options) {
  gl.Disable(GL_DEPTH_TEST);
  gl.DepthMask(GL_FALSE);
  background_program->use();
  background_program->set("u_top", options.background_top);
  background_program->set("u_bottom", options.background_bottom);
  gl.BindVertexArray(empty_vao);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  gl.DepthMask(GL_TRUE);
  gl.Enable(GL_DEPTH_TEST);
}

void Renderer::Impl::draw_meshes(const FrameContent& frame, const Camera& camera,
                                 const Eigen::Matrix4f& VP, const Eigen::Matrix4f& light_VP,
                                 const Vec3& key_dir, bool shadows, bool see_through_pass) {
  mesh_program->use();
  mesh_program->set("u_view_proj", VP);
  set_lighting(*mesh_program, camera, key_dir, light_VP, shadows);

  auto draw = [&](const MeshInstance& m) {
    const GpuMesh& g = meshes[m.mesh.id];
    mesh_program->set("u_model", Eigen::Matrix4f(m.X_WM.matrix().cast<float>()));
    mesh_program->set("u_normal_matrix", Eigen::Matrix3f(m.X_WM.linear().cast<float>()));
    mesh_program->set("u_color", m.rgba);
    mesh_program->set("u_emissive", m.emissive);
    mesh_program->set("u_ghost", m.ghost ? 1 : 0);
    gl.BindVertexArray(g.vao);
    gl.DrawArrays(GL_TRIANGLES, 0, g.vertex_count);
  };

  gl.Disable(GL_BLEND);
  gl.DepthFunc(GL_LESS);
  gl.DepthMask(GL_TRUE);
  std::vector<const MeshInstance*> see_through;
  for (const auto& m : frame.meshes) {
    if (m.rgba.w() <= 0.0f) continue;
    if (translucent(m)) {
      see_through.push_back(&m);
    } else if (!see_through_pass) {
      draw(m);
    }
  }
  if (!see_through_pass || see_through.empty()) return;

  // Back to front; each body first lays down its own depth so only its nearest surface shows,
  // which keeps ghosted arms readable instead of a tangle of inner faces.
  const Vec3 eye = camera.eye_W();
  auto depth = [&](const MeshInstance* m) {
    return (m->X_WM * meshes[m->mesh.id].bounds.center() - eye).squaredNorm();
  };
  std::stable_sort(
      see_through.begin(), see_through.end(),
      [&](const MeshInstance* a, const MeshInstance* b) { return depth(a) > depth(b); });
  gl.Enable(GL_BLEND);
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  for (const MeshInstance* m : see_through) {
    gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl.DepthMask(GL_TRUE);
    gl.DepthFunc(GL_LESS);
    draw(*m);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.DepthMask(GL_FALSE);
    gl.DepthFunc(GL_LEQUAL);
    draw(*m);
  }
  gl.DepthMask(GL_TRUE);
  gl.DepthFunc(GL_LESS);
  gl.Disable(GL_BLEND);
}

void Renderer::Impl::draw_floor(const Aabb& bounds, const RenderOptions& options,
                                const Camera& camera, const Eigen::Matrix4f& VP,
                                const Eigen::Matrix4f& light_VP, const Vec3& key_dir) {
  const Vec3 c = bounds.center();
  const double half =
      0.5 * kFloorScale * std::max(bounds.extent().x(), bounds.extent().y()) + kFloorMargin;
  grid_program->use();
  grid_program->set("u_view_proj", VP);
  set_lighting(*grid_program, camera, key_dir, light_VP, options.shadows);
  grid_program->set("u_center_W", Eigen::Vector3f(float(c.x()), float(c.y()), 0.0f));
  grid_program->set("u_half_size", float(half));
  grid_program->set("u_floor_z", float(options.floor_z));
  grid_program->set("u_minor", float(options.grid_minor));
  grid_program->set("u_major", float(options.grid_major));
  grid_program->set("u_floor_color", Rgba(0.74f, 0.75f, 0.76f, 1.0f));
  grid_program->set("u_minor_color", Rgba(0.52f, 0.54f, 0.57f, 0.45f));
  grid_program->set("u_major_color", Rgba(0.36f, 0.38f, 0.41f, 0.8f));
  // Drawn after opaque meshes, without depth writes: it blends into the background at its
  // rim and never hides what lies beyond that rim.
  gl.Enable(GL_BLEND);
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl.DepthMask(GL_FALSE);
  gl.BindVertexArray(grid_vao);
  gl.DrawArrays(GL_TRIANGLES, 0, 6);
  gl.DepthMask(GL_TRUE);
  gl.Disable(GL_BLEND);
}

void Renderer::Impl::draw_lines(const FrameContent& frame, const Eigen::Matrix4f& V,
                                const Eigen::Matrix4f& P, const RenderTarget& target,
                                double near_m) {
  if (frame.lines.empty()) return;
  // Lines that show through geometry first, so the dimmed pass draws one contiguous range.
  std::vector<const LineSegment*> order;
  order.reserve(frame.lines.size());
  for (const auto& l : frame.lines)
    if (l.show_occluded) order.push_back(&l);
  const auto occluded_count = static_cast<GLsizei>(order.size());
  for (const auto& l : frame.lines)
    if (!l.show_occluded) order.push_back(&l);

  static constexpr float kCorners[6][2] = {{0, -1}, {1, -1}, {1, 1}, {0, -1}, {1, 1}, {0, 1}};
  std::vector<LineVertex> vertices;
  vertices.reserve(order.size() * 6);
  for (const LineSegment* l : order) {
    for (const auto& corner : kCorners) {
      LineVertex v;
      copy3(v.a, l->a_W);
      copy3(v.b, l->b_W);
      v.corner[0] = corner[0];
      v.corner[1] = corner[1];
      copy4(v.color, l->rgba);
      v.width = l->width_px;
      vertices.push_back(v);
    }
  }
  gl.BindVertexArray(line_vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, line_vbo);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(LineVertex)),
                vertices.data(), GL_STREAM_DRAW);

  line_program->use();
  line_program->set("u_view", V);
  line_program->set("u_proj", P);
  line_program->set("u_viewport", Eigen::Vector2f(float(target.width), float(target.height)));
  line_program->set("u_near", float(near_m));
  line_program->set("u_depth_bias", kLineDepthBias);
  gl.Enable(GL_BLEND);
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl.DepthMask(GL_FALSE);
  if (occluded_count > 0) {
    gl.DepthFunc(GL_GREATER);
    line_program->set("u_alpha_scale", kOccludedLineAlpha);
    gl.DrawArrays(GL_TRIANGLES, 0, occluded_count * 6);
  }
  gl.DepthFunc(GL_LEQUAL);
  line_program->set("u_alpha_scale", 1.0f);
  gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
  gl.DepthFunc(GL_LESS);
  gl.DepthMask(GL_TRUE);
  gl.Disable(GL_BLEND);
}

void Renderer::Impl::draw_labels(const FrameContent& frame, const Eigen::Matrix4f& VP,
                                 const RenderTarget& target, int scale) {
  if (frame.labels.empty()) return;
  std::vector<TextVertex> vertices;
  auto quad = [&](const Vec3& anchor, float x0, float y0, float x1, float y1, float u0, float v0,
                  float u1, float v1, const Rgba& color) {
    // y grows upwards on screen, v grows downwards in the atlas.
    const float corners[6][4] = {{x0, y0, u0, v1}, {x1, y0, u1, v1}, {x1, y1, u1, v0},
                                 {x0, y0, u0, v1}, {x1, y1, u1, v0}, {x0, y1, u0, v0}};
    for (const auto& c : corners) {
      TextVertex v;
      copy3(v.anchor, anchor);
      v.offset[0] = c[0];
      v.offset[1] = c[1];
      v.uv[0] = c[2];
      v.uv[1] = c[3];
      copy4(v.color, color);
      vertices.push_back(v);
    }
  };
  const int s = std::max(scale, 1);
  const int h = BitmapFont::kGlyphHeight * s;
  const float row = float(h + 2 * kLabelPadding + 1);
  // Placement in decreasing priority. A label that would cover one placed before tries a few
  // rows above and below, then either side; if all are taken an optional label is left out
  // and any other drawn where it was meant to be. Boxes in window pixels, y up.
  std::vector<std::size_t> order(frame.labels.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return frame.labels[a].priority > frame.labels[b].priority;
  });
  std::vector<Eigen::Vector4f> placed;
  auto overlaps = [&](const Eigen::Vector4f& b) {
    for (const auto& p : placed)
      if (b[0] < p[2] && p[0] < b[2] && b[1] < p[3] && p[1] < b[3]) return true;
    return false;
  };
  for (const std::size_t index : order) {
    const TextLabel& label = frame.labels[index];
    const int w = BitmapFont::text_width(label.text) * s;
    float x0 = std::floor(label.offset_px.x() - 0.5f * w);
    float y0 = std::floor(label.offset_px.y() + kLabelLift);
    const Eigen::Vector4f clip =
        VP * Eigen::Vector4f(float(label.anchor_W.x()), float(label.anchor_W.y()),
                             float(label.anchor_W.z()), 1.0f);
    if (clip.w() <= 0) continue;  // behind the camera
    const float sx = (clip.x() / clip.w() * 0.5f + 0.5f) * float(target.width);
    const float sy = (clip.y() / clip.w() * 0.5f + 0.5f) * float(target.height);
    auto box = [&](float dx, float dy) {
      return Eigen::Vector4f(sx + x0 + dx - kLabelPadding, sy + y0 + dy - kLabelPadding,
                             sx + x0 + dx + w + kLabelPadding, sy + y0 + dy + h + kLabelPadding);
    };
    const float side = 0.5f * float(w) + float(2 * kLabelPadding + 1);
    std::vector<Eigen::Vector2f> candidates{{0.f, 0.f}};
    for (int k = 1; k <= kMaxLabelShifts; ++k) {
      candidates.emplace_back(0.f, k * row);
      candidates.emplace_back(0.f, -k * row);
    }
    candidates.emplace_back(side, 0.f);
    candidates.emplace_back(-side, 0.f);
    bool found = false;
    for (const auto& c : candidates) {
      if (!overlaps(box(c.x(), c.y()))) {
        x0 += c.x();
        y0 += c.y();
        found = true;
        break;
      }
    }
    if (!found && label.optional) continue;
    placed.push_back(box(0.f, 0.f));
    if (label.background_rgba.w() > 0) {
      quad(label.anchor_W, x0 - kLabelPadding, y0 - kLabelPadding, x0 + w + kLabelPadding,
           y0 + h + kLabelPadding, -1, -1, -1, -1, label.background_rgba);
    }
    float x = x0;
    for (char ch : label.text) {
      if (ch != ' ') {
        int ax = 0, ay = 0;
        BitmapFont::atlas_origin(ch, ax, ay);
        quad(label.anchor_W, x, y0, x + BitmapFont::kGlyphWidth * s, y0 + h, float(ax), float(ay),
             float(ax + BitmapFont::kGlyphWidth), float(ay + BitmapFont::kGlyphHeight),
             label.text_rgba);
      }
      x += BitmapFont::kAdvance * s;
    }
  }
  if (vertices.empty()) return;
  gl.BindVertexArray(text_vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, text_vbo);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(TextVertex)),
                vertices.data(), GL_STREAM_DRAW);
  text_program->use();
  text_program->set("u_view_proj", VP);
  text_program->set("u_viewport", Eigen::Vector2f(float(target.width), float(target.height)));
  text_program->set("u_atlas", 1);
  gl.ActiveTexture(GL_TEXTURE1);
  gl.BindTexture(GL_TEXTURE_2D, atlas);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.Disable(GL_DEPTH_TEST);
  gl.Enable(GL_BLEND);
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
  gl.Disable(GL_BLEND);
  gl.Enable(GL_DEPTH_TEST);
}

void Renderer::render(const FrameContent& frame, const Camera& camera, const RenderTarget& target,
                      const RenderOptions& options) {
  assert(impl_->ready && target.width > 0 && target.height > 0);
  Impl& r = *impl_;
  auto& gl = r.gl;
  const Aabb bounds = r.frame_bounds(frame);
  Vec3 key_dir = options.key_light_dir_W;
  key_dir = key_dir.norm() > 0 ? Vec3(key_dir.normalized()) : Vec3(Vec3::UnitZ());

  // Clip planes must hold the scene and the visible part of the floor.
  Aabb clip_bounds = bounds;
  if (options.floor_grid) {
    const double half =
        0.5 * kFloorScale * std::max(bounds.extent().x(), bounds.extent().y()) + kFloorMargin;
    clip_bounds.extend(
        Vec3(bounds.center().x() - half, bounds.center().y() - half, options.floor_z));
    clip_bounds.extend(
        Vec3(bounds.center().x() + half, bounds.center().y() + half, options.floor_z));
  }
  double near_m = 0, far_m = 0;
  camera.clip_range(clip_bounds, near_m, far_m);
  const double aspect = double(target.width) / double(target.height);
  const Eigen::Matrix4f V = camera.view_matrix();
  const Eigen::Matrix4f P = camera.projection_matrix(aspect, near_m, far_m);
  const Eigen::Matrix4f VP = P * V;

  gl.Disable(GL_CULL_FACE);
  gl.Disable(GL_BLEND);
  gl.Disable(GL_SCISSOR_TEST);
  gl.Disable(GL_STENCIL_TEST);

  Eigen::Matrix4f light_VP = Eigen::Matrix4f::Identity();
  if (options.shadows) {
    // The floor receives shadows but casts none, so the light frustum covers the scene only.
    Aabb shadow_bounds = bounds;
    if (options.floor_grid)
      shadow_bounds.extend(Vec3(bounds.center().x(), bounds.center().y(), options.floor_z));
    light_VP = r.render_shadow_map(frame, shadow_bounds, key_dir);
  }

  gl.BindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
  gl.Viewport(0, 0, target.width, target.height);
  gl.ClearColor(options.background_bottom.x(), options.background_bottom.y(),
                options.background_bottom.z(), 1.0f);
  gl.ClearDepth(1.0);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  r.draw_background(options);
  gl.Enable(GL_DEPTH_TEST);
  r.draw_meshes(frame, camera, VP, light_VP, key_dir, options.shadows, false);
  if (options.floor_grid) r.draw_floor(bounds, options, camera, VP, light_VP, key_dir);
  r.draw_meshes(frame, camera, VP, light_VP, key_dir, options.shadows, true);
  r.draw_lines(frame, V, P, target, near_m);
  r.draw_labels(frame, VP, target, options.label_scale);
  gl.BindVertexArray(0);
  gl.UseProgram(0);
}

}  // namespace attache::ui
