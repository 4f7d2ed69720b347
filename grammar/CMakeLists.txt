# The MGF language as a library: entity table, rule catalog, syntax (and later the model and the
# numerics). Depends only on the standard library and fmt.
add_library(mgf_grammar STATIC
  entities.cpp
  model/face_check_thread.cpp
  model/face_checks.cpp
  model/file_source.cpp
  model/ies.cpp
  model/interpreter.cpp
  model/model.cpp
  model/page_warmer.cpp
  model/queries.cpp
  quoted.cpp
  rules.cpp
  syntax/argument_checks.cpp
  syntax/lexical.cpp
  syntax/line_check.cpp
  syntax/scanner.cpp
  syntax/transform_words.cpp
)
target_include_directories(mgf_grammar PUBLIC ${MGF_SOURCE_ROOT})
find_package(Threads REQUIRED)
target_link_libraries(mgf_grammar PUBLIC fmt::fmt Threads::Threads PRIVATE mgf_warnings)

# Numerics on demand (issue 4): colour, transforms, geometry. The model links them through
# mgf_grammar.
add_subdirectory(numerics)
add_subdirectory(geometry)
add_subdirectory(color)
target_link_libraries(mgf_grammar PUBLIC mgf_color mgf_geometry)

# The editor grammars are generated from the entity table (grammar/tools).
add_subdirectory(tools)
