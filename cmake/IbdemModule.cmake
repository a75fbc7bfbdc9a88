# ibdem_module(<name> DEPENDS <libs>... [PRIVATE_OPTIONS <flags>...])
# One library per src/<name>/ folder, built from every *.cpp below it, linking only the modules
# it may depend on (docs/dev/architecture.md): the build enforces the dependency direction.
function(ibdem_module name)
  cmake_parse_arguments(arg "" "" "DEPENDS;PRIVATE_OPTIONS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(ibdem_${name} ${sources})
  target_link_libraries(ibdem_${name} PUBLIC ${arg_DEPENDS} PRIVATE ibdem_warnings)
  if(arg_PRIVATE_OPTIONS)
    target_compile_options(ibdem_${name} PRIVATE ${arg_PRIVATE_OPTIONS})
  endif()
endfunction()
