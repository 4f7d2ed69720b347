# gen_grammars: writes the editor grammars (TextMate `source.mgf`, Vim syntax + ftdetect) and the
# VS Code language configuration from the entity table, or checks that the committed copies are
# current (the unit test grammar.generated_files_current does). `cmake --build --preset release
# --target regenerate-grammars` rewrites the committed files.
add_executable(gen_grammars gen_grammars.cpp)
target_link_libraries(gen_grammars PRIVATE mgf_grammar nlohmann_json::nlohmann_json mgf_warnings)

add_custom_target(regenerate-grammars
  COMMAND gen_grammars --write ${MGF_SOURCE_ROOT}
  COMMENT "Regenerating the editor grammars from grammar/entities.cpp"
  VERBATIM)
