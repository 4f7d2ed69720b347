# Shared base of the numerics libraries: work counters, the memo used for lazy evaluation, and
# the error-free transformations (error_free.hpp, header-only) that exact and compensated sums use.
add_library(mgf_numerics STATIC work_counters.cpp)
target_include_directories(mgf_numerics PUBLIC ${MGF_SOURCE_ROOT})
target_link_libraries(mgf_numerics PRIVATE mgf_warnings)
