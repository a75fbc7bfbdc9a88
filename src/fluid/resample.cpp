#include "fluid/resample.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace ibdem::fluid {

double sample_face_component(const grid::Grid& g, int c, std::span<const double> u, const Vec3& x) {
  const grid::Layout& L = g.layout();
  if (u.size() != L.size)
    throw Error("sample_face_component: the field holds " + std::to_string(u.size()) +
                " values, the grid's layout " + std::to_string(L.size));
  // Continuous face index along each axis: component c sits at origin + h (i + 1/2) - h/2 e_c.
  int i0[3];
  double w[3];
  for (int a = 0; a < 3; ++a) {
    double s = (x[a] - g.origin()[a]) / g.h() - (a == c ? 0.0 : 0.5);
    if (std::abs(s - std::round(s)) < 1e-9) s = std::round(s);  // on a stored face: copy it
    const int lo = -L.ghost, hi = L.n[a] + L.ghost - 2;         // i0 and i0 + 1 stay in the layout
    const double fl = std::floor(s);
    int i = static_cast<int>(std::clamp(fl, static_cast<double>(lo), static_cast<double>(hi)));
    i0[a] = i;
    w[a] = std::clamp(s - i, 0.0, 1.0);
  }
  double v = 0.0;
  for (int dk = 0; dk < 2; ++dk)
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di) {
        const double wt =
            (di ? w[0] : 1.0 - w[0]) * (dj ? w[1] : 1.0 - w[1]) * (dk ? w[2] : 1.0 - w[2]);
        if (wt == 0.0) continue;  // so that an exact copy reads only the face it copies
        v += wt * u[static_cast<std::size_t>(L.index(i0[0] + di, i0[1] + dj, i0[2] + dk))];
      }
  return v;
}

}  // namespace ibdem::fluid
