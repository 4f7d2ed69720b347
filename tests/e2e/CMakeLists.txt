# End-to-end tests with real LSP clients driving the mgfls executable: headless Neovim, Emacs +
# Eglot in batch mode, Vim + ALE in Ex mode, and a Node client on Microsoft's protocol packages.
# Each exits 77 (reported as skipped) only when its client is not installed; `.ci/setup --e2e`
# installs all of them, so CI runs them for real. The *_config tests load the configurations
# shipped in editors/ as a user would, rather than the test's own.
foreach(client nvim eglot ale node nvim_config eglot_config ale_config)
  add_test(NAME e2e.${client}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${client}/run.sh $<TARGET_FILE:mgfls>
                   ${MGF_SOURCE_ROOT}/tests/examples)
  set_tests_properties(e2e.${client} PROPERTIES LABELS e2e SKIP_RETURN_CODE 77 TIMEOUT 120)
endforeach()
