// MGF colours from their raw definitions to CIE XYZ and xy, computed on demand and memoised
// (REFERENCE.md §5; numerics.md §1b, §2 rows 1-18).
//
// How the model uses this (see README.md in this folder):
//  * Each colour *version* (every `c name =`, and every change to the current colour by cxy,
//    cspec, cct or cmix) becomes one `Color`, made from a ColorDefinition holding the values as
//    written. Making it computes nothing.
//  * A cmix operand is the Color object of the operand's version at the time of the cmix, so
//    "later changes do not affect earlier uses" holds by construction, and the reference's
//    aliasing bug is the model's diagnostic, not a behaviour here.
//  * color.result() evaluates once (thread-safe) and returns the same object ever after; hover,
//    checks and dumps all read it. Conditions for diagnostics are ColorIssue bits in the result;
//    the model maps bits to rules and severities. kColorErrors marks those that leave the colour
//    undefined (result is then default grey, flagged invalid; never NaN).
//
// Semantics chosen (and why):
//  * cxy: XYZ = (x/y, 1, (1-x-y)/y); y <= 0 is an error (the reference lets it through and its
//    translator writes NaN), y < 1e-4 a warning.
//  * cspec: spectrum.hpp (own grid, exact integral of the linear interpolants, no truncation).
//  * cct: planck.hpp (stable ratio form, 1 K to ∞; the reference's 1000 K floor is a warning).
//  * cmix: exact additive mixing in XYZ with the weights as relative luminances, the MGF
//    definition: XYZ = Σ w_i·XYZ_i/Y_i. It is exact for xy and spectral operands alike, where the
//    reference converts xy colours to spectra through basis functions and errs by up to 0.33 in xy.
//    Weights are divided by the largest |w| first, so only their ratios matter numerically.
//  * No dither and no float storage: results are bit-identical across runs and evaluation orders.
#pragma once

#include <cstdint>
#include <memory>
#include <variant>
#include <vector>

#include "grammar/color/planck.hpp"
#include "grammar/color/xyz.hpp"
#include "grammar/numerics/memo.hpp"

