# One test executable per source file, so a slow or broken area does not hide the others.
foreach(name mesh primitives mesh_io robot_model kinematics inverse_kinematics scene_loader)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.cpp")
    attache_test(test_core_${name} SOURCES test_${name}.cpp DEPS attache_core LABELS core)
  endif()
endforeach()
