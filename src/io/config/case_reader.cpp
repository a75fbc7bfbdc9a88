// read_case: TOML text + `--set key=value` overrides -> Case, through the schema. Syntax errors,
// unknown keys, wrong types and malformed overrides throw InputError before any value is used.
#include <cctype>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "io/config/case.hpp"
#include "io/config/case_schema.hpp"

namespace ibdem::io {
namespace {

// The text of line `line` (1-based) of `text`, trimmed and shortened, for syntax errors.
std::string line_of(std::string_view text, std::size_t line) {
  std::size_t begin = 0;
  for (std::size_t l = 1; l < line && begin < text.size(); ++l) {
    const auto nl = text.find('\n', begin);
    if (nl == std::string_view::npos) return "";
    begin = nl + 1;
  }
  if (begin >= text.size()) return "";
  auto end = text.find('\n', begin);
  if (end == std::string_view::npos) end = text.size();
  std::string s(text.substr(begin, end - begin));
  for (char& ch : s)
    if (static_cast<unsigned char>(ch) < 0x20) ch = ' ';
  if (s.size() > 80) s = s.substr(0, 77) + "...";
  return s;
}

// toml++ 3.3.0 (Debian 12) has undefined behaviour (it reaches __builtin_unreachable in
// impl::is_non_ascii_horizontal_whitespace) when it tests one of these code points for
// whitespace, which it does wherever whitespace may stand: outside strings and comments, and
// right after a line-ending backslash in a multi-line basic string. Found by fuzz/run.sh.
bool toml_unsafe_code_point(char32_t c) {
  return (c >= 0xA1 && c <= 0x499) || (c >= 0x2C5E && c <= 0x2FFF) ||
         (c >= 0x3001 && c <= 0x3057) || (c >= 0xFB26 && c <= 0xFEFE);
}

// Decode the UTF-8 sequence at text[i] (0 if malformed: toml++ reports it); sets its length.
char32_t decode_utf8(std::string_view text, std::size_t i, std::size_t& len) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
  const unsigned char lead = b(0);
  len = lead < 0x80 ? 1 : lead < 0xE0 ? 2 : lead < 0xF0 ? 3 : 4;
  if (i + len > text.size()) {
    len = 1;
    return 0;
  }
  char32_t c = len == 1 ? lead : len == 2 ? lead & 0x1F : len == 3 ? lead & 0x0F : lead & 0x07;
  for (std::size_t k = 1; k < len; ++k) {
    if ((b(k) & 0xC0) != 0x80) {
      len = 1;
      return 0;
    }
    c = (c << 6) | (b(k) & 0x3F);
  }
  return c;
}

// Reject, as the syntax error it is (or, after a line-ending backslash, as a limitation), any
// code point that would make toml++ misbehave; see toml_unsafe_code_point.
void reject_toml_unsafe_text(std::string_view text, const std::string& where) {
  enum class State { normal, comment, basic, literal, ml_basic, ml_literal };
  State state = State::normal;
  bool after_line_ending_backslash = false;
  char prev = '\n';  // last significant character outside strings and comments
  std::size_t line = 1, line_start = 0;
  const auto at = [&](std::size_t i, std::string_view s) { return text.substr(i, s.size()) == s; };
  for (std::size_t i = 0; i < text.size();) {
    const char ch = text[i];
    if (ch == '\n') {
      ++line;
      line_start = i + 1;
    }
    if (static_cast<unsigned char>(ch) >= 0x80) {
      std::size_t len = 1;
      const char32_t c = decode_utf8(text, i, len);
      const bool exposed =
          state == State::normal || (state == State::ml_basic && after_line_ending_backslash);
      if (exposed && toml_unsafe_code_point(c)) {
        char hex[16];
        std::snprintf(hex, sizeof hex, "U+%04X", static_cast<unsigned>(c));
        throw InputError(
            "<file>", line_of(text, line),
            where + "line " + std::to_string(line) + ", column " +
                std::to_string(i - line_start + 1) + ": TOML syntax error: " + hex +
                (state == State::normal ? " outside a string or comment"
                                        : " right after a line-ending backslash (not supported)"));
      }
      after_line_ending_backslash = false;
      if (state == State::normal) prev = 'x';
      i += len;
      continue;
    }
    switch (state) {
      case State::normal: {
        // A quote opens a string only where a string may start; elsewhere (e.g. inside a
        // malformed number, which toml++ scans to its end for the error message) it does not.
        const bool may_open =
            prev == '\n' || prev == '=' || prev == '[' || prev == '{' || prev == ',' || prev == '.';
        if (ch == '#') state = State::comment;
        if (ch == '"' && may_open)
          state = at(i, "\"\"\"") ? (i += 2, State::ml_basic) : State::basic;
        if (ch == '\'' && may_open)
          state = at(i, "\'\'\'") ? (i += 2, State::ml_literal) : State::literal;
        if (ch != ' ' && ch != '\t' && ch != '\r') prev = ch;
        break;
      }
      case State::comment:
        if (ch == '\n') state = State::normal, prev = '\n';
        break;
      case State::basic:
        if (ch == '\\' && i + 1 < text.size() && text[i + 1] != '\n' &&
            static_cast<unsigned char>(text[i + 1]) < 0x80)
          ++i;  // an ASCII escape; a non-ASCII one is an error toml++ reports
        else if (ch == '"' || ch == '\n')
          state = State::normal, prev = ch;
        break;
      case State::literal:
        if (ch == '\'' || ch == '\n') state = State::normal, prev = ch;
        break;
      case State::ml_basic:
        if (after_line_ending_backslash && !(ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r'))
          after_line_ending_backslash = false;
        if (ch == '\\' && i + 1 < text.size()) {
          const char next = text[i + 1];
          if (next == ' ' || next == '\t' || next == '\n' || next == '\r')
            after_line_ending_backslash = true;
          else if (static_cast<unsigned char>(next) < 0x80)
            ++i;
        } else if (at(i, "\"\"\"")) {
          i += 2;
          while (i + 1 < text.size() && text[i + 1] == '"') ++i;  // """" ends with a quote
          state = State::normal, prev = '"';
        }
        break;
      case State::ml_literal:
        if (at(i, "'''")) {
          i += 2;
          while (i + 1 < text.size() && text[i + 1] == '\'') ++i;
          state = State::normal, prev = '\'';
        }
        break;
    }
    ++i;
  }
}

toml::table parse_toml(std::string_view text, const std::string& where) {
  reject_toml_unsafe_text(text, where);
  try {
    return toml::parse(text);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError("<file>", line_of(text, b.line),
                     where + "line " + std::to_string(b.line) + ", column " +
                         std::to_string(b.column) +
                         ": TOML syntax error: " + std::string(e.description()));
  }
}

std::string known_keys_of(std::string_view table) {
  std::string out;
  for (const auto& e : case_schema()) {
    const auto dot = e.key.find('.');
    const std::string_view t =
        dot == std::string::npos ? std::string_view() : std::string_view(e.key).substr(0, dot);
    if (t == table)
      out += (out.empty() ? "" : ", ") + e.key.substr(dot == std::string::npos ? 0 : dot + 1);
  }
  return out;
}

bool is_table_name(std::string_view name) {
  for (const auto& t : case_tables())
    if (!t.name.empty() && t.name == name) return true;
  return false;
}

std::string table_list() {
  std::string out;
  for (const auto& t : case_tables())
    if (!t.name.empty()) out += (out.empty() ? "[" : ", [") + t.name + "]";
  return out;
}

// Every key of the document must be in the schema.
void check_known_keys(const toml::table& root) {
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    if (find_schema_entry(key)) continue;
    if (!is_table_name(key))
      throw InputError(
          key, node_text(v),
          "unknown key; top-level keys: " + known_keys_of("") + "; tables: " + table_list());
    const auto* t = v.as_table();
    if (!t) throw InputError(key, node_text(v), "expected a table [" + key + "]");
    for (const auto& [k2, v2] : *t) {
      const std::string full = key + "." + std::string(k2.str());
      if (!find_schema_entry(full))
        throw InputError(full, node_text(v2),
                         "unknown key; keys of [" + key + "]: " + known_keys_of(key));
    }
  }
}

const toml::node* lookup(const toml::table& root, const std::string& key) {
  const auto dot = key.find('.');
  if (dot == std::string::npos) return root.get(key);
  const auto* t = root.get_as<toml::table>(key.substr(0, dot));
  return t ? t->get(key.substr(dot + 1)) : nullptr;
}

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

// Apply one `key=value` override to the document.
void apply_override(toml::table& root, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos)
    throw InputError("--set", text, "expected key=value, e.g. insertion.rate=100");
  const std::string key = trim(std::string_view(text).substr(0, eq));
  const std::string value = trim(std::string_view(text).substr(eq + 1));
  if (key.empty()) throw InputError("--set", text, "expected key=value: the key is empty");
  const SchemaEntry* entry = find_schema_entry(key);
  if (!entry)
    throw InputError(key, value,
                     "unknown key in --set; keys are table.name, e.g. pipe.diameter "
                     "(docs/case-file.md lists them)");
  if (value.empty()) throw InputError(key, value, "--set needs a value after '='");

  // The value is parsed as a TOML value; a string-valued key also takes bare text.
  const auto parse_value = [](const std::string& doc,
                              std::string& why) -> std::optional<toml::table> {
    try {
      reject_toml_unsafe_text(doc, "");
      return toml::parse(doc);
    } catch (const toml::parse_error& e) {
      why = std::string(e.description());
    } catch (const InputError& e) {
      why = e.reason();
    }
    return std::nullopt;
  };
  std::string why;
  auto parsed = parse_value("v = " + value + "\n", why);
  if (!parsed && entry->type == "string" && value.find_first_of("\"'") == std::string::npos) {
    std::string ignored;
    parsed = parse_value("v = " + string_text(value) + "\n", ignored);  // bare text, as a string
  }
  if (!parsed)
    throw InputError(key, value,
                     "not a TOML value (" + why + "); strings need quotes, arrays brackets");
  if (parsed->size() != 1 || !parsed->contains("v"))
    throw InputError(key, value, "not a single TOML value");

  const auto dot = key.find('.');
  toml::table* target = &root;
  std::string name = key;
  if (dot != std::string::npos) {
    const std::string table = key.substr(0, dot);
    name = key.substr(dot + 1);
    if (!root.get_as<toml::table>(table)) root.insert_or_assign(table, toml::table{});
    target = root.get_as<toml::table>(table);
  }
  // An override of one of two exclusive keys (inlet.velocity / inlet.schedule) replaces both.
  if (!entry->excludes.empty()) {
    const auto odot = entry->excludes.find('.');
    const std::string other =
        odot == std::string::npos ? entry->excludes : entry->excludes.substr(odot + 1);
    target->erase(other);
  }
  parsed->get("v")->visit([&](auto&& n) { target->insert_or_assign(name, std::move(n)); });
}

Case from_table(const toml::table& root) {
  check_known_keys(root);
  Case c;
  for (const auto& e : case_schema()) {
    const toml::node* n = lookup(root, e.key);
    if (n) {
      if (!e.excludes.empty() && lookup(root, e.excludes))
        throw InputError(e.key, node_text(*n),
                         "give either " + e.key + " or " + e.excludes + ", not both");
      e.read(*n, c);
    } else if (e.fallback) {
      e.fallback(c);
    }
  }
  c.dem.fluid_density = c.fluid.density;  // buoyancy uses the fluid's density (one key)
  return c;
}

Case read_case_impl(std::string_view text, std::span<const std::string> overrides,
                    const std::string& where) {
  toml::table root = parse_toml(text, where);
  for (const auto& o : overrides) apply_override(root, o);
  return from_table(root);
}

}  // namespace

Case read_case(std::string_view toml_text, std::span<const std::string> overrides) {
  return read_case_impl(toml_text, overrides, "");
}

Case read_case_file(const std::filesystem::path& path, std::span<const std::string> overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("<file>", path.string(), "cannot open the case file");
  std::ostringstream ss;
  ss << in.rdbuf();
  Case c = read_case_impl(ss.str(), overrides, path.string() + ": ");
  // A grains file is named relative to the case file's folder; the resolved case (case.toml of
  // a run, checkpoints) holds it absolute, so it reads the same from anywhere.
  std::string& grains = c.initial.grains_file;
  if (!grains.empty() && std::filesystem::path(grains).is_relative())
    grains = std::filesystem::absolute(path.parent_path() / grains).lexically_normal().string();
  return c;
}

}  // namespace ibdem::io
