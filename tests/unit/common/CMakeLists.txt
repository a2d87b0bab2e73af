kestrel_gtest(NAME test_common SOURCES config_test.cpp parameters_test.cpp paths_test.cpp stats_test.cpp camera_test.cpp ellipsoid_test.cpp
  LIBS kestrel_common)
kestrel_gtest(NAME test_json SOURCES json_test.cpp LIBS kestrel_json)
# The shipped parameter files and README tables are what the components declare (tools/params-sync).
kestrel_script_test(NAME params_docs LABELS unit TIMEOUT 60
  COMMAND ${CMAKE_SOURCE_DIR}/tools/params-sync --check --bin ${CMAKE_BINARY_DIR}/bin)
