# Integration tests: real processes started through `kestrel launch`, reading real topics.
# Each test has its own DDS domain (ROS_DOMAIN_ID), so ctest -j runs them side by side.
add_subdirectory(programs)
add_subdirectory(ros2_wire)
add_subdirectory(mapping)
add_subdirectory(fc_bridge)
add_subdirectory(perception)
add_subdirectory(planner)
add_subdirectory(capture)
add_subdirectory(recording)

set(kestrel ${CMAKE_BINARY_DIR}/bin/kestrel)
set(here ${CMAKE_CURRENT_SOURCE_DIR})

# 848x480 16UC1 at 30 Hz for 10 s: none lost, every byte as sent.
kestrel_script_test(NAME integration_image_exchange_shm DOMAIN 110 TIMEOUT 120
  COMMAND ${kestrel} launch ${here}/launch/image_exchange.yaml --arg profile=shm --arg frames=300)
kestrel_script_test(NAME integration_image_exchange_udp DOMAIN 111 TIMEOUT 120
  COMMAND ${kestrel} launch ${here}/launch/image_exchange.yaml --arg profile=udp --arg frames=300)
kestrel_script_test(NAME integration_cli_tools DOMAIN 112 TIMEOUT 120
  COMMAND ${kestrel} launch ${here}/launch/cli_tools.yaml --arg tests_dir=${here})
kestrel_script_test(NAME integration_two_hosts DOMAIN 113 TIMEOUT 240 COMMAND ${here}/two_hosts.sh)
set_tests_properties(integration_two_hosts PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
kestrel_script_test(NAME integration_bad_input DOMAIN 114 TIMEOUT 180 COMMAND ${here}/bad_input.sh)

# The simulator: a MAVLink client flies it over UDP; its depth frames arrive on DDS in order,
# 848x480 16UC1, stamped on its physics clock (the rate: kestrel-bench-stream-rate).
kestrel_script_test(NAME integration_sim_mavlink DOMAIN 115 TIMEOUT 180
  COMMAND ${kestrel} launch ${here}/launch/sim_mavlink.yaml --arg tests_dir=${here} --arg fc_port=24580 --arg gcs_port=24540)
