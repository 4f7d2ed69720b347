mgf_unit_test(report_test report_test.cpp LIBS mgf_lint)
mgf_unit_test(options_test options_test.cpp LIBS mgf_lint)
mgf_unit_test(catalog_doc_test catalog_doc_test.cpp LIBS mgf_lint)

set(examples ${MGF_SOURCE_ROOT}/tests/examples)
foreach(format gcc text)
  add_test(NAME golden.examples.${format}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden_test.sh $<TARGET_FILE:mgflint> ${examples} ${format})
  set_tests_properties(golden.examples.${format} PROPERTIES LABELS golden TIMEOUT 60)
endforeach()
add_test(NAME golden.cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:mgflint> ${examples})
set_tests_properties(golden.cli PROPERTIES LABELS golden TIMEOUT 60)
add_test(NAME golden.dump_model COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dump_test.sh $<TARGET_FILE:mgflint> ${examples})
set_tests_properties(golden.dump_model PROPERTIES LABELS golden TIMEOUT 60)
