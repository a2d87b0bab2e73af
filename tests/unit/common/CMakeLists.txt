kestrel_gtest(NAME test_common SOURCES config_test.cpp stats_test.cpp camera_test.cpp ellipsoid_test.cpp
  LIBS kestrel_common)
kestrel_gtest(NAME test_json SOURCES json_test.cpp LIBS kestrel_json)
