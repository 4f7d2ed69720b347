mgf_unit_test(model_test model_test.cpp)
mgf_unit_test(include_test include_test.cpp)
mgf_unit_test(queries_test queries_test.cpp)
mgf_unit_test(numerics_model_test numerics_model_test.cpp LIBS mgf_lint)
