# Programs the integration tests and the transport benchmark run through `kestrel launch`.
kestrel_executable(NAME kestrel-test-image-pub SOURCES image_pub.cpp LIBS kestrel_test_program kestrel_runtime spdlog::spdlog)
kestrel_executable(NAME kestrel-test-image-sub SOURCES image_sub.cpp LIBS kestrel_test_program kestrel_runtime kestrel_json spdlog::spdlog)
kestrel_executable(NAME kestrel-test-params SOURCES params_component.cpp LIBS kestrel_runtime)
kestrel_executable(NAME kestrel-test-mavlink-client SOURCES mavlink_client.cpp LIBS kestrel_mavlink CLI11::CLI11)

# test_program.hpp: the main() of every test program and process benchmark (run_program, number_flag).
add_library(kestrel_test_program INTERFACE)
target_include_directories(kestrel_test_program INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kestrel_test_program INTERFACE kestrel_runtime)

# wait_until.hpp: the one wait of the integration test programs (a condition, a bounding timeout).
add_library(kestrel_test_wait INTERFACE)
target_include_directories(kestrel_test_wait INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kestrel_test_wait INTERFACE kestrel_runtime spdlog::spdlog)
