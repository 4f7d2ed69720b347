# Language server tests: unit tests of each layer, and transcript tests that drive the whole
# server in-process through its real framing (tests/server/lsp_test_client.hpp).
add_library(mgf_lsp_test_client STATIC lsp_test_client.cpp)
target_link_libraries(mgf_lsp_test_client PUBLIC mgf_server GTest::gtest PRIVATE mgf_warnings)
target_compile_options(mgf_lsp_test_client PRIVATE ${MGF_TEST_OPT})

mgf_unit_test(framing_test framing_test.cpp LIBS mgf_server)
mgf_unit_test(position_encoding_test position_encoding_test.cpp LIBS mgf_server)
mgf_unit_test(document_test document_test.cpp LIBS mgf_server)
mgf_unit_test(hover_test hover_test.cpp LIBS mgf_server)
mgf_unit_test(position_index_test position_index_test.cpp LIBS mgf_server)
mgf_unit_test(message_parser_test message_parser_test.cpp LIBS mgf_server)
mgf_unit_test(diagnostics_test diagnostics_test.cpp LIBS mgf_server)
mgf_unit_test(transcript_test transcript_test.cpp LIBS mgf_lsp_test_client)
mgf_unit_test(navigation_test navigation_test.cpp LIBS mgf_lsp_test_client)
mgf_unit_test(folding_range_test folding_range_test.cpp LIBS mgf_lsp_test_client)
mgf_unit_test(completion_test completion_test.cpp LIBS mgf_lsp_test_client)
mgf_unit_test(code_action_test code_action_test.cpp LIBS mgf_lsp_test_client)
mgf_unit_test(layout_edit_test layout_edit_test.cpp LIBS mgf_lsp_test_client)
mgf_unit_test(word_edit_test word_edit_test.cpp LIBS mgf_lsp_test_client)
mgf_unit_test(server_loop_test server_loop_test.cpp LIBS mgf_server)

# The executable's command line and its crash-hunting mode over every bundled example.
add_test(NAME server.cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:mgfls>
         ${MGF_SOURCE_ROOT}/tests/examples)
set_tests_properties(server.cli PROPERTIES LABELS unit TIMEOUT 120)

# One engine: the server publishes what mgflint prints, on the examples and the whole corpus.
mgf_unit_test(cli_parity_test cli_parity_test.cpp LIBS mgf_lsp_test_client LABEL corpus)
target_compile_definitions(cli_parity_test PRIVATE MGFLINT_PATH="$<TARGET_FILE:mgflint>")
add_dependencies(cli_parity_test mgflint)
