#include "grammar/color/srgb.hpp"

#include <algorithm>
#include <cmath>

#include "grammar/numerics/work_counters.hpp"

namespace mgf::color {
namespace {

using M3 = double[3][3];

void multiply(const M3 a, const M3 b, M3 out) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
}

void invert(const M3 m, M3 out) {
  const double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
  const double c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
  const double c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
  const double det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
  out[0][0] = c00 / det;
  out[1][0] = c01 / det;
  out[2][0] = c02 / det;
  out[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
  out[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
  out[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
  out[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
  out[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
  out[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
}

void apply(const M3 m, const double v[3], double out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
}

struct Matrices {
  double xyz_to_rgb[3][3];    // D65-relative XYZ -> linear sRGB
  double e_xyz_to_rgb[3][3];  // E-relative XYZ -> Bradford to D65 -> linear sRGB
};

const Matrices& matrices() {
  static const Matrices m = [] {
    Matrices r;
    // Columns: XYZ of the primaries at Y = 1, scaled so that R + G + B = D65 (Y = 1).
    const double prim[3][2] = {{0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}};
    const double wx = 0.3127, wy = 0.3290;
    double p[3][3];
    for (int c = 0; c < 3; ++c) {
      p[0][c] = prim[c][0] / prim[c][1];
      p[1][c] = 1;
      p[2][c] = (1 - prim[c][0] - prim[c][1]) / prim[c][1];
    }
    const double white[3] = {wx / wy, 1, (1 - wx - wy) / wy};
    double pinv[3][3], s[3];
    invert(p, pinv);
    apply(pinv, white, s);
    double rgb_to_xyz[3][3];
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c) rgb_to_xyz[i][c] = p[i][c] * s[c];
    invert(rgb_to_xyz, r.xyz_to_rgb);
    // Bradford cone response matrix (Lam 1985), von Kries scaling from E (1,1,1) to D65.
    const double b[3][3] = {
        {0.8951, 0.2664, -0.1614}, {-0.7502, 1.7135, 0.0367}, {0.0389, -0.0685, 1.0296}};
    double binv[3][3];
    invert(b, binv);
    const double e[3] = {1, 1, 1};
    double ce[3], cd[3];
    apply(b, e, ce);
    apply(b, white, cd);
    double diag_b[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) diag_b[i][j] = (cd[i] / ce[i]) * b[i][j];
    double adapt[3][3];
    multiply(binv, diag_b, adapt);
    multiply(r.xyz_to_rgb, adapt, r.e_xyz_to_rgb);
    return r;
  }();
  return m;
}

double encode(double l) {
  return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055;
}

}  // namespace

Srgb to_srgb(const Xyz& xyz, SrgbOptions options) {
  ++numerics::work_counters().srgb_conversions;
  Srgb r;
  const double v[3] = {xyz.x, xyz.y, xyz.z};
  double lin[3];
  apply(options.adapt_white ? matrices().e_xyz_to_rgb : matrices().xyz_to_rgb, v, lin);
  const double top = std::max({lin[0], lin[1], lin[2]});
  if (!std::isfinite(lin[0] + lin[1] + lin[2]) || !(top > 0)) {
    r.valid = false;
    return r;
  }
  for (int i = 0; i < 3; ++i) {
    r.linear[i] = lin[i] / top;
    if (r.linear[i] < -1e-9) r.out_of_gamut = true;
    r.encoded[i] = encode(std::clamp(r.linear[i], 0.0, 1.0));
    r.rgb8[i] = static_cast<std::uint8_t>(std::lround(r.encoded[i] * 255));
  }
  return r;
}

}  // namespace mgf::color
