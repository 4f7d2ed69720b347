# Unit tests of the numerics libraries (grammar/color, grammar/geometry, grammar/numerics). The
# exact-rational oracle for the predicate tests is GMP (Debian libgmp-dev), used in tests only.
find_path(GMPXX_INCLUDE_DIR gmpxx.h REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(GMPXX_LIBRARY gmpxx REQUIRED)

mgf_unit_test(color_test color_test.cpp LIBS mgf_color)
