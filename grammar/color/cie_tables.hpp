// The CIE 1931 2° standard observer, 360-830 nm in 5 nm steps (CIE tabulation as distributed by
// CVRL). The table is not committed: CMake generates its source at build time from
// ../shared/data/cie1931_2deg_5nm.csv (embed_cie_table.cmake), and the build fails with a clear
// message if the file is missing or malformed.
//
// Between the tabulated wavelengths the observer is taken as linear (the documented interpolation
// of colour.hpp); outside 360-830 nm it is zero.
#pragma once

#include <span>

namespace mgf::color {

struct CmfSample {
  double wavelength;  // nm
  double x, y, z;     // x̄, ȳ, z̄
};

inline constexpr int kCmfCount = 95;
inline constexpr double kCmfFirst = 360;  // nm
inline constexpr double kCmfLast = 830;   // nm
inline constexpr double kCmfStep = 5;     // nm

// The 95 rows in wavelength order. Never fails.
std::span<const CmfSample, kCmfCount> cie1931_2deg();

}  // namespace mgf::color
