#pragma once
// ArchiveWriter / ArchiveReader: the versioned binary checkpoint format. Layout (native byte
// order, little-endian on every supported machine):
//   header:  "IBDEMCKP" | u32 format version | u32 0 | u64 payload bytes | u64 FNV-1a-64 of payload
//   payload: string code version | string case text | sections...
//   section: string name | string element type | u64 element bytes | u64 count | count*bytes
//   string:  u64 length | bytes
// The checksum is the 64-bit FNV-1a hash (Fowler, Noll, Vo; draft-eastlake-fnv) of the payload.
// The writer streams through AtomicFile and patches the header last, so a file under the final
// name is always complete; the reader rejects a wrong magic/version, a size or checksum mismatch
// and a section read with the wrong type or count, with an ibdem::Error naming the problem.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/error.hpp"
#include "core/vec3.hpp"
#include "core/version.hpp"

namespace ibdem {
class AtomicFile;
}

namespace ibdem::io {

inline constexpr char kArchiveMagic[8] = {'I', 'B', 'D', 'E', 'M', 'C', 'K', 'P'};
inline constexpr std::uint32_t kArchiveFormatVersion = 1;

/// The element-type tag stored with a section: a name for the common types, "pod<N>" otherwise.
template <class T>
std::string archive_type_name() {
  static_assert(std::is_trivially_copyable_v<T>, "archive sections hold trivially copyable data");
  if constexpr (std::is_same_v<T, double>)
    return "f64";
  else if constexpr (std::is_same_v<T, float>)
    return "f32";
  else if constexpr (std::is_same_v<T, std::int64_t>)
    return "i64";
  else if constexpr (std::is_same_v<T, std::uint64_t>)
    return "u64";
  else if constexpr (std::is_same_v<T, std::int32_t>)
    return "i32";
  else if constexpr (std::is_same_v<T, std::uint32_t>)
    return "u32";
  else if constexpr (std::is_same_v<T, std::int8_t>)
    return "i8";
  else if constexpr (std::is_same_v<T, std::uint8_t>)
    return "u8";
  else if constexpr (std::is_same_v<T, char>)
    return "char";
  else if constexpr (std::is_same_v<T, Vec3>)
    return "vec3";
  else
    return "pod<" + std::to_string(sizeof(T)) + ">";
}

/// FNV-1a 64-bit hash, continued from `h` (start with kFnvOffset).
inline constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
std::uint64_t fnv1a64(const void* data, std::size_t bytes, std::uint64_t h = kFnvOffset);

class ArchiveWriter {
 public:
  /// Open `path` (through a temporary name) and write the code version (default: this build's,
  /// core/version.hpp) and the case text.
  ArchiveWriter(std::filesystem::path path, std::string_view case_text,
                std::string_view code_version = version());
  ~ArchiveWriter();  // without commit(), nothing appears under `path`
  ArchiveWriter(const ArchiveWriter&) = delete;
  ArchiveWriter& operator=(const ArchiveWriter&) = delete;

  /// A section of raw elements; names must be unique within the archive.
  template <class T>
  void write(std::string_view name, std::span<const T> values) {
    write_raw(name, archive_type_name<T>(), sizeof(T), values.size(), values.data());
  }
  template <class T>
  void write(std::string_view name, std::span<T> values) {
    write(name, std::span<const T>(values));
  }
  template <class T>
  void write(std::string_view name, const std::vector<T>& values) {
    write(name, std::span<const T>(values));
  }
  /// One value as a section of one element.
  template <class T>
  void write_value(std::string_view name, const T& value) {
    write(name, std::span<const T>(&value, 1));
  }
  void write_string(std::string_view name, std::string_view text);

  /// Patch the header (size, checksum) and rename to the final name.
  void commit();

 private:
  void write_raw(std::string_view name, const std::string& type, std::uint64_t elem_bytes,
                 std::uint64_t count, const void* data);
  void put(const void* data, std::size_t bytes);
  void put_string(std::string_view s);
  std::unique_ptr<AtomicFile> file_;
  std::filesystem::path path_;
  std::uint64_t payload_bytes_ = 0, hash_ = kFnvOffset;
  std::vector<std::string> names_;
};

class ArchiveReader {
 public:
  /// Read and validate `path` whole (magic, format version, size, checksum, section table).
  explicit ArchiveReader(const std::filesystem::path& path);

  const std::string& code_version() const { return code_version_; }
  const std::string& case_text() const { return case_text_; }
  std::uint32_t format_version() const { return kArchiveFormatVersion; }
  bool has(std::string_view name) const { return sections_.find(name) != sections_.end(); }
  std::vector<std::string> names() const;

  /// The elements of section `name`; throws if absent or stored with another type.
  template <class T>
  std::vector<T> read(std::string_view name) const {
    const Section& s = section(name, archive_type_name<T>(), sizeof(T));
    std::vector<T> v(s.count);
    if (s.count > 0) std::memcpy(v.data(), s.data, s.count * sizeof(T));
    return v;
  }
  /// Into caller-owned storage; throws unless the section holds exactly out.size() elements.
  template <class T>
  void read_into(std::string_view name, std::span<T> out) const {
    const Section& s = section(name, archive_type_name<T>(), sizeof(T));
    if (s.count != out.size())
      throw Error(path_ + ": section '" + std::string(name) + "' holds " + std::to_string(s.count) +
                  " elements, expected " + std::to_string(out.size()));
    if (s.count > 0) std::memcpy(out.data(), s.data, s.count * sizeof(T));
  }
  /// A section written by write_value(); throws unless it holds exactly one element.
  template <class T>
  T read_value(std::string_view name) const {
    T v{};
    read_into(name, std::span<T>(&v, 1));
    return v;
  }
  std::string read_string(std::string_view name) const;

 private:
  struct Section {
    std::string type;
    std::uint64_t elem_bytes = 0, count = 0;
    const char* data = nullptr;
  };
  const Section& section(std::string_view name, const std::string& type,
                         std::uint64_t elem_bytes) const;
  std::string path_;
  std::vector<char> bytes_;
  std::string code_version_, case_text_;
  std::map<std::string, Section, std::less<>> sections_;
};

}  // namespace ibdem::io
