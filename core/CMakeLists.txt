# core: geometry, meshes (assimp), robot model (urdfdom), kinematics, scene files.
# No Qt, GL or OMPL here; third-party types stay out of the public headers.
attache_library(attache_core
  SOURCES error.cpp
          mesh.cpp
          primitives.cpp
          mesh_io.cpp
          ply_check.cpp
          output_file.cpp
          robot_model.cpp
          kinematics.cpp
          inverse_kinematics.cpp
          scene.cpp
          scene_loader.cpp
          scene_expression.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS assimp::assimp urdfdom::urdfdom_model yaml-cpp)
