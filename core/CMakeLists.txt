# core: geometry, meshes (assimp), robot model (urdfdom), kinematics, scene files.
# No Qt, GL or OMPL here; third-party types stay out of the public headers.
# tinyobjloader (header with its implementation, compiled into obj_reader.cpp): plain .obj files
# without assimp's 16 MB-per-file stream buffer (core/obj_reader.h).
find_path(TINYOBJLOADER_INCLUDE_DIR tiny_obj_loader.h REQUIRED)
attache_library(attache_core
  SOURCES error.cpp
          mesh.cpp
          primitives.cpp
          mesh_io.cpp
          obj_reader.cpp
          ply_check.cpp
          collada_check.cpp
          file_bytes.cpp
          output_file.cpp
          robot_model.cpp
          kinematics.cpp
          inverse_kinematics.cpp
          scene.cpp
          scene_loader.cpp
          scene_expression.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS assimp::assimp urdfdom::urdfdom_model yaml-cpp)
target_include_directories(attache_core SYSTEM PRIVATE "${TINYOBJLOADER_INCLUDE_DIR}")
