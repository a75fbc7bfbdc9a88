add_library(ibdem_core atomic_file.cpp log.cpp)
target_include_directories(ibdem_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(ibdem_core PUBLIC ibdem_warnings OpenMP::OpenMP_CXX)
target_compile_definitions(ibdem_core PUBLIC IBDEM_VERSION="${IBDEM_VERSION_STRING}")
