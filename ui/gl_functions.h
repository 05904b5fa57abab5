#pragma once
// The OpenGL 3.3 core entry points the renderer uses, resolved at run time through a
// getProcAddress callback supplied by the host (OSMesaGetProcAddress off-screen,
// QOpenGLContext::getProcAddress in the Qt view). Calling through this table instead of the
// global gl* symbols keeps the renderer independent of which GL library the process linked
// (libOSMesa and libGL export the same names) and needs no GLEW/glad/epoxy.
//
// Internal to ui/: include only from renderer sources, never from public headers, because
// <GL/glcorearb.h> must not meet Qt's or Mesa's <GL/gl.h> in one translation unit.

#include <GL/glcorearb.h>

#include "ui/gl_loader.h"

namespace attache::ui {

// X(return type, name without the gl prefix, parameter list)
#define ATTACHE_GL_FUNCTIONS(X)                                                                 \
  X(const GLubyte*, GetString, (GLenum name))                                                   \
  X(void, GetIntegerv, (GLenum pname, GLint * data))                                            \
  X(GLenum, GetError, (void))                                                                   \
  X(void, Enable, (GLenum cap))                                                                 \
  X(void, Disable, (GLenum cap))                                                                \
  X(void, Viewport, (GLint x, GLint y, GLsizei width, GLsizei height))                          \
  X(void, ClearColor, (GLfloat r, GLfloat g, GLfloat b, GLfloat a))                             \
  X(void, ClearDepth, (GLdouble depth))                                                         \
  X(void, Clear, (GLbitfield mask))                                                             \
  X(void, BlendFunc, (GLenum sfactor, GLenum dfactor))                                          \
  X(void, BlendFuncSeparate, (GLenum srgb, GLenum drgb, GLenum sa, GLenum da))                  \
  X(void, DepthMask, (GLboolean flag))                                                          \
  X(void, DepthFunc, (GLenum func))                                                             \
  X(void, ColorMask, (GLboolean r, GLboolean g, GLboolean b, GLboolean a))                      \
  X(void, CullFace, (GLenum mode))                                                              \
  X(void, PolygonOffset, (GLfloat factor, GLfloat units))                                       \
  X(void, PixelStorei, (GLenum pname, GLint param))                                             \
  X(void, ReadPixels,                                                                           \
    (GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, void* pixels))         \
  X(void, ReadBuffer, (GLenum src))                                                             \
  X(void, DrawBuffer, (GLenum buf))                                                             \
  X(void, Finish, (void))                                                                       \
  X(void, GenBuffers, (GLsizei n, GLuint * buffers))                                            \
  X(void, DeleteBuffers, (GLsizei n, const GLuint* buffers))                                    \
  X(void, BindBuffer, (GLenum target, GLuint buffer))                                           \
  X(void, BufferData, (GLenum target, GLsizeiptr size, const void* data, GLenum usage))         \
  X(void, GenVertexArrays, (GLsizei n, GLuint * arrays))                                        \
  X(void, DeleteVertexArrays, (GLsizei n, const GLuint* arrays))                                \
  X(void, BindVertexArray, (GLuint array))                                                      \
  X(void, EnableVertexAttribArray, (GLuint index))                                              \
  X(void, VertexAttribPointer,                                                                  \
    (GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride,               \
     const void* pointer))                                                                      \
  X(void, DrawArrays, (GLenum mode, GLint first, GLsizei count))                                \
  X(GLuint, CreateShader, (GLenum type))                                                        \
  X(void, ShaderSource,                                                                         \
    (GLuint shader, GLsizei count, const GLchar* const* string, const GLint* length))           \
  X(void, CompileShader, (GLuint shader))                                                       \
  X(void, GetShaderiv, (GLuint shader, GLenum pname, GLint * params))                           \
  X(void, GetShaderInfoLog, (GLuint shader, GLsizei bufSize, GLsizei * length, GLchar * log))   \
  X(void, DeleteShader, (GLuint shader))                                                        \
  X(GLuint, CreateProgram, (void))                                                              \
  X(void, AttachShader, (GLuint program, GLuint shader))                                        \
  X(void, BindAttribLocation, (GLuint program, GLuint index, const GLchar* name))               \
  X(void, LinkProgram, (GLuint program))                                                        \
  X(void, GetProgramiv, (GLuint program, GLenum pname, GLint * params))                         \
  X(void, GetProgramInfoLog, (GLuint program, GLsizei bufSize, GLsizei * length, GLchar * log)) \
  X(void, DeleteProgram, (GLuint program))                                                      \
  X(void, UseProgram, (GLuint program))                                                         \
  X(GLint, GetUniformLocation, (GLuint program, const GLchar* name))                            \
  X(void, Uniform1i, (GLint location, GLint v0))                                                \
  X(void, Uniform1f, (GLint location, GLfloat v0))                                              \
  X(void, Uniform2f, (GLint location, GLfloat v0, GLfloat v1))                                  \
  X(void, Uniform3f, (GLint location, GLfloat v0, GLfloat v1, GLfloat v2))                      \
  X(void, Uniform4f, (GLint location, GLfloat v0, GLfloat v1, GLfloat v2, GLfloat v3))          \
  X(void, UniformMatrix3fv,                                                                     \
    (GLint location, GLsizei count, GLboolean transpose, const GLfloat* value))                 \
  X(void, UniformMatrix4fv,                                                                     \
    (GLint location, GLsizei count, GLboolean transpose, const GLfloat* value))                 \
  X(void, GenTextures, (GLsizei n, GLuint * textures))                                          \
  X(void, DeleteTextures, (GLsizei n, const GLuint* textures))                                  \
  X(void, BindTexture, (GLenum target, GLuint texture))                                         \
  X(void, ActiveTexture, (GLenum texture))                                                      \
  X(void, TexImage2D,                                                                           \
    (GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height,           \
     GLint border, GLenum format, GLenum type, const void* pixels))                             \
  X(void, TexParameteri, (GLenum target, GLenum pname, GLint param))                            \
  X(void, TexParameterfv, (GLenum target, GLenum pname, const GLfloat* params))                 \
  X(void, GenFramebuffers, (GLsizei n, GLuint * framebuffers))                                  \
  X(void, DeleteFramebuffers, (GLsizei n, const GLuint* framebuffers))                          \
  X(void, BindFramebuffer, (GLenum target, GLuint framebuffer))                                 \
  X(void, FramebufferRenderbuffer,                                                              \
    (GLenum target, GLenum attachment, GLenum rbtarget, GLuint renderbuffer))                   \
  X(void, FramebufferTexture2D,                                                                 \
    (GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level))          \
  X(GLenum, CheckFramebufferStatus, (GLenum target))                                            \
  X(void, GenRenderbuffers, (GLsizei n, GLuint * renderbuffers))                                \
  X(void, DeleteRenderbuffers, (GLsizei n, const GLuint* renderbuffers))                        \
  X(void, BindRenderbuffer, (GLenum target, GLuint renderbuffer))                               \
  X(void, RenderbufferStorage,                                                                  \
    (GLenum target, GLenum internalformat, GLsizei width, GLsizei height))                      \
  X(void, RenderbufferStorageMultisample,                                                       \
    (GLenum target, GLsizei samples, GLenum internalformat, GLsizei width, GLsizei height))     \
  X(void, BlitFramebuffer,                                                                      \
    (GLint sx0, GLint sy0, GLint sx1, GLint sy1, GLint dx0, GLint dy0, GLint dx1, GLint dy1,    \
     GLbitfield mask, GLenum filter))

/// Resolved entry points; member `X` is glX. Filled once per context by load().
struct GlFunctions {
#define ATTACHE_GL_DECLARE(ret, name, params) ret(APIENTRY* name) params = nullptr;
  ATTACHE_GL_FUNCTIONS(ATTACHE_GL_DECLARE)
#undef ATTACHE_GL_DECLARE

  /// Resolves every entry point with `loader` (the context must be current). Throws RenderError
  /// naming the missing functions, or when the context is older than OpenGL 3.3.
  void load(const GlProcLoader& loader);
};

}  // namespace attache::ui
