# Colour numerics: CIE 1931 XYZ/xy for cxy, cspec, cct and cmix, and sRGB swatches. The observer
# table is generated at build time from the committed copy of the CIE data (data/README.md).
set(MGF_CIE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data" CACHE PATH
    "Directory holding cie1931_2deg_5nm.csv")
set(cie_csv "${MGF_CIE_DATA_DIR}/cie1931_2deg_5nm.csv")
set(cie_cpp "${CMAKE_CURRENT_BINARY_DIR}/cie_1931_table.cpp")
add_custom_command(
  OUTPUT ${cie_cpp}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${cie_csv} -DOUTPUT=${cie_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_cie_table.cmake
  DEPENDS ${cie_csv} ${CMAKE_CURRENT_SOURCE_DIR}/embed_cie_table.cmake
  COMMENT "Embedding the CIE 1931 2° observer from ${cie_csv}"
  VERBATIM)

add_library(mgf_color STATIC
  color.cpp
  planck.cpp
  spectrum.cpp
  srgb.cpp
  ${cie_cpp}
)
target_include_directories(mgf_color PUBLIC ${MGF_SOURCE_ROOT})
target_link_libraries(mgf_color PUBLIC mgf_numerics PRIVATE mgf_geometry mgf_warnings)
