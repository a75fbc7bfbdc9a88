#pragma once
// TOML text of single values, for the case writer and for error messages.
#include <string>
#include <string_view>

namespace ibdem::io {

/// A double as the shortest TOML float text that reads back to the same value ("1.0", "2e-05",
/// "inf", "nan").
std::string float_text(double v);
/// A string as a TOML basic string (quoted, escaped).
std::string string_text(std::string_view s);

}  // namespace ibdem::io
