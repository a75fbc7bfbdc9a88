#pragma once
// fuzz_case_text: one fuzzing step of the case-file layer, shared by the libFuzzer target and the
// regression test of the inputs it found. Any bytes must either be read or be rejected with an
// ibdem::Error; a case that is read must survive to_toml -> read_case unchanged; a case that
// validates must go through `ibdem check`. Anything else (another exception, a crash, a
// sanitizer report, a broken round trip) is a bug.
#include <toml++/toml.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "app/check_command.hpp"
#include "core/error.hpp"
#include "io/config/case.hpp"

namespace ibdem::fuzz {

inline void fuzz_case_text(std::string_view text) {
  // Lines "#--set key=value" (TOML comments) are also fed as --set overrides.
  std::vector<std::string> overrides;
  for (std::size_t pos = 0; pos < text.size();) {
    auto end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    if (line.substr(0, 6) == "#--set") overrides.emplace_back(line.substr(6));
    pos = end + 1;
  }
  io::Case c;
  try {
    c = io::read_case(text, overrides);
  } catch (const ibdem::Error&) {
    return;
  } catch (const toml::parse_error&) {
    return;
  }
  const std::string written = io::to_toml(c);
  try {
    if (!io::same_case(io::read_case(written), c)) {
      std::fprintf(stderr, "round trip changed the case:\n%s\n", written.c_str());
      std::abort();
    }
  } catch (const ibdem::Error& e) {
    std::fprintf(stderr, "written case does not read back: %s\n%s\n", e.what(), written.c_str());
    std::abort();
  }
  try {
    io::validate(c);
  } catch (const ibdem::Error&) {
    return;
  }
  std::ostringstream sink;
  app::check_command(c, sink);
}

}  // namespace ibdem::fuzz
