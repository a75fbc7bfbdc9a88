// `ibdem check`: the derived numbers of the paper's case II. Oracles: the dimensionless groups
// recomputed here from Table 4 (Re = rho U D / mu = 1524, Re_p = 360, St = S Re_p / 9 = 45.6,
// D/d = 4.233), and DESIGN §1's check of scales (Hertz t_c = 4.2e-4 s at 0.1 m/s, Rayleigh time
// 9.9e-5 s). The command prints 4 significant digits, so the text is compared at that precision.
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>

#include "app/check_command.hpp"
#include "io/config/case.hpp"

namespace ibdem::app {
namespace {

std::string four_digits(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

TEST(CheckCommand, PrintsThePapersDimensionlessGroups) {
  const io::Case c;
  std::ostringstream out;
  ASSERT_EQ(check_command(c, out), 0);
  const std::string s = out.str();
  const double rho_f = 1000.0, mu = 1e-3, u = 0.06, big_d = 0.0254, d = 0.006, rho_s = 1140.0;
  for (const double v : {rho_f * u * big_d / mu, rho_f * u * d / mu,
                         rho_s / rho_f * (rho_f * u * d / mu) / 9.0, big_d / d})
    EXPECT_NE(s.find(four_digits(v)), std::string::npos) << four_digits(v) << "\n" << s;
  EXPECT_NE(s.find("0.000423"), std::string::npos) << s;  // Hertz grain-grain, 0.1 m/s
  EXPECT_NE(s.find("9.86e-05"), std::string::npos) << s;  // Rayleigh time
  EXPECT_NE(s.find("(none: the paper's elbow)"), std::string::npos) << s;
}

TEST(CheckCommand, ListsTheKeysThatDifferFromTheDefaults) {
  const std::vector<std::string> o = {"insertion.rate=100"};
  std::ostringstream out;
  ASSERT_EQ(check_command(io::read_case("", o), out), 0);
  EXPECT_NE(out.str().find("insertion.rate = 100.0"), std::string::npos) << out.str();
}

}  // namespace
}  // namespace ibdem::app
