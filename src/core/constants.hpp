#pragma once
// Mathematical constants (SI physical constants live in the case file, never here).
namespace ibdem {
inline constexpr double kPi = 3.14159265358979323846;
}  // namespace ibdem
