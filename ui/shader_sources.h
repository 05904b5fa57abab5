#pragma once
// GLSL sources from resources/shaders/, embedded at configure time (ui/CMakeLists.txt) so
// the binaries need no resource path at run time. Names: file name with '.' -> '_'.

namespace attache::ui::shader_source {

extern const char* const background_vert;
extern const char* const background_frag;
extern const char* const grid_vert;
extern const char* const grid_frag;
extern const char* const lighting_glsl;
extern const char* const line_vert;
extern const char* const line_frag;
extern const char* const mesh_vert;
extern const char* const mesh_frag;
extern const char* const shadow_vert;
extern const char* const shadow_frag;
extern const char* const text_vert;
extern const char* const text_frag;

}  // namespace attache::ui::shader_source
