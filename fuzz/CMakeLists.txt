# libFuzzer targets (clang only). Build and run: fuzz/run.sh [seconds], or
#   CXX=clang++ cmake -S . -B build-fuzz -DIBDEM_FUZZ=ON && cmake --build build-fuzz --target case_reader_fuzz
# The code under test (case files, the pipe path, the check command) is compiled into the target
# with the fuzzer's coverage and the address + undefined-behaviour sanitizers.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "IBDEM_FUZZ needs clang: CXX=clang++ cmake -DIBDEM_FUZZ=ON ...")
endif()
file(GLOB fuzzed_sources CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/src/io/config/*.cpp
     ${CMAKE_SOURCE_DIR}/src/geometry/*.cpp
     ${CMAKE_SOURCE_DIR}/src/app/check_command.cpp)
add_executable(case_reader_fuzz case_reader_fuzz.cpp ${fuzzed_sources})
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
               -fno-omit-frame-pointer -g)
target_compile_options(case_reader_fuzz PRIVATE ${fuzz_flags})
target_link_options(case_reader_fuzz PRIVATE ${fuzz_flags})
target_link_libraries(case_reader_fuzz PRIVATE ibdem_core)
