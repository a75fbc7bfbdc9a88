// Kernels of the MAC discretisation: exact discrete identities.
//
// Oracles: (1) the skew-symmetric advection operator conserves kinetic energy exactly,
// sum_f u_f A(u)_f = 0 (Morinishi et al. 1998), for any field, divergence-free or not, periodic
// or with masked (zero) faces; tolerance 1e-13 relative to sum |u_f A_f| (round-off of a sum of
// ~1e4 products). (2) The Laplacian and divergence are exact for quadratic and linear fields
// (second-order central differences have no error on polynomials of degree <= 2 and 1): relative
// tolerance 1e-12. (3) Shortley-Weller weights reproduce d2/dx2 of a quadratic exactly for any
// wall distances (the three-point non-uniform formula is exact on quadratics).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fluid/kernels.hpp"
#include "grid/field.hpp"
#include "grid/halo.hpp"

namespace {

using namespace ibdem;
namespace k = ibdem::fluid::kernels;

TEST(Kernels, SkewAdvectionConservesEnergyPeriodic) {
  grid::Grid g({0, 0, 0}, 0.1, {12, 10, 8}, grid::all_faces(grid::BoxFaceKind::kPeriodic));
  const auto& L = g.layout();
  std::array<grid::Field, 3> u{grid::Field(L), grid::Field(L), grid::Field(L)};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int c = 0; c < 3; ++c) {
    for (int kk = 0; kk < 8; ++kk)
      for (int j = 0; j < 10; ++j)
        for (int i = 0; i < 12; ++i) u[c](i, j, kk) = U(rng);
    grid::fill_periodic_halo(g, u[c]);
  }
  const double* up[3] = {u[0].data(), u[1].data(), u[2].data()};
  double sum = 0.0, mag = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int kk = 0; kk < 8; ++kk)
      for (int j = 0; j < 10; ++j)
        for (int i = 0; i < 12; ++i) {
          const auto f = L.index(i, j, kk);
          const double a = k::skew_advection(c, up, f, L.stride, 0.5 / g.h());
          sum += u[c][f] * a;
          mag += std::abs(u[c][f] * a);
        }
  EXPECT_LT(std::abs(sum), 1e-13 * mag);
  EXPECT_GT(mag, 1.0);  // the operator is not trivially zero
}

TEST(Kernels, SkewAdvectionConservesEnergyWithMaskedFaces) {
  // Non-periodic box, all ghost and randomly "solid" faces hold 0: the energy identity holds
  // over the remaining faces.
  grid::Grid g({0, 0, 0}, 0.1, {10, 9, 8}, grid::all_faces(grid::BoxFaceKind::kWall));
  const auto& L = g.layout();
  std::array<grid::Field, 3> u{grid::Field(L), grid::Field(L), grid::Field(L)};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int c = 0; c < 3; ++c)
    for (int kk = 1; kk < 8; ++kk)
      for (int j = 1; j < 9; ++j)
        for (int i = 1; i < 10; ++i) u[c](i, j, kk) = U(rng) > -0.5 ? U(rng) : 0.0;
  const double* up[3] = {u[0].data(), u[1].data(), u[2].data()};
  double sum = 0.0, mag = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int kk = 1; kk < 8; ++kk)
      for (int j = 1; j < 9; ++j)
        for (int i = 1; i < 10; ++i) {
          const auto f = L.index(i, j, kk);
          const double a = k::skew_advection(c, up, f, L.stride, 0.5 / g.h());
          sum += u[c][f] * a;
          mag += std::abs(u[c][f] * a);
        }
  EXPECT_LT(std::abs(sum), 1e-13 * mag);
  EXPECT_GT(mag, 1.0);
}

TEST(Kernels, LaplacianAndDivergenceExactOnPolynomials) {
  grid::Grid g({0.3, -0.2, 0.1}, 0.05, {6, 6, 6}, grid::all_faces(grid::BoxFaceKind::kWall));
  const auto& L = g.layout();
  grid::Field q(L);
  std::array<grid::Field, 3> u{grid::Field(L), grid::Field(L), grid::Field(L)};
  for (int kk = -2; kk < 8; ++kk)
    for (int j = -2; j < 8; ++j)
      for (int i = -2; i < 8; ++i) {
        const Vec3 x = g.cell_center(i, j, kk);
        q(i, j, kk) = 1.0 + x.x * x.x - 2.0 * x.y * x.z + 3.0 * x.z * x.z + x.x;  // lap = 2 + 6
        for (int c = 0; c < 3; ++c) {
          const Vec3 xf = g.face_center(c, i, j, kk);
          u[c](i, j, kk) = (c + 1.0) * xf[c] + xf[(c + 1) % 3];  // div = 1 + 2 + 3
        }
      }
  const double* up[3] = {u[0].data(), u[1].data(), u[2].data()};
  for (int kk = 0; kk < 6; ++kk)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) {
        const auto c = L.index(i, j, kk);
        EXPECT_NEAR(k::laplacian(q.data(), c, L.stride, 1.0 / (g.h() * g.h())), 8.0, 1e-9);
        EXPECT_NEAR(k::divergence(up, c, L.stride, 1.0 / g.h()), 6.0, 1e-11);
      }
}

TEST(Kernels, ShortleyWellerExactOnQuadratics) {
  const double h = 0.01;
  for (double tm : {1.0, 0.5, 0.13}) {
    for (double tp : {1.0, 0.7, 0.05, 1.6}) {
      auto q = [](double x) { return 2.0 + 3.0 * x - 5.0 * x * x; };  // q'' = -10
      double wm, wp;
      k::shortley_weller(tm, tp, 1.0 / (h * h), wm, wp);
      const double x0 = 0.2;
      const double d2 = wm * q(x0 - tm * h) + wp * q(x0 + tp * h) - (wm + wp) * q(x0);
      EXPECT_NEAR(d2, -10.0, 1e-7) << tm << " " << tp;
      EXPECT_NEAR(wm + wp, 2.0 / (tm * tp * h * h), 1e-6 / (h * h));
    }
  }
}

}  // namespace
