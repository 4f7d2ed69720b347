// CIE XYZ tristimulus values and xy chromaticity: the two value types every colour function here
// returns. Colours in MGF carry no intensity (REFERENCE.md §5.2), so the library normalises XYZ to
// Y = 1 wherever a colour is the result.
#pragma once

namespace mgf::color {

struct Xyz {
  double x = 1, y = 1, z = 1;  // X, Y, Z; the default is equal-energy white (MGF's default grey)
  friend bool operator==(const Xyz&, const Xyz&) = default;
};

struct Xy {
  double x = 1.0 / 3, y = 1.0 / 3;
  friend bool operator==(const Xy&, const Xy&) = default;
};

// Chromaticity of XYZ. Contract: X+Y+Z must be positive and finite; otherwise the result is the
// equal-energy point (1/3, 1/3) and `ok` (when given) is set to false. Never divides by zero.
Xy chromaticity(const Xyz& v, bool* ok = nullptr);

// XYZ with Y = 1 for a chromaticity. Contract: y > 0 and finite x, y; otherwise (1, 1, 1) and
// `ok` false. No guard against tiny y beyond that: callers flag y < 1e-4 (colour.hpp does).
Xyz xyz_from_chromaticity(const Xy& c, bool* ok = nullptr);

// CIE 1960 UCS (u, v) of a chromaticity, for comparisons with Planckian-locus tables.
struct Uv {
  double u, v;
};
Uv uv_1960(const Xy& c);

}  // namespace mgf::color
