# Writes OUTPUT: a C++ file defining attache::ui::shader_source::<name> for every file in
# SHADERS (raw string literals). Run in script mode from ui/CMakeLists.txt.
set(content "// Generated from resources/shaders by ui/embed_shaders.cmake. Do not edit.\n")
string(APPEND content "#include \"ui/shader_sources.h\"\n\nnamespace attache::ui::shader_source {\n\n")
foreach(file ${SHADERS})
  get_filename_component(base "${file}" NAME)
  string(REPLACE "." "_" symbol "${base}")
  file(READ "${file}" text)
  string(APPEND content "const char* const ${symbol} = R\"attache_glsl(${text})attache_glsl\";\n\n")
endforeach()
string(APPEND content "}  // namespace attache::ui::shader_source\n")
file(WRITE "${OUTPUT}.tmp" "${content}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUTPUT}.tmp" "${OUTPUT}")
file(REMOVE "${OUTPUT}.tmp")
