# The language server: a library with everything (so tests, the fuzz target and the benchmark
# drive the same code in-process) and the `mgfls` executable around it.
find_package(Threads REQUIRED)

add_library(mgf_server STATIC
  analysis/analysis.cpp
  analysis/includers.cpp
  analysis/layout_edit.cpp
  analysis/word_edit.cpp
  analysis/position_index.cpp
  dispatch/dispatcher.cpp
  dispatch/inbox.cpp
  dispatch/method_table.cpp
  dispatch/outbox.cpp
  documents/document.cpp
  documents/line_table.cpp
  features/code_action.cpp
  features/completion.cpp
  features/configuration.cpp
  features/definition.cpp
  features/diagnostics.cpp
  features/document_highlight.cpp
  features/document_link.cpp
  features/definition_body.cpp
  features/document_symbol.cpp
  features/folding_range.cpp
  features/hover.cpp
  features/hover_model.cpp
  features/lifecycle.cpp
  features/model_query.cpp
  features/references.cpp
  features/rename.cpp
  features/server_status.cpp
  features/session.cpp
  features/signature_help.cpp
  features/signatures.cpp
  features/text_sync.cpp
  features/watched_files.cpp
  features/workspace_symbol.cpp
  protocol/json.cpp
  protocol/message_parser.cpp
  protocol/position_encoding.cpp
  protocol/types.cpp
  server.cpp
  tool/check.cpp
  transport/framing.cpp
  transport/stdio.cpp
)
target_include_directories(mgf_server PUBLIC ${MGF_SOURCE_ROOT})
target_link_libraries(mgf_server PUBLIC mgf_grammar mgf_lint fmt::fmt nlohmann_json::nlohmann_json
                                        Threads::Threads PRIVATE mgf_warnings)

add_executable(mgfls tool/main.cpp)
target_link_libraries(mgfls PRIVATE mgf_server mgf_warnings)
install(TARGETS mgfls RUNTIME DESTINATION bin)
