#include "app/provenance.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/atomic_file.hpp"
#include "core/sha256.hpp"
#include "core/version.hpp"

namespace ibdem::app {

namespace fs = std::filesystem;

namespace {

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      o += '\\';
      o += ch;
    } else if (u < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", u);
      o += buf;
    } else {
      o += ch;
    }
  }
  return o + "\"";
}

// The record's members, one per line, indented by `indent` spaces.
std::string members(const Provenance& p, const std::string& indent, const std::string& extra) {
  std::ostringstream o;
  o << indent << "\"version\": " << json_string(p.version) << ",\n"
    << indent << "\"case_file\": " << json_string(p.case_file) << ",\n"
    << indent << "\"case_file_sha256\": " << json_string(p.case_file_sha256) << ",\n"
    << indent << "\"case_sha256\": " << json_string(p.case_sha256) << ",\n"
    << indent << "\"cpu\": " << json_string(p.cpu) << ",\n"
    << indent << "\"cores\": " << p.cores << ",\n"
    << indent << "\"threads\": " << p.threads << ",\n"
    << indent << "\"ranks\": " << p.ranks << ",\n"
    << indent << "\"date_utc\": " << json_string(p.date_utc) << ",\n"
    << extra << indent << "\"command\": " << json_string(p.command);
  return o.str();
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) {
        std::string v = line.substr(colon + 1);
        while (!v.empty() && v.front() == ' ') v.erase(v.begin());
        return v;
      }
    }
  return "unknown";
}

Provenance make_provenance(const std::string& case_file, const std::string& case_text, int threads,
                           const std::string& command) {
  Provenance p;
  p.version = version();
  p.case_file = case_file;
  p.case_file_sha256 = case_file.empty() ? "" : sha256_hex(read_text(case_file));
  p.case_sha256 = sha256_hex(case_text);
  p.cpu = cpu_model();
  p.cores = static_cast<int>(std::thread::hardware_concurrency());
  p.threads = threads;
  p.ranks = 1;
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  p.date_utc = buf;
  p.command = command;
  return p;
}

void record_provenance(const fs::path& out, const Provenance& p, bool restart,
                       double restart_time) {
  const fs::path file = out / "provenance.json";
  const std::string end = "\n  ]\n}\n";
  std::string text;
  if (restart && fs::exists(file)) text = read_text(file);
  if (restart && text.size() > end.size() &&
      text.compare(text.size() - end.size(), end.size(), end) == 0) {
    char t[64];
    std::snprintf(t, sizeof t, "      \"restart_time\": %.17g,\n", restart_time);
    text.resize(text.size() - end.size());
    const bool first = text.size() >= 1 && text.back() == '[';
    text += std::string(first ? "" : ",") + "\n    {\n" + members(p, "      ", t) + "\n    }" + end;
  } else {
    // A fresh run, or a folder whose record is missing or was edited: a new record.
    text = "{\n" + members(p, "  ", "") + ",\n  \"restarts\": [" + end;
  }
  write_file_atomically(file, text);
}

}  // namespace ibdem::app
