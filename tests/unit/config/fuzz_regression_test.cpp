// Replays the inputs the case-file fuzzer found (fuzz/regressions/) and its seeds (fuzz/seeds/)
// through the fuzzing step itself (fuzz/case_reader_harness.hpp): each must be read or rejected
// with an InputError, and round-trip exactly. Oracle: the harness's invariants; the sanitizers
// of the fuzz build catch what this Release replay cannot. No tolerance: pass or abort.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../../../fuzz/case_reader_harness.hpp"
#include "core/error.hpp"

namespace ibdem::io {
namespace {

TEST(CaseFuzzRegressions, EveryStoredInputIsReadOrRejected) {
  int replayed = 0;
  for (const char* dir : {"/fuzz/regressions", "/fuzz/seeds"}) {
    for (const auto& f : std::filesystem::directory_iterator(std::string(IBDEM_SOURCE_DIR) + dir)) {
      std::ifstream in(f.path(), std::ios::binary);
      std::stringstream ss;
      ss << in.rdbuf();
      SCOPED_TRACE(f.path().string());
      fuzz::fuzz_case_text(ss.str());
      ++replayed;
    }
  }
  EXPECT_GE(replayed, 2);
}

// toml++ 3.3.0 reaches __builtin_unreachable when it tests some non-ASCII code points (here
// U+00E9 and U+FEF9) for whitespace; the reader rejects them outside strings and comments
// first, and keeps accepting them inside.
TEST(CaseFuzzRegressions, NonAsciiOutsideStringsIsASyntaxError) {
  for (const std::string text :
       {"\xef\xbb\xb9x = 1\n", "title = \"a\" \xc3\xa9\n", "[time]\nend = 1\xc3\xa9\n",
        "[time]\nend = 0.03\x05\"\"\"\xc3\xa9\n"}) {
    try {
      (void)read_case(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "<file>");
      EXPECT_NE(e.reason().find("syntax error"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(read_case("title = \"caf\xc3\xa9\" # \xc3\xa9t\xc3\xa9\n").title, "caf\xc3\xa9");
  EXPECT_EQ(read_case("title = '''\xc3\xa9'''\n").title, "\xc3\xa9");
  // The same for --set values; bare text for a string key must be valid UTF-8.
  const std::vector<std::string> cafe = {"title=caf\xc3\xa9"};
  EXPECT_EQ(read_case("", cafe).title, "caf\xc3\xa9");
  for (const std::string o : {"insertion.rate=1\xc3\xa9", "title=caf\xff"}) {
    const std::vector<std::string> bad = {o};
    EXPECT_THROW((void)read_case("", bad), InputError) << o;
  }
}

}  // namespace
}  // namespace ibdem::io
