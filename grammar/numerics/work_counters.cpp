#include "grammar/numerics/work_counters.hpp"

namespace mgf::numerics {

WorkCounters& work_counters() {
  thread_local WorkCounters counters;
  return counters;
}

void reset_work_counters() {
  work_counters() = WorkCounters{};
}

WorkCounters operator-(const WorkCounters& a, const WorkCounters& b) {
  WorkCounters d;
  d.color_evaluations = a.color_evaluations - b.color_evaluations;
  d.spectral_samples = a.spectral_samples - b.spectral_samples;
  d.srgb_conversions = a.srgb_conversions - b.srgb_conversions;
  d.transform_builds = a.transform_builds - b.transform_builds;
  d.matrix_products = a.matrix_products - b.matrix_products;
  d.face_analyses = a.face_analyses - b.face_analyses;
  d.faces_cleared = a.faces_cleared - b.faces_cleared;
  d.predicate_calls = a.predicate_calls - b.predicate_calls;
  d.exact_fallbacks = a.exact_fallbacks - b.exact_fallbacks;
  d.full_exact_evaluations = a.full_exact_evaluations - b.full_exact_evaluations;
  d.bigint_fallbacks = a.bigint_fallbacks - b.bigint_fallbacks;
  d.tessellations = a.tessellations - b.tessellations;
  d.faces_tessellated = a.faces_tessellated - b.faces_tessellated;
  d.hole_splices = a.hole_splices - b.hole_splices;
  return d;
}

}  // namespace mgf::numerics
