# kestrel-fc-bridge process-level tests: the real process, driven through its topics by
# kestrel-test-fc-pilot, against kestrel-test-sim-fc (the simulator library's PX4-like flight
# controller in real time on UDP; kestrel-sim takes its place once it exists). Enabled by
#   add_subdirectory(fc_bridge)
# in tests/integration/CMakeLists.txt.
kestrel_executable(NAME kestrel-test-sim-fc SOURCES sim_fc_main.cpp LIBS kestrel_sim_vehicle)
kestrel_executable(NAME kestrel-test-fc-pilot SOURCES pilot_main.cpp LIBS kestrel_runtime kestrel_planning spdlog::spdlog)
target_include_directories(kestrel-test-fc-pilot PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit/fc_bridge)

set(kestrel ${CMAKE_BINARY_DIR}/bin/kestrel)
set(here ${CMAKE_CURRENT_SOURCE_DIR})
kestrel_script_test(NAME integration_fc_bridge_figure8 DOMAIN 120 TIMEOUT 180
  COMMAND ${kestrel} launch ${here}/launch/figure8.yaml)
kestrel_script_test(NAME integration_fc_bridge_kill_source DOMAIN 121 TIMEOUT 180
  COMMAND ${kestrel} launch ${here}/launch/kill_source.yaml)
kestrel_script_test(NAME integration_fc_bridge_link_drop DOMAIN 122 TIMEOUT 180
  COMMAND ${kestrel} launch ${here}/launch/link_drop.yaml --arg trigger=${CMAKE_BINARY_DIR}/fc-link-drop-trigger)
