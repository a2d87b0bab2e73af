# kestrel-fc-bridge process-level tests with kestrel-sim, through `kestrel launch`, no planner:
# kestrel-test-fc-pilot drives the bridge's topics (commands, figure-eights) and judges from
# sim/truth and vehicle/status; kestrel-test-udp-relay sits on the MAVLink link to cut it.
# Enabled by `add_subdirectory(fc_bridge)` in tests/integration/CMakeLists.txt.
kestrel_executable(NAME kestrel-test-udp-relay SOURCES udp_relay_main.cpp)
kestrel_executable(NAME kestrel-test-fc-pilot SOURCES pilot_main.cpp LIBS kestrel_test_program kestrel_trajectory_msgs kestrel_planning kestrel_test_wait kestrel_runtime spdlog::spdlog)
target_include_directories(kestrel-test-fc-pilot PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit/fc_bridge)

set(kestrel ${CMAKE_BINARY_DIR}/bin/kestrel)
set(here ${CMAKE_CURRENT_SOURCE_DIR})
kestrel_script_test(NAME integration_fc_bridge_figure8 DOMAIN 120 TIMEOUT 180
  COMMAND ${kestrel} launch ${here}/launch/figure8.yaml --arg tests_dir=${here})
kestrel_script_test(NAME integration_fc_bridge_kill_source DOMAIN 121 TIMEOUT 180
  COMMAND ${kestrel} launch ${here}/launch/kill_source.yaml --arg tests_dir=${here})
kestrel_script_test(NAME integration_fc_bridge_link_drop DOMAIN 122 TIMEOUT 180
  COMMAND ${kestrel} launch ${here}/launch/link_drop.yaml --arg tests_dir=${here}
          --arg trigger=${CMAKE_BINARY_DIR}/fc-link-drop-trigger)
