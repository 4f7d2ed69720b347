# Linting on top of the grammar library: configuration, suppressions, text rules, the engine that
# combines them with the model, parallel runs, fixes, output formats, the catalog's documentation,
# and the mgflint command line.
add_library(mgf_lint STATIC
  catalog_doc.cpp
  cli/options.cpp
  config.cpp
  disk_file_source.cpp
  engine.cpp
  fix.cpp
  glob.cpp
  inputs.cpp
  machine_report.cpp
  model_dump.cpp
  report.cpp
  rule_selector.cpp
  run.cpp
  source_file.cpp
  suppressions.cpp
  text_rules.cpp
)
target_include_directories(mgf_lint PUBLIC ${MGF_SOURCE_ROOT})
find_package(Threads REQUIRED)
target_link_libraries(mgf_lint PUBLIC mgf_grammar fmt::fmt Threads::Threads PRIVATE nlohmann_json::nlohmann_json mgf_warnings)
target_compile_definitions(mgf_lint PUBLIC MGF_VERSION="${PROJECT_VERSION}")

add_executable(mgflint cli/main.cpp)
target_link_libraries(mgflint PRIVATE mgf_lint mgf_warnings)
install(TARGETS mgflint RUNTIME DESTINATION bin)
