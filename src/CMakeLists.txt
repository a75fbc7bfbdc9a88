# One library target per module folder; the build enforces the dependency direction:
# core <- geometry <- dem, core <- geometry <- grid <- fluid; coupling sees dem and fluid;
# analysis, io and app sit on top.
foreach(module core geometry dem grid fluid coupling analysis io app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
