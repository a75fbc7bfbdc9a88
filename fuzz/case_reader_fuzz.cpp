// libFuzzer target: arbitrary bytes into the case-file reader (fuzz/run.sh builds and runs it).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "case_reader_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ibdem::fuzz::fuzz_case_text(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