namespace mgf::color {

class Color;

// ---- Raw definitions (values as written in the file)
// ----------------------------------------------

struct DefaultColor {};  // the unnamed context's default: equal-energy grey, xy (1/3, 1/3)
struct ChromaticityDef {
  double x = 1.0 / 3, y = 1.0 / 3;  // cxy x y
};
struct SpectrumDef {
  double lambda_min = 380, lambda_max = 780;  // cspec λmin λmax v1 ... vN
  std::vector<double> samples;
};
struct BlackbodyDef {
  double kelvin = 6500;                  // cct T
  double c2 = kSecondRadiationConstant;  // m·K; only tests change it (CIE illuminant A)
};
struct MixTerm {
  double weight = 0;                   // relative luminance
  std::shared_ptr<const Color> color;  // the operand's version at the time of the cmix
};
struct MixDef {
  std::vector<MixTerm> terms;  // cmix w1 c1 w2 c2 ...
};
using ColorDefinition =
    std::variant<DefaultColor, ChromaticityDef, SpectrumDef, BlackbodyDef, MixDef>;

// ---- Results
// ------------------------------------------------------------------------------------------

enum ColorIssue : std::uint32_t {
  kColorNonFinite = 1u << 0,            // error: a value is inf or NaN
  kColorXyOutOfRange = 1u << 1,         // error: cxy with x < 0, y < 0 or x + y > 1 (the reference
                                        // rejects these too)
  kColorXyZeroY = 1u << 2,              // error: cxy with y = 0 (or subnormal, where x / y
                                        // overflows): no luminance, XYZ undefined
  kColorTinyY = 1u << 3,                // warning: cxy with 0 < y < 1e-4: extreme X/Y and Z/Y
  kColorOutsideLocus = 1u << 4,         // warning: chromaticity outside the spectral locus (not a
                                        // physical colour): cxy, or a mix or spectrum with
                                        // negative parts
  kColorBadTemperature = 1u << 5,       // error: cct T <= 0
  kColorBelowReferenceRange = 1u << 6,  // warning: cct below 1000 K: computed correctly here,
                                        // but the reference rejects it
  kColorAboveTypicalRange = 1u << 7,    // note: cct above 1e6 K (including ∞): the locus has
                                        // converged to its limit (0.23988, 0.23403)
  kColorSpectrumBadRange = 1u << 8,     // error: cspec with fewer than 2 values or λmin >= λmax
  kColorSpectrumAllZero = 1u << 9,      // error: every cspec value is 0
  kColorNoLuminance = 1u << 10,         // error: cspec luminance <= 0 (outside 360-830 nm, or
                                        // negative lobes dominate)
  kColorNegativeSamples = 1u << 11,     // warning: some cspec values are negative
  kColorNearBlack = 1u << 12,           // warning: cspec luminance below 1e-4 of a flat spectrum
  kColorBeyondObserver = 1u << 13,      // note: part of the cspec range is outside 360-830 nm
  kColorCoarseSpectrum = 1u << 14,      // warning: cspec spacing above 10 nm
  kColorReferenceClips = 1u << 15,      // portability: cspec range extends outside 380-780 nm
  kColorEmptyMix = 1u << 16,            // error: cmix without operands
  kColorBadOperand = 1u << 17,          // error: a cmix operand is missing or itself invalid
  kColorWeightSum = 1u << 18,           // error: cmix weights sum to <= 0 (the reference rejects)
  kColorNegativeWeight = 1u << 19,      // warning: a cmix weight is negative (subtractive light)
  kColorCancellingWeights = 1u << 20,   // warning: Σ|w| > 1e6·Σw: the mix is mostly cancellation
  kColorUndefinedMix = 1u << 21,        // error: the mixture's X+Y+Z <= 0: chromaticity undefined
  kColorMixesKinds = 1u << 22,          // note: cmix of xy and spectral operands, which reference
                                        // translators approximate through spectra (exact here)
};
inline constexpr std::uint32_t kColorErrors =
    kColorNonFinite | kColorXyOutOfRange | kColorXyZeroY | kColorBadTemperature |
    kColorSpectrumBadRange | kColorSpectrumAllZero | kColorNoLuminance | kColorEmptyMix |
    kColorBadOperand | kColorWeightSum | kColorUndefinedMix;

struct ColorResult {
  Xyz xyz;                   // Y = 1; (1, 1, 1) when invalid
  Xy xy;                     // (1/3, 1/3) when invalid
  std::uint32_t issues = 0;  // ColorIssue bits
  bool spectral = false;     // defined by a spectrum (cspec, cct, or a mix with such an operand)
  double relative_luminance = 1;  // cspec only: Y relative to a flat spectrum of the same peak

  bool valid() const { return (issues & kColorErrors) == 0; }
  friend bool operator==(const ColorResult&, const ColorResult&) = default;
};

// Evaluates a definition. Pure and deterministic; cmix operands are read through their own
// (memoised) results. Never fails: problems are issue bits. Counts one colour evaluation, plus the
// spectral samples of cct and cspec.
ColorResult evaluate(const ColorDefinition& definition);

// One colour version: its definition and its lazily evaluated, memoised result.
class Color {
 public:
  explicit Color(ColorDefinition definition) : definition_(std::move(definition)) {}
  // Releases cmix operand chains iteratively: a file with 100000 chained cmix versions must not
  // overflow the stack when the model drops its snapshot.
  ~Color();
  Color(const Color&) = delete;
  Color& operator=(const Color&) = delete;
  static std::shared_ptr<const Color> make(ColorDefinition d) {
    return std::make_shared<const Color>(std::move(d));
  }

  const ColorDefinition& definition() const { return definition_; }

  // The result, evaluated on the first call only (also for operands: chains of cmix are evaluated
  // with an explicit stack, so a long chain cannot overflow the call stack). Thread-safe.
  const ColorResult& result() const;

  // Whether result() has been computed (never computes).
  bool evaluated() const { return memo_.ready(); }

 private:
  // Mutable only so that the destructor can detach operands of colours it is the last owner of.
  mutable ColorDefinition definition_;
  numerics::Memo<ColorResult> memo_;
};

// True when the chromaticity lies inside or on the convex hull of the CIE 1931 spectral locus
// (360-830 nm) closed by the purple line: the set of physically realisable chromaticities. Exact
// orientation tests against the hull of the tabulated locus, whose points' chromaticities are
// rounded to doubles (a point within about 1e-17 of an edge may fall either way). Non-finite
// input gives false.
bool inside_spectral_locus(const Xy& c);

}  // namespace mgf::color
