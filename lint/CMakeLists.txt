# Linting on top of the grammar library: reading files, rendering findings, the catalog's
# documentation, and the mgflint command line.
add_library(mgf_lint STATIC
  catalog_doc.cpp
  cli/options.cpp
  disk_file_source.cpp
  model_dump.cpp
  report.cpp
  source_file.cpp
)
target_include_directories(mgf_lint PUBLIC ${MGF_SOURCE_ROOT})
target_link_libraries(mgf_lint PUBLIC mgf_grammar fmt::fmt PRIVATE nlohmann_json::nlohmann_json mgf_warnings)
target_compile_definitions(mgf_lint PUBLIC MGF_VERSION="${PROJECT_VERSION}")

add_executable(mgflint cli/main.cpp)
target_link_libraries(mgflint PRIVATE mgf_lint mgf_warnings)
install(TARGETS mgflint RUNTIME DESTINATION bin)
