#include "io/checkpoint/archive.hpp"

#include <algorithm>
#include <fstream>

#include "core/atomic_file.hpp"

namespace ibdem::io {

namespace {

constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 8 + 8;

}  // namespace

std::uint64_t fnv1a64(const void* data, std::size_t bytes, std::uint64_t h) {
  constexpr std::uint64_t prime = 1099511628211ull;
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) {
    h ^= p[i];
    h *= prime;
  }
  return h;
}

ArchiveWriter::ArchiveWriter(std::filesystem::path path, std::string_view case_text,
                             std::string_view code_version)
    : file_(std::make_unique<AtomicFile>(path, true)), path_(std::move(path)) {
  const char zeros[kHeaderBytes] = {};
  file_->stream().write(zeros, kHeaderBytes);  // patched by commit()
  put_string(code_version);
  put_string(case_text);
}

ArchiveWriter::~ArchiveWriter() = default;

void ArchiveWriter::put(const void* data, std::size_t bytes) {
  if (!file_) throw Error(path_.string() + ": archive already committed");
  file_->stream().write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
  hash_ = fnv1a64(data, bytes, hash_);
  payload_bytes_ += bytes;
}

void ArchiveWriter::put_string(std::string_view s) {
  const std::uint64_t n = s.size();
  put(&n, sizeof n);
  put(s.data(), s.size());
}

void ArchiveWriter::write_raw(std::string_view name, const std::string& type,
                              std::uint64_t elem_bytes, std::uint64_t count, const void* data) {
  if (std::find(names_.begin(), names_.end(), name) != names_.end())
    throw Error(path_.string() + ": archive section '" + std::string(name) + "' written twice");
  names_.emplace_back(name);
  put_string(name);
  put_string(type);
  put(&elem_bytes, sizeof elem_bytes);
  put(&count, sizeof count);
  put(data, elem_bytes * count);
}

void ArchiveWriter::write_string(std::string_view name, std::string_view text) {
  write_raw(name, "string", 1, text.size(), text.data());
}

void ArchiveWriter::commit() {
  if (!file_) throw Error(path_.string() + ": archive already committed");
  std::ofstream& out = file_->stream();
  out.seekp(0);
  out.write(kArchiveMagic, sizeof kArchiveMagic);
  const std::uint32_t version = kArchiveFormatVersion, reserved = 0;
  out.write(reinterpret_cast<const char*>(&version), sizeof version);
  out.write(reinterpret_cast<const char*>(&reserved), sizeof reserved);
  out.write(reinterpret_cast<const char*>(&payload_bytes_), sizeof payload_bytes_);
  out.write(reinterpret_cast<const char*>(&hash_), sizeof hash_);
  file_->commit();
  file_.reset();
}

ArchiveReader::ArchiveReader(const std::filesystem::path& path) : path_(path.string()) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error("cannot open checkpoint " + path_);
  const auto size = static_cast<std::size_t>(in.tellg());
  in.seekg(0);
  bytes_.resize(size);
  in.read(bytes_.data(), static_cast<std::streamsize>(size));
  if (!in) throw Error("cannot read checkpoint " + path_);

  if (size < kHeaderBytes || std::memcmp(bytes_.data(), kArchiveMagic, 8) != 0)
    throw Error(path_ + ": not an ibdem checkpoint (no IBDEMCKP header)");
  std::uint32_t version = 0, reserved = 0;
  std::uint64_t payload = 0, hash = 0;
  std::memcpy(&version, bytes_.data() + 8, 4);
  std::memcpy(&reserved, bytes_.data() + 12, 4);
  std::memcpy(&payload, bytes_.data() + 16, 8);
  std::memcpy(&hash, bytes_.data() + 24, 8);
  if (version != kArchiveFormatVersion)
    throw Error(path_ + ": checkpoint format version " + std::to_string(version) +
                ", this build reads version " + std::to_string(kArchiveFormatVersion));
  if (reserved != 0) throw Error(path_ + ": checkpoint header corrupt (reserved field set)");
  if (payload != size - kHeaderBytes)
    throw Error(path_ + ": checkpoint truncated or padded: " + std::to_string(size - kHeaderBytes) +
                " payload bytes, header says " + std::to_string(payload));
  if (fnv1a64(bytes_.data() + kHeaderBytes, payload) != hash)
    throw Error(path_ + ": checkpoint checksum mismatch (corrupt file)");

  // Parse the payload; the checksum passed, so a failure here means a writer bug.
  std::size_t pos = kHeaderBytes;
  const auto take = [&](std::uint64_t n) {
    if (n > size - pos) throw Error(path_ + ": checkpoint payload malformed");
    const char* p = bytes_.data() + pos;
    pos += n;
    return p;
  };
  const auto u64 = [&] {
    std::uint64_t v;
    std::memcpy(&v, take(8), 8);
    return v;
  };
  const auto str = [&] {
    const std::uint64_t n = u64();
    return std::string(take(n), n);
  };
  code_version_ = str();
  case_text_ = str();
  while (pos < size) {
    std::string name = str();
    Section s;
    s.type = str();
    s.elem_bytes = u64();
    s.count = u64();
    if (s.elem_bytes != 0 && s.count > (size - pos) / s.elem_bytes)
      throw Error(path_ + ": checkpoint section '" + name + "' runs past the end");
    s.data = take(s.elem_bytes * s.count);
    sections_.emplace(std::move(name), std::move(s));
  }
}

std::vector<std::string> ArchiveReader::names() const {
  std::vector<std::string> r;
  for (const auto& [name, s] : sections_) r.push_back(name);
  return r;
}

const ArchiveReader::Section& ArchiveReader::section(std::string_view name, const std::string& type,
                                                     std::uint64_t elem_bytes) const {
  const auto it = sections_.find(name);
  if (it == sections_.end())
    throw Error(path_ + ": checkpoint has no section '" + std::string(name) + "'");
  const Section& s = it->second;
  if (s.type != type || s.elem_bytes != elem_bytes)
    throw Error(path_ + ": checkpoint section '" + std::string(name) + "' holds " + s.type + " (" +
                std::to_string(s.elem_bytes) + " bytes each), read as " + type + " (" +
                std::to_string(elem_bytes) + " bytes each)");
  return s;
}

std::string ArchiveReader::read_string(std::string_view name) const {
  const Section& s = section(name, "string", 1);
  return std::string(s.data, s.count);
}

}  // namespace ibdem::io
