#include "grammar/numerics/work_counters.hpp"

#include <iterator>

namespace mgf::numerics {

WorkCounters& work_counters() {
  thread_local WorkCounters counters;
  return counters;
}

void reset_work_counters() {
  work_counters() = WorkCounters{};
}

namespace {

// Every counter, so that the arithmetic below cannot miss one (checked by the size).
constexpr std::uint64_t WorkCounters::*kFields[] = {
    &WorkCounters::color_evaluations, &WorkCounters::spectral_samples,
    &WorkCounters::srgb_conversions,  &WorkCounters::transform_builds,
    &WorkCounters::matrix_products,   &WorkCounters::face_analyses,
    &WorkCounters::faces_cleared,     &WorkCounters::predicate_calls,
    &WorkCounters::exact_fallbacks,   &WorkCounters::full_exact_evaluations,
    &WorkCounters::bigint_fallbacks,  &WorkCounters::tessellations,
    &WorkCounters::faces_tessellated, &WorkCounters::hole_splices,
};
static_assert(sizeof(WorkCounters) == std::size(kFields) * sizeof(std::uint64_t));

}  // namespace

WorkCounters operator-(const WorkCounters& a, const WorkCounters& b) {
  WorkCounters d;
  for (auto field : kFields) d.*field = a.*field - b.*field;
  return d;
}

WorkCounters& operator+=(WorkCounters& into, const WorkCounters& more) {
  for (auto field : kFields) into.*field += more.*field;
  return into;
}

}  // namespace mgf::numerics
