# Geometry numerics: vectors, exact predicates, polygon checks, transforms, primitives and their
# tessellation, fh hole splicing. Depends on the standard library and mgf_numerics only (the
# transform option enum comes from grammar/entities.hpp, a header).
add_library(mgf_geometry STATIC
  face.cpp
  holes.cpp
  predicates.cpp
  primitives.cpp
  transform.cpp
  vec.cpp
)
target_include_directories(mgf_geometry PUBLIC ${MGF_SOURCE_ROOT})
target_link_libraries(mgf_geometry PUBLIC mgf_numerics PRIVATE mgf_warnings)
