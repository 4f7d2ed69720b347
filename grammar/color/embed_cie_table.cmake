# Build-time generator: turns the CIE 1931 2° colour-matching-function table (CSV, 360-830 nm in
# 5 nm steps, committed in data/) into a C++ source, so the library carries the data and needs no
# file at run time. The numbers are copied as written; the compiler rounds them correctly.
#   cmake -DINPUT=cie1931_2deg_5nm.csv -DOUTPUT=cie_1931_table.cpp -P embed_cie_table.cmake
if(NOT EXISTS "${INPUT}")
  message(FATAL_ERROR "CIE table not found: ${INPUT} (set MGF_CIE_DATA_DIR)")
endif()
file(STRINGS "${INPUT}" lines)
list(POP_FRONT lines header)
if(NOT header MATCHES "^nm,xbar,ybar,zbar")
  message(FATAL_ERROR "${INPUT}: unexpected header '${header}'")
endif()
set(rows "")
set(expected 360)
set(count 0)
foreach(line IN LISTS lines)
  string(STRIP "${line}" line)
  if(line STREQUAL "")
    continue()
  endif()
  string(REPLACE "," ";" fields "${line}")
  list(LENGTH fields n)
  if(NOT n EQUAL 4)
    message(FATAL_ERROR "${INPUT}: expected 4 fields in '${line}'")
  endif()
  list(GET fields 0 nm)
  list(GET fields 1 xbar)
  list(GET fields 2 ybar)
  list(GET fields 3 zbar)
  if(NOT nm EQUAL expected)
    message(FATAL_ERROR "${INPUT}: expected ${expected} nm, found '${nm}'")
  endif()
  foreach(v IN ITEMS ${xbar} ${ybar} ${zbar})
    if(NOT v MATCHES "^[0-9]+(\\.[0-9]+)?([eE][-+]?[0-9]+)?$")
      message(FATAL_ERROR "${INPUT}: not a non-negative number: '${v}' at ${nm} nm")
    endif()
  endforeach()
  string(APPEND rows "    {${nm}, ${xbar}, ${ybar}, ${zbar}},\n")
  math(EXPR expected "${expected} + 5")
  math(EXPR count "${count} + 1")
endforeach()
if(NOT count EQUAL 95)
  message(FATAL_ERROR "${INPUT}: expected 95 rows (360-830 nm), found ${count}")
endif()
file(WRITE "${OUTPUT}.tmp"
"// Generated at build time from ${INPUT} by grammar/color/embed_cie_table.cmake. Do not edit.
#include \"grammar/color/cie_tables.hpp\"

namespace mgf::color {
namespace {
constexpr CmfSample kTable[kCmfCount] = {
${rows}};
}  // namespace

std::span<const CmfSample, kCmfCount> cie1931_2deg() { return kTable; }

}  // namespace mgf::color
")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
