file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(sources)
  add_library(ibdem_coupling ${sources})
else()
  add_library(ibdem_coupling INTERFACE)
endif()
get_target_property(_type ibdem_coupling TYPE)
# For now only the geometry: the IB kernels (ib/) are independent of the fluid solver's classes.
# The coupling library will link ibdem_dem and ibdem_fluid once it drives them.
if(_type STREQUAL "INTERFACE_LIBRARY")
  target_link_libraries(ibdem_coupling INTERFACE ibdem_geometry)
else()
  target_link_libraries(ibdem_coupling PUBLIC ibdem_geometry PRIVATE ibdem_warnings)
  # The fraction kernels call sqrt on values known to be >= 0 and never read errno.
  target_compile_options(ibdem_coupling PRIVATE -fno-math-errno)
endif()
