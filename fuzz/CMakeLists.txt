# libFuzzer targets (clang only). Build and run: fuzz/run.sh [case_reader|command_line] [runs]
# With IBDEM_FUZZ the whole build is instrumented for coverage and checked by the address and
# undefined-behaviour sanitizers (top-level CMakeLists.txt); the targets add libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "IBDEM_FUZZ needs clang: CXX=clang++ cmake -DIBDEM_FUZZ=ON ...")
endif()
foreach(target case_reader_fuzz command_line_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE ibdem_app)
endforeach()
