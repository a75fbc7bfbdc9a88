#pragma once
// Materials of the Chung & Ooi (2011) benchmarks (Granular Matter 13:643-656, Table 1) and of
// the paper (Schnorr Filho et al. 2022, Table 4), as test data. Values as collected in the
// project's literature notes §5.3 (yade Test1-4 scripts, Kratos DEM_benchmarks_class.py, PySPH).
#include <limits>

#include "dem/contact/hertz_mindlin.hpp"

namespace ibdem::dem::test {

struct Solid {
  double youngs_modulus;  // Pa
  double poisson_ratio;   // -
  double density;         // kg/m3
};

inline constexpr Solid kGlass{48e9, 0.20, 2800.0};
inline constexpr Solid kLimestone{20e9, 0.25, 2500.0};
inline constexpr Solid kAlAlloy{70e9, 0.33, 2699.0};
inline constexpr Solid kMgAlloy{40e9, 0.35, 1800.0};
inline constexpr Solid kAlOxide{380e9, 0.23, 4000.0};
inline constexpr Solid kCastIron{100e9, 0.25, 7000.0};
inline constexpr Solid kSteel{208e9, 0.30, 7850.0};
inline constexpr Solid kPolyethylene{1e9, 0.40, 1400.0};
inline constexpr Solid kNylon{2.5e9, 0.40, 1000.0};
inline constexpr Solid kCopper{120e9, 0.35, 8900.0};
inline constexpr Solid kPaperGrain{33e6, 0.41, 1140.0};  // paper Table 4: d = 6 mm

inline Material material(const Solid& s, double restitution, double friction) {
  return Material{s.youngs_modulus, s.poisson_ratio, restitution, friction};
}

/// A rigid plane carrying the pair's restitution and friction (combine() takes the smaller).
inline Material rigid(double restitution, double friction) {
  return Material{std::numeric_limits<double>::infinity(), 0.0, restitution, friction};
}

}  // namespace ibdem::dem::test
