// Checkpoint archive. Oracle: the written data itself — a round trip must give back every byte
// (memcmp, so no tolerance), and any change to the file (one flipped byte anywhere, a truncation
// at any length) must be rejected with ibdem::Error, since FNV-1a-64 changes with any single
// byte and the header records the payload size. Source: the format in io/checkpoint/archive.hpp.
#include "io/checkpoint/archive.hpp"
#include "core/version.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "temp_dir.hpp"

namespace ibdem::io {
namespace {

struct Pair {  // a user POD type, stored as "pod<16>"
  std::int64_t a;
  double b;
};

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void dump(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

constexpr char kCaseText[] = "[fluid]\ndensity = 1000.0\n# utf-8 \xc3\xa9, a \0 kept\n";

/// Writes an archive with sections of every common kind; returns the values written.
struct Sample {
  std::vector<double> x;
  std::vector<Vec3> v;
  std::vector<std::uint64_t> ids;
  std::vector<Pair> pairs;
  std::string case_text = std::string(kCaseText, sizeof kCaseText - 1);
};

Sample write_sample(const std::filesystem::path& p) {
  Sample s;
  Rng rng(3);
  for (int i = 0; i < 1000; ++i) {
    s.x.push_back(rng.uniform(-1, 1) * 1e-3);
    s.v.push_back({rng.uniform(), rng.uniform(), rng.uniform()});
    s.ids.push_back(rng.next_u64());
  }
  s.x.push_back(std::numeric_limits<double>::quiet_NaN());  // bits, not values, round-trip
  s.x.push_back(-0.0);
  s.pairs = {{1, 0.5}, {-7, 1e300}};
  ArchiveWriter w(p, s.case_text, "9.9.9+test");
  w.write("x", s.x);
  w.write("v", s.v);
  w.write("ids", s.ids);
  w.write("pairs", s.pairs);
  w.write("empty", std::vector<double>{});
  w.write_value("time", 1.25);
  w.write_string("rng", "state text");
  w.commit();
  return s;
}

TEST(Archive, RoundTripIsBitIdentical) {
  test::TempDir dir;
  const auto p = dir / "state.bin";
  const Sample s = write_sample(p);
  EXPECT_FALSE(dir.has_tmp_files());

  const ArchiveReader r(p);
  EXPECT_EQ(r.code_version(), "9.9.9+test");
  EXPECT_EQ(r.case_text(), s.case_text);
  const auto x = r.read<double>("x");
  ASSERT_EQ(x.size(), s.x.size());
  EXPECT_EQ(std::memcmp(x.data(), s.x.data(), x.size() * sizeof(double)), 0);
  const auto v = r.read<Vec3>("v");
  ASSERT_EQ(v.size(), s.v.size());
  EXPECT_EQ(std::memcmp(v.data(), s.v.data(), v.size() * sizeof(Vec3)), 0);
  EXPECT_EQ(r.read<std::uint64_t>("ids"), s.ids);
  const auto pairs = r.read<Pair>("pairs");
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[1].a, -7);
  EXPECT_EQ(pairs[1].b, 1e300);
  EXPECT_TRUE(r.read<double>("empty").empty());
  EXPECT_EQ(r.read_value<double>("time"), 1.25);
  EXPECT_EQ(r.read_string("rng"), "state text");
  std::vector<std::uint64_t> into(s.ids.size());
  r.read_into("ids", std::span<std::uint64_t>(into));
  EXPECT_EQ(into, s.ids);
  EXPECT_TRUE(r.has("x"));
  EXPECT_FALSE(r.has("y"));
}

TEST(Archive, DefaultCodeVersionIsTheBuildVersion) {
  test::TempDir dir;
  {
    ArchiveWriter w(dir / "a.bin", "case");
    w.commit();
  }
  EXPECT_EQ(ArchiveReader(dir / "a.bin").code_version(), std::string(ibdem::version()));
}

TEST(Archive, WrongTypeCountOrNameIsAnError) {
  test::TempDir dir;
  const auto p = dir / "state.bin";
  write_sample(p);
  const ArchiveReader r(p);
  EXPECT_THROW(r.read<float>("x"), Error);
  EXPECT_THROW(r.read<std::int64_t>("ids"), Error);  // u64 stored, i64 asked
  EXPECT_THROW(r.read<double>("missing"), Error);
  std::vector<double> wrong(3);
  EXPECT_THROW(r.read_into("x", std::span<double>(wrong)), Error);
  EXPECT_THROW(r.read_value<double>("x"), Error);
}

TEST(Archive, DuplicateSectionIsAnError) {
  test::TempDir dir;
  ArchiveWriter w(dir / "a.bin", "case");
  w.write_value("t", 1.0);
  EXPECT_THROW(w.write_value("t", 2.0), Error);
}

TEST(Archive, AnyFlippedByteIsDetected) {
  // A small archive, so that every single byte (header, strings, section table, data) is tried.
  test::TempDir dir;
  const auto p = dir / "state.bin";
  {
    ArchiveWriter w(p, "[time]\nend = 1.0\n", "1.0");
    w.write("x", std::vector<double>{1.0, -2.5, 1e-300});
    w.write("ids", std::vector<std::uint64_t>{7, 8});
    w.write_string("s", "abc");
    w.commit();
  }
  const std::string good = slurp(p);
  ASSERT_NO_THROW(ArchiveReader{p});
  ASSERT_GT(good.size(), 100u);
  std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);  // flip in place
  for (std::size_t i = 0; i < good.size(); ++i) {
    const auto at = static_cast<std::streamoff>(i);
    f.seekp(at).put(static_cast<char>(good[i] ^ 0x10)).flush();
    EXPECT_THROW(ArchiveReader{p}, Error) << "flipped byte " << i;
    f.seekp(at).put(good[i]).flush();
  }
  f.close();
  EXPECT_NO_THROW(ArchiveReader{p});  // every byte restored: valid again
}

TEST(Archive, TruncatedFileIsDetected) {
  test::TempDir dir;
  const auto p = dir / "state.bin";
  write_sample(p);
  const std::string good = slurp(p);
  for (const std::size_t n : {std::size_t{0}, std::size_t{7}, std::size_t{31}, std::size_t{32},
                              good.size() / 2, good.size() - 1}) {
    dump(p, good.substr(0, n));
    EXPECT_THROW(ArchiveReader{p}, Error) << "truncated to " << n << " bytes";
  }
  dump(p, good + "x");  // trailing garbage is as wrong as a missing tail
  EXPECT_THROW(ArchiveReader{p}, Error);
  EXPECT_THROW(ArchiveReader{dir / "absent.bin"}, Error);
}

TEST(Archive, UncommittedWriterLeavesNothing) {
  test::TempDir dir;
  {
    ArchiveWriter w(dir / "state.bin", "case");
    w.write_value("t", 1.0);
  }  // destroyed without commit: as if the run died mid-write
  EXPECT_FALSE(std::filesystem::exists(dir / "state.bin"));
  EXPECT_FALSE(dir.has_tmp_files());
}

TEST(Archive, Fnv1a64MatchesPublishedVectors) {
  // Test vectors of the FNV-1a 64-bit hash (draft-eastlake-fnv, section on test vectors).
  EXPECT_EQ(fnv1a64("", 0), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a", 1), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar", 6), 0x85944171f73967e8ull);
}

}  // namespace
}  // namespace ibdem::io
