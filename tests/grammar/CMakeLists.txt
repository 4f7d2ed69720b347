mgf_unit_test(lexical_test lexical_test.cpp)
mgf_unit_test(utf8_test utf8_test.cpp)
mgf_unit_test(scanner_test scanner_test.cpp)
mgf_unit_test(entities_test entities_test.cpp)
mgf_unit_test(line_check_test line_check_test.cpp)
mgf_unit_test(transform_words_test transform_words_test.cpp)
mgf_unit_test(reference_examples_test reference_examples_test.cpp)
mgf_unit_test(rules_test rules_test.cpp)

# The committed editor grammars must be exactly what the entity table generates.
add_test(NAME grammar.generated_files_current
         COMMAND gen_grammars --check ${MGF_SOURCE_ROOT})
set_tests_properties(grammar.generated_files_current PROPERTIES LABELS unit TIMEOUT 60)

# The generated Vim syntax file in a real Vim (installed by .ci/setup --e2e).
add_test(NAME grammar.vim_syntax
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/vim_syntax_test.sh ${MGF_SOURCE_ROOT})
set_tests_properties(grammar.vim_syntax PROPERTIES LABELS e2e SKIP_RETURN_CODE 77 TIMEOUT 60)
