# app: the sub-commands (run, check, show-config, ...) as a library, and the thin `ibdem` program.
file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER sources EXCLUDE REGEX ".*/main\\.cpp$")
if(NOT sources OR NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  return()
endif()
add_library(ibdem_app ${sources})
target_link_libraries(ibdem_app PUBLIC ibdem_io)
# The Python package of the post-processing sub-commands (app/python_tools.hpp).
target_compile_definitions(ibdem_app PRIVATE IBDEM_PYTHON_DIR="${CMAKE_SOURCE_DIR}/python")
add_executable(ibdem main.cpp)
target_link_libraries(ibdem PRIVATE ibdem_app)
