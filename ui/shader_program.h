#pragma once
// A linked GLSL program with cached uniform locations. Internal to the renderer.

#include <Eigen/Core>
#include <string>
#include <unordered_map>

#include "ui/gl_functions.h"

namespace attache::ui {

class ShaderProgram {
 public:
  /// Compiles and links; throws RenderError with the driver's log, naming `name`.
  /// `gl` must outlive the program.
  ShaderProgram(const GlFunctions& gl, std::string name, const std::string& vertex_source,
                const std::string& fragment_source);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const;
  /// Location of a uniform, -1 if the linker removed it (setting -1 is a no-op in GL).
  GLint location(const char* uniform) const;

  void set(const char* uniform, int value) const;
  void set(const char* uniform, float value) const;
  void set(const char* uniform, const Eigen::Vector2f& value) const;
  void set(const char* uniform, const Eigen::Vector3f& value) const;
  void set(const char* uniform, const Eigen::Vector4f& value) const;
  void set(const char* uniform, const Eigen::Matrix3f& value) const;
  void set(const char* uniform, const Eigen::Matrix4f& value) const;

 private:
  GLuint compile(GLenum type, const std::string& source, const char* stage) const;

  const GlFunctions& gl_;
  std::string name_;
  GLuint program_ = 0;
  mutable std::unordered_map<std::string, GLint> locations_;
};

}  // namespace attache::ui
