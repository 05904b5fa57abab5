# ui: two libraries.
#   attache_ui    - the renderer core: OpenGL 3.3 core through a self-loaded function table,
#                   the OSMesa off-screen context, PNG I/O, scene/plan/distance painters.
#                   No Qt, so attache-cli and the screenshot tests link it without a display.
#   attache_ui_qt - the operator application's widgets (QOpenGLWidget host, main window).

set(ATTACHE_SHADER_DIR "${ATTACHE_SOURCE_ROOT}/resources/shaders")
set(ATTACHE_SHADERS
    ${ATTACHE_SHADER_DIR}/background.vert ${ATTACHE_SHADER_DIR}/background.frag
    ${ATTACHE_SHADER_DIR}/grid.vert ${ATTACHE_SHADER_DIR}/grid.frag
    ${ATTACHE_SHADER_DIR}/lighting.glsl
    ${ATTACHE_SHADER_DIR}/line.vert ${ATTACHE_SHADER_DIR}/line.frag
    ${ATTACHE_SHADER_DIR}/mesh.vert ${ATTACHE_SHADER_DIR}/mesh.frag
    ${ATTACHE_SHADER_DIR}/shadow.vert ${ATTACHE_SHADER_DIR}/shadow.frag
    ${ATTACHE_SHADER_DIR}/text.vert ${ATTACHE_SHADER_DIR}/text.frag)
set(ATTACHE_SHADER_CPP "${CMAKE_CURRENT_BINARY_DIR}/generated/shader_sources.cpp")
add_custom_command(
  OUTPUT "${ATTACHE_SHADER_CPP}"
  COMMAND ${CMAKE_COMMAND} "-DSHADERS=${ATTACHE_SHADERS}" "-DOUTPUT=${ATTACHE_SHADER_CPP}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake"
  DEPENDS ${ATTACHE_SHADERS} "${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake"
  COMMENT "Embedding GLSL shaders"
  VERBATIM)

attache_library(attache_ui
  SOURCES bitmap_font.cpp
          camera.cpp
          distance_overlay.cpp
          gl_functions.cpp
          goal.cpp
          distance_backend.cpp
          image.cpp
          mesh_normals.cpp
          offscreen_context.cpp
          offscreen_renderer.cpp
          plan_preview.cpp
          plan_file.cpp
          planning_backend.cpp
          renderer.cpp
          scene_painter.cpp
          shader_program.cpp
          trajectory_overlay.cpp
          view_content.cpp
          world_state.cpp
          "${ATTACHE_SHADER_CPP}"
  PUBLIC_DEPS attache_core
  PRIVATE_DEPS attache_proximity attache_integrated nlohmann_json::nlohmann_json PNG::PNG
               ${CMAKE_DL_LIBS})
# OSMesa's header only: offscreen_context.cpp opens libOSMesa at run time (it pulls in libLLVM,
# ~45 MB resident in every process that links it).
target_include_directories(attache_ui PRIVATE
  $<TARGET_PROPERTY:PkgConfig::OSMESA,INTERFACE_INCLUDE_DIRECTORIES>)

if(ATTACHE_BUILD_GUI AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/qt/CMakeLists.txt")
  add_subdirectory(qt)
endif()
