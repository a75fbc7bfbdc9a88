# The version definition is generated at every build (not at configure time), so that it names
# the commit the binary was built from.
set(version_cpp ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(ibdem_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${version_cpp}
          -DBASE=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${version_cpp}
  COMMENT "ibdem version from git describe")
add_library(ibdem_core atomic_file.cpp log.cpp sha256.cpp ${version_cpp})
add_dependencies(ibdem_core ibdem_version)
target_include_directories(ibdem_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(ibdem_core PUBLIC ibdem_warnings OpenMP::OpenMP_CXX)
