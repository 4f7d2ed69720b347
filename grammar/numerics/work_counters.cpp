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

// Every counter with its name, so that the arithmetic below and the tools' listings cannot miss
// one (checked by the size).
constexpr WorkCounterField kFields[] = {
    {"color_evaluations", &WorkCounters::color_evaluations},
    {"spectral_samples", &WorkCounters::spectral_samples},
    {"srgb_conversions", &WorkCounters::srgb_conversions},
    {"transform_builds", &WorkCounters::transform_builds},
    {"matrix_products", &WorkCounters::matrix_products},
    {"face_analyses", &WorkCounters::face_analyses},
    {"faces_cleared", &WorkCounters::faces_cleared},
    {"predicate_calls", &WorkCounters::predicate_calls},
    {"exact_fallbacks", &WorkCounters::exact_fallbacks},
    {"full_exact_evaluations", &WorkCounters::full_exact_evaluations},
    {"bigint_fallbacks", &WorkCounters::bigint_fallbacks},
    {"tessellations", &WorkCounters::tessellations},
    {"faces_tessellated", &WorkCounters::faces_tessellated},
    {"hole_splices", &WorkCounters::hole_splices},
};
static_assert(sizeof(WorkCounters) == std::size(kFields) * sizeof(std::uint64_t));

}  // namespace

std::span<const WorkCounterField> work_counter_fields() {
  return kFields;
}

WorkCounters operator-(const WorkCounters& a, const WorkCounters& b) {
  WorkCounters d;
  for (auto field : kFields) d.*field.member = a.*field.member - b.*field.member;
  return d;
}

WorkCounters& operator+=(WorkCounters& into, const WorkCounters& more) {
  for (auto field : kFields) into.*field.member += more.*field.member;
  return into;
}

}  // namespace mgf::numerics
