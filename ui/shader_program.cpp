#include "ui/shader_program.h"

#include <vector>

#include "ui/render_error.h"

namespace attache::ui {

ShaderProgram::ShaderProgram(const GlFunctions& gl, std::string name,
                             const std::string& vertex_source, const std::string& fragment_source)
    : gl_(gl), name_(std::move(name)) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source, "vertex");
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fragment_source, "fragment");
  } catch (...) {
    gl_.DeleteShader(vs);
    throw;
  }
  program_ = gl_.CreateProgram();
  gl_.AttachShader(program_, vs);
  gl_.AttachShader(program_, fs);
  gl_.LinkProgram(program_);
  gl_.DeleteShader(vs);
  gl_.DeleteShader(fs);
  GLint ok = 0;
  gl_.GetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    gl_.GetProgramiv(program_, GL_INFO_LOG_LENGTH, &length);
    std::vector<GLchar> log(static_cast<std::size_t>(length) + 1, 0);
    gl_.GetProgramInfoLog(program_, length, nullptr, log.data());
    gl_.DeleteProgram(program_);
    throw RenderError("shader program '" + name_ + "' failed to link:\n" + log.data());
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_) gl_.DeleteProgram(program_);
}

GLuint ShaderProgram::compile(GLenum type, const std::string& source, const char* stage) const {
  const GLuint shader = gl_.CreateShader(type);
  const GLchar* text = source.c_str();
  gl_.ShaderSource(shader, 1, &text, nullptr);
  gl_.CompileShader(shader);
  GLint ok = 0;
  gl_.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    gl_.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<GLchar> log(static_cast<std::size_t>(length) + 1, 0);
    gl_.GetShaderInfoLog(shader, length, nullptr, log.data());
    gl_.DeleteShader(shader);
    throw RenderError(std::string(stage) + " shader of '" + name_ + "' failed to compile:\n" +
                      log.data());
  }
  return shader;
}

void ShaderProgram::use() const {
  gl_.UseProgram(program_);
}

GLint ShaderProgram::location(const char* uniform) const {
  auto it = locations_.find(uniform);
  if (it != locations_.end()) return it->second;
  const GLint loc = gl_.GetUniformLocation(program_, uniform);
  locations_.emplace(uniform, loc);
  return loc;
}

void ShaderProgram::set(const char* u, int v) const {
  gl_.Uniform1i(location(u), v);
}
void ShaderProgram::set(const char* u, float v) const {
  gl_.Uniform1f(location(u), v);
}
void ShaderProgram::set(const char* u, const Eigen::Vector2f& v) const {
  gl_.Uniform2f(location(u), v.x(), v.y());
}
void ShaderProgram::set(const char* u, const Eigen::Vector3f& v) const {
  gl_.Uniform3f(location(u), v.x(), v.y(), v.z());
}
void ShaderProgram::set(const char* u, const Eigen::Vector4f& v) const {
  gl_.Uniform4f(location(u), v.x(), v.y(), v.z(), v.w());
}
// Eigen is column-major like GL, so no transpose.
void ShaderProgram::set(const char* u, const Eigen::Matrix3f& m) const {
  gl_.UniformMatrix3fv(location(u), 1, GL_FALSE, m.data());
}
void ShaderProgram::set(const char* u, const Eigen::Matrix4f& m) const {
  gl_.UniformMatrix4fv(location(u), 1, GL_FALSE, m.data());
}

}  // namespace attache::ui
