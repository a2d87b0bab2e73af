kestrel_gtest(NAME test_runtime SOURCES registry_test.cpp health_test.cpp pubsub_test.cpp node_test.cpp convert_test.cpp
  raw_endpoint_test.cpp recorded_clock_test.cpp wait_for_recorder_test.cpp
  LIBS kestrel_runtime)
