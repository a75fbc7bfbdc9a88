# io: the only code that reads case files (config/) and writes outputs (vtk/, dump/, series/,
# checkpoint/).
file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT sources)
  return()
endif()
add_library(ibdem_io ${sources})
target_link_libraries(ibdem_io PUBLIC ibdem_dem ibdem_geometry)
foreach(opt ibdem_fluid ibdem_coupling ibdem_analysis)
  if(TARGET ${opt})
    target_link_libraries(ibdem_io PUBLIC ${opt})
  endif()
endforeach()
