kestrel_gtest(NAME test_cli_core SOURCES idl_schema_test.cpp cdr_yaml_test.cpp launch_file_test.cpp launch_checks_test.cpp supervisor_test.cpp
  LIBS kestrel_cli_core kestrel_idl_sources kestrel_runtime)
