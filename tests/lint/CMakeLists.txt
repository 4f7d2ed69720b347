mgf_unit_test(report_test report_test.cpp LIBS mgf_lint)
mgf_unit_test(options_test options_test.cpp LIBS mgf_lint)
mgf_unit_test(catalog_doc_test catalog_doc_test.cpp LIBS mgf_lint)
find_package(nlohmann_json 3.11 REQUIRED)
mgf_unit_test(lint_library_test config_test.cpp fix_test.cpp glob_test.cpp
              machine_report_test.cpp rule_selector_test.cpp run_test.cpp suppressions_test.cpp
              source_file_test.cpp text_rules_test.cpp LIBS mgf_lint nlohmann_json::nlohmann_json)

set(examples ${MGF_SOURCE_ROOT}/tests/examples)
foreach(format gcc text json sarif github diff statistics)
  add_test(NAME golden.examples.${format}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden_test.sh $<TARGET_FILE:mgflint> ${examples} ${format})
  set_tests_properties(golden.examples.${format} PROPERTIES LABELS golden TIMEOUT 60)
endforeach()
add_test(NAME golden.cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:mgflint> ${examples})
set_tests_properties(golden.cli PROPERTIES LABELS golden TIMEOUT 60)
add_test(NAME golden.dump_model COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dump_test.sh $<TARGET_FILE:mgflint> ${examples})
set_tests_properties(golden.dump_model PROPERTIES LABELS golden TIMEOUT 60)
add_test(NAME golden.cli_features
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_features_test.sh $<TARGET_FILE:mgflint> ${examples})
set_tests_properties(golden.cli_features PROPERTIES LABELS golden TIMEOUT 120)

# SARIF against the official 2.1.0 schema, JSON against ours (needs node and tests/lint/schema's
# locked npm packages, which .ci/setup installs).
add_test(NAME schema.reports
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/schema_test.sh $<TARGET_FILE:mgflint> ${examples} ${MGF_CORPUS_DIR})
set_tests_properties(schema.reports PROPERTIES LABELS golden TIMEOUT 120)

# .pre-commit-hooks.yaml with the real pre-commit against temporary git repositories.
add_test(NAME golden.pre_commit
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pre_commit_test.sh $<TARGET_FILE:mgflint> ${MGF_SOURCE_ROOT})
set_tests_properties(golden.pre_commit PROPERTIES LABELS golden TIMEOUT 180)

# lint/ci: the problem matcher against real gcc output, the example workflow's command lines.
add_test(NAME golden.ci_recipes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ci_recipes_test.sh $<TARGET_FILE:mgflint> ${MGF_SOURCE_ROOT})
set_tests_properties(golden.ci_recipes PROPERTIES LABELS golden TIMEOUT 60)
