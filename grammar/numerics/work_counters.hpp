// Work counters for the numerics layer (colour, transforms, geometry, tessellation).
//
// The architecture promises that derived values are computed only when something asks for them
// (ARCHITECTURE.md, invariant 7). Timing cannot prove that on a shared machine; counting can. Every
// conversion, matrix build, product and tessellation in grammar/color and grammar/geometry
// increments one of these counters, and tests assert exact counts ("asking twice converts once",
// "a faces-only file does no colour work").
//
// The counters are per thread (thread_local): no atomics on the hot path, no interference between
// files analysed on different threads, and a test that runs on one thread sees exactly its own
// work. A result memoised on one thread and read on another is counted where it was computed.
#pragma once

#include <cstdint>
#include <span>

namespace mgf::numerics {

struct WorkCounters {
  // Colour (grammar/color).
  std::uint64_t color_evaluations = 0;  // colour definitions turned into XYZ (one per evaluate())
  std::uint64_t spectral_samples = 0;   // spectral samples weighted by the observer (cct, cspec)
  std::uint64_t srgb_conversions = 0;   // XYZ -> sRGB swatches
  // Transforms (grammar/geometry/transform.hpp).
  std::uint64_t transform_builds = 0;  // matrices built from transform words (one per instance)
  std::uint64_t matrix_products = 0;   // products of two transforms (composition, powering)
  // Geometry (grammar/geometry).
  std::uint64_t face_analyses = 0;    // Newell normal + planarity + degeneracy of one polygon
  std::uint64_t faces_cleared = 0;    // faces a cheap bounded-error filter proved fine instead
  std::uint64_t predicate_calls = 0;  // orient2d / orient3d evaluations
  std::uint64_t exact_fallbacks = 0;  // of those, how many the double filter could not decide
  std::uint64_t full_exact_evaluations = 0;  // ... nor the adaptive stages (full expansions)
  std::uint64_t bigint_fallbacks = 0;        // ... and needed the big-integer path
  std::uint64_t tessellations = 0;           // primitives tessellated
  std::uint64_t faces_tessellated = 0;       // faces emitted by tessellation
  std::uint64_t hole_splices = 0;            // fh contours spliced into one polygon

  friend bool operator==(const WorkCounters&, const WorkCounters&) = default;
};

// A counter's name (as the member is spelled) and the member: for listings of every counter.
struct WorkCounterField {
  const char* name;
  std::uint64_t WorkCounters::*member;
};
// Every counter, in declaration order. The span is static.
std::span<const WorkCounterField> work_counter_fields();

// This thread's counters. Never fails.
WorkCounters& work_counters();

// Sets this thread's counters to zero.
void reset_work_counters();

// Field-wise difference `after - before` (for measuring one operation).
WorkCounters operator-(const WorkCounters& after, const WorkCounters& before);
// Field-wise sum (a helper thread's work added to the thread it worked for).
WorkCounters& operator+=(WorkCounters& into, const WorkCounters& more);

// Measures the work done on this thread during the lifetime of the scope:
//   numerics::WorkScope scope;  ...;  EXPECT_EQ(scope.delta().color_evaluations, 1u);
class WorkScope {
 public:
  WorkScope() : start_(work_counters()) {}
  WorkCounters delta() const { return work_counters() - start_; }

 private:
  WorkCounters start_;
};

}  // namespace mgf::numerics
