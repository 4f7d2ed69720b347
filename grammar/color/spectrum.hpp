// Spectrum -> CIE XYZ for `cspec`: the spectrum is integrated on its own sample grid, never
// resampled (numerics.md §1b: the reference's 10 nm box resampling errs by up to 3e-3 in xy for a
// smooth 1 nm spectrum and reads an uninitialised bin).
//
// Interpolation, as documented for users (CIE 167:2005 recommends Sprague's method for
// interpolating uniformly spaced spectral and colorimetric data):
//  * The spectrum is Sprague's quintic interpolation through its samples on [λmin, λmax] when there
//    are at least 6 samples, the straight line through them when there are 2 to 5, and zero outside
//    the range. Linear interpolation of a smooth spectrum given at 5 nm already errs by ~1e-3 in xy
//    (the interpolant is biased by h²s''/12 everywhere), Sprague by less than 1e-5 (ACCURACY.md).
//  * The observer between its 5 nm table points is Sprague's interpolation too, with the CIE's
//    boundary extension at 360 and 830 nm, and zero outside 360-830 nm. (The CIE's 1 nm tables
//    were themselves obtained by interpolation; linear interpolation would put kinks every 5 nm
//    that shift a narrow line by up to 1e-3 in xy.)
//  * XYZ is the exact integral of the product: between consecutive breakpoints of the two grids the
//    integrand is a polynomial of degree 10, which 6-point Gauss-Legendre integrates exactly.
// Nothing is truncated: parts of the spectrum outside 360-830 nm contribute nothing because the
// observer is zero there, and that is reported (kSpectrumBeyondObserver), not hidden. Samples are
// divided by the largest |sample| first, so 1e300 is as good as 1.
#pragma once

#include <cstdint>
#include <span>

#include "grammar/color/xyz.hpp"

namespace mgf::color {

enum SpectrumIssue : std::uint32_t {
  kSpectrumBadRange = 1u << 0,     // error: fewer than 2 samples, λmin >= λmax, or non-finite λ
  kSpectrumNonFinite = 1u << 1,    // error: a sample is inf or NaN
  kSpectrumAllZero = 1u << 2,      // error: every sample is 0
  kSpectrumNoLuminance = 1u << 3,  // error: Y <= 0 (no overlap with the observer, or negative)
  kSpectrumNegative = 1u << 4,     // warning: some samples are negative
  kSpectrumNearBlack = 1u << 5,    // warning: luminance below 1e-4 of a flat spectrum of the
                                   // same peak: the eye barely sees it, so its xy is fragile
  kSpectrumBeyondObserver = 1u << 6,  // note: part of the range lies outside 360-830 nm and
                                      // contributes nothing
  kSpectrumCoarse = 1u << 7,          // warning: sample spacing above 10 nm: the spectrum's own
                                      // under-sampling dominates the error
  kSpectrumReferenceClips = 1u << 8,  // portability: the range extends outside 380-780 nm, which
                                      // the reference clips in whole steps
};

struct SpectrumXyz {
  Xyz xyz;                        // unnormalised integral (samples scaled to max |s| = 1), nm units
  double relative_luminance = 0;  // Y / (∫ȳ dλ over 360-830 nm): 1 for a flat spectrum
  std::uint32_t issues = 0;       // SpectrumIssue bits
};

// Integrates a spectrum given at n >= 2 equally spaced wavelengths from lambda_min to lambda_max
// (nm). Never fails: problems are issue bits (xyz is zero when an error bit is set). Counts
// work_counters().spectral_samples += n.
SpectrumXyz integrate_spectrum(double lambda_min, double lambda_max,
                               std::span<const double> samples);

// The observer (x̄, ȳ, z̄) at a wavelength in nm, as interpolated above: the table values at the
// table wavelengths, zero outside 360-830 nm. Never fails (NaN gives zero).
Xyz observer_at(double lambda_nm);

// ∫ȳ dλ over 360-830 nm (nm units) of the interpolated observer: the luminance of a flat
// spectrum of value 1.
double flat_spectrum_luminance();

}  // namespace mgf::color
