# Programs the integration tests and the transport benchmark run through `kestrel launch`.
kestrel_executable(NAME kestrel-test-image-pub SOURCES image_pub.cpp LIBS kestrel_runtime spdlog::spdlog)
kestrel_executable(NAME kestrel-test-image-sub SOURCES image_sub.cpp LIBS kestrel_runtime kestrel_json spdlog::spdlog)
kestrel_executable(NAME kestrel-test-params SOURCES params_component.cpp LIBS kestrel_runtime)
kestrel_executable(NAME kestrel-test-mavlink-client SOURCES mavlink_client.cpp LIBS kestrel_mavlink CLI11::CLI11)
