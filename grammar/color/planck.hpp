// Black-body chromaticity (`cct`) with a Planck formulation that is finite and accurate from 1 K
// to infinity (numerics.md §1b).
//
// Only the shape of the spectrum matters for chromaticity, so each sample is computed relative to
// the sample at the longest wavelength λr of the grid:
//   B(λ)/B(λr) = (λr/λ)^5 · g,  x = c2/(λT), xr = c2/(λr·T)
//   g = expm1(xr)/expm1(x)                          for x <= 1
//   g = exp(xr - x) · (1 - e^-xr)/(1 - e^-x)        for x > 1   (xr - x computed as
//                                                    (c2/T)(1/λr - 1/λ), never inf - inf)
//   g = λ/λr                                        for T = ∞ (the Rayleigh-Jeans limit)
// The textbook 1/(exp(x) - 1) loses every digit once x < 1e-16 (T above ~1e21 K at 380 nm), which
// is why the reference returns grey there, and gives 0/0 below ~20 K; this form does neither.
//
// The integration grid is the observer's own: the 95 tabulated wavelengths 360-830 nm, summed with
// equal weights. tests/bench/ACCURACY.md shows why: it lies within 7.5e-7 of the CVRL 1 nm truth
// (the resolution of that truth) at about 2.3 µs per conversion, and only a lookup table is faster
// at that accuracy, which is not worth its build cost when conversions are lazy and memoised.
#pragma once

#include "grammar/color/xyz.hpp"

namespace mgf::color {

// The second radiation constant as MGF's reference uses it (m·K). CIE illuminant A is defined
// with the older 1.435e-2.
inline constexpr double kSecondRadiationConstant = 1.4388e-2;

// Relative spectral radiance B(λ)/B(λr) of a black body at `kelvin` (> 0, +inf allowed), with
// wavelengths in nm and c2 in m·K. Finite and non-negative for every valid input; 0 for an
// invalid one (kelvin <= 0 or NaN, non-positive wavelengths).
double planck_relative(double lambda_nm, double reference_nm, double kelvin,
                       double c2 = kSecondRadiationConstant);

// XYZ (normalised to Y = 1) of a black body, integrated over the observer grid. Contract:
// kelvin > 0 (inf allowed), c2 > 0 and finite; otherwise (1, 1, 1) and `ok` false. Counts one set
// of 95 spectral samples; the colour evaluation counter belongs to the caller (colour.hpp).
Xyz blackbody_xyz(double kelvin, double c2 = kSecondRadiationConstant, bool* ok = nullptr);

}  // namespace mgf::color
