kestrel_executable(NAME kestrel-test-ros2-samples SOURCES write_samples.cpp LIBS kestrel_runtime kestrel_json)
kestrel_script_test(NAME ros2_wire_compatibility COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh LABELS unit TIMEOUT 60)
