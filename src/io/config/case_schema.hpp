#pragma once
// CaseSchema: one entry per case-file key (type, unit, default, one line of doc, and how it is
// read from and written to a Case). The reader, the writer, the equality and the reference
// documentation (docs/case-file.md) all walk this one table, so a new key is one new entry.
#include <toml++/toml.h>

#include <functional>
#include <span>
#include <string>

#include "io/config/case.hpp"
#include "io/config/toml_text.hpp"

namespace ibdem::io {

struct SchemaEntry {
  std::string key;   // "table.name", or "name" at the top level
  std::string type;  // as shown in the documentation: float, integer, string, ...
  std::string unit;  // SI unit, "-" when dimensionless
  std::string doc;   // one line
  /// Read the node into the case; throws InputError(key, value, reason) on a wrong type.
  std::function<void(const toml::node&, Case&)> read;
  /// The value as TOML text; empty when the key is unset (optional keys only).
  std::function<std::string(const Case&)> write;
  std::function<bool(const Case&, const Case&)> equal;
  /// For a key absent from the file: set its default from another key (e.g. wall <- particles).
  std::function<void(Case&)> fallback;
  std::string default_doc;  // overrides the printed default (fallbacks, optional keys)
  std::string excludes;     // a key that must not be given together with this one
};

/// All keys, in the order of the tables in the documentation and the written case.
std::span<const SchemaEntry> case_schema();
/// The entry for a key, or nullptr.
const SchemaEntry* find_schema_entry(std::string_view key);
/// The tables of the case file in order ("" for the top-level keys), with a line of doc each.
struct SchemaTable {
  std::string name;
  std::string doc;
};
std::span<const SchemaTable> case_tables();

/// A grain's motion from its name ("free", "fixed", "prescribed"; InputError naming `key`
/// otherwise), and back.
dem::Motion motion_from_text(std::string_view text, const std::string& key);
std::string motion_text(dem::Motion m);

/// A node as short TOML text for error messages (one line, at most ~80 characters).
std::string node_text(const toml::node& node);

}  // namespace ibdem::io
