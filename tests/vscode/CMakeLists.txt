# The VS Code extension (editors/vscode) and the TextMate grammar, tested with Node and the
# extension's locked npm packages, without VS Code. Each test is skipped (exit 77) when Node or the
# packages are missing; `.ci/setup --e2e` installs both, so CI runs them for real.
set(MGF_VSCODE_RUN ${CMAKE_CURRENT_SOURCE_DIR}/run.sh)

# Grammar tests (vscode-tmgrammar-test) over tests/grammar/textmate/*.test.mgf.
add_test(NAME vscode.grammar
         COMMAND ${MGF_VSCODE_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/grammar_test.mjs ${MGF_SOURCE_ROOT})

# The extension's own logic (settings, server path resolution, restart policy), node:test.
add_test(NAME vscode.extension_unit
         COMMAND ${CMAKE_COMMAND} -E env MGF_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR}/unit
                 ${MGF_VSCODE_RUN} ${MGF_SOURCE_ROOT}/editors/vscode/scripts/build.mjs test)
# Every snippet, expanded with its defaults, checked by mgflint.
add_test(NAME vscode.snippets
         COMMAND ${MGF_VSCODE_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/snippets_test.mjs ${MGF_SOURCE_ROOT}
                 $<TARGET_FILE:mgflint>)
set_tests_properties(vscode.grammar vscode.extension_unit vscode.snippets PROPERTIES
                     LABELS "unit;vscode" SKIP_RETURN_CODE 77 TIMEOUT 120)

# The packaged .vsix: manifest, contents, and the bundled server answering initialize.
add_test(NAME vscode.vsix
         COMMAND ${MGF_VSCODE_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/vsix_test.mjs ${MGF_SOURCE_ROOT}
                 $<TARGET_FILE:mgfls> ${CMAKE_CURRENT_BINARY_DIR}/vsix)
set_tests_properties(vscode.vsix PROPERTIES LABELS "e2e;vscode" SKIP_RETURN_CODE 77 TIMEOUT 300)
