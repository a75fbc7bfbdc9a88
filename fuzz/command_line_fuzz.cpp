// libFuzzer target: arbitrary argument vectors into the command line and its --set overrides
// (fuzz/run.sh command_line builds and runs it).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "command_line_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ibdem::fuzz::fuzz_command_line(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
