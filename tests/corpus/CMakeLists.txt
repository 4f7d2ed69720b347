find_package(nlohmann_json 3.11 REQUIRED)
mgf_unit_test(corpus_test corpus_test.cpp LIBS nlohmann_json::nlohmann_json LABEL corpus)

# The whole corpus through the mgflint executable: it must finish (no crash, no hang) and find
# no errors (the corpus' problems are all warnings at the syntax level).
add_test(NAME corpus.mgflint COMMAND $<TARGET_FILE:mgflint> --format=gcc ${MGF_CORPUS_DIR})
set_tests_properties(corpus.mgflint PROPERTIES LABELS corpus TIMEOUT 120)
