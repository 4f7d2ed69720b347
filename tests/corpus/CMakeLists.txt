find_package(nlohmann_json 3.11 REQUIRED)
mgf_unit_test(corpus_test corpus_test.cpp LIBS nlohmann_json::nlohmann_json LABEL corpus)

# The whole corpus through the mgflint executable (see the script for what it checks).
add_test(NAME corpus.mgflint
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_mgflint.sh $<TARGET_FILE:mgflint> ${MGF_CORPUS_DIR})
set_tests_properties(corpus.mgflint PROPERTIES LABELS corpus TIMEOUT 120 SKIP_RETURN_CODE 77)

# The context model on the corpus; the replay comparison reads landscape.mgf's 189 million
# expanded lines without summaries, hence the longer timeout.
add_executable(corpus_model_test corpus_model_test.cpp)
target_link_libraries(corpus_model_test PRIVATE mgf_test_support mgf_lint nlohmann_json::nlohmann_json
                      GTest::gtest_main mgf_warnings)
gtest_discover_tests(corpus_model_test PROPERTIES LABELS corpus TIMEOUT 600 DISCOVERY_TIMEOUT 60)
