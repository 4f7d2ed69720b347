// sRGB swatches for editors (colour decorations, hover), from XYZ.
//
// Choices, because an MGF colour is a chromaticity without intensity whose white is equal-energy
// (REFERENCE.md §5.2):
//  * The white point is adapted from equal energy (E) to sRGB's D65 with the Bradford transform by
//    default, so MGF's default grey shows as neutral grey; without it, equal-energy white would be
//    pinkish on screen. Pass adapt_white = false for the unadapted (absolute) conversion.
//  * The matrices are derived from the sRGB primaries and D65 chromaticity (IEC 61966-2-1) in
//    double precision, not the 4-digit published matrix, so E maps to exactly equal channels.
//  * Intensity is free, so the swatch is the brightest colour of that chromaticity: linear values
//    are scaled so the largest channel is 1. A chromaticity outside the sRGB triangle has a
//    negative channel: that is `out_of_gamut`; the displayed value clips it to 0.
#pragma once

#include <cstdint>

#include "grammar/color/xyz.hpp"

namespace mgf::color {

struct Srgb {
  double linear[3] = {1, 1, 1};   // scaled so that the largest is 1; may be negative
  double encoded[3] = {1, 1, 1};  // clipped to [0, 1] and gamma-encoded
  std::uint8_t rgb8[3] = {255, 255, 255};
  bool out_of_gamut = false;  // some linear channel was below -1e-9 before clipping
  bool valid = true;          // false for XYZ that is not a colour (non-finite, no channel
                              // above 0): then the swatch is white
};

struct SrgbOptions {
  bool adapt_white = true;  // Bradford E -> D65
};

// Converts XYZ (any positive scale) to an sRGB swatch. Never fails. Counts one srgb_conversions.
Srgb to_srgb(const Xyz& xyz, SrgbOptions options = {});

}  // namespace mgf::color
