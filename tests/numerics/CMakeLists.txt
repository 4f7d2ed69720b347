# Unit tests of the numerics libraries (grammar/color, grammar/geometry, grammar/numerics). The
# exact-rational oracle for the predicate tests is GMP (Debian libgmp-dev), used in tests only.
find_path(GMPXX_INCLUDE_DIR gmpxx.h REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(GMPXX_LIBRARY gmpxx REQUIRED)

mgf_unit_test(color_test color_test.cpp LIBS mgf_color)
mgf_unit_test(predicates_test predicates_test.cpp LIBS mgf_geometry ${GMPXX_LIBRARY} ${GMP_LIBRARY})
target_include_directories(predicates_test PRIVATE ${GMPXX_INCLUDE_DIR})
mgf_unit_test(transform_test transform_test.cpp LIBS mgf_geometry)  # mgf_grammar via test support
mgf_unit_test(face_test face_test.cpp LIBS mgf_geometry)
mgf_unit_test(tessellation_test tessellation_test.cpp LIBS mgf_geometry)
mgf_unit_test(holes_test holes_test.cpp LIBS mgf_geometry)
mgf_unit_test(work_counters_test work_counters_test.cpp LIBS mgf_color mgf_geometry)
mgf_unit_test(no_nan_test no_nan_test.cpp LIBS mgf_color mgf_geometry)

# The committed CIE tables (the observer in grammar/color/data, D65 for the tests in data/) must be
# the project's shared reference data, wherever that is present.
foreach(table grammar/color/data/cie1931_2deg_5nm tests/numerics/data/cie_d65_5nm)
  get_filename_component(name ${table} NAME)
  if(EXISTS ${MGF_SHARED_DIR}/data/${name}.csv)
    add_test(NAME data.${name}_matches_shared
             COMMAND ${CMAKE_COMMAND} -E compare_files ${MGF_SOURCE_ROOT}/${table}.csv
                     ${MGF_SHARED_DIR}/data/${name}.csv)
    set_tests_properties(data.${name}_matches_shared PROPERTIES LABELS unit)
  endif()
endforeach()
