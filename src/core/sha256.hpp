#pragma once
// SHA-256 (FIPS 180-4, "Secure Hash Standard", 2015, §6.2) of a byte string, as 64 lowercase hex
// digits: the case file's and the resolved case's fingerprint in provenance.json, comparable with
// `sha256sum`.
#include <string>
#include <string_view>

namespace ibdem {

std::string sha256_hex(std::string_view bytes);

}  // namespace ibdem
