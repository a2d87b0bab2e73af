# kestrel-perception's integration tests: real processes, real topics.
#   integration_perception_sim        kestrel-sim + kestrel-fc-bridge + kestrel-perception through
#                                     `kestrel launch`: the vehicle hovers, two people walk in front
#                                     of it; obstacles at the depth rate with the depth stamps, the
#                                     walkers dynamic near their sim/truth positions, scans the map
#                                     server can use (kestrel-test-perception-check)
#   integration_perception_bad_input  kestrel-perception alone: configuration errors at start-up;
#                                     while running, images before camera_info, corrupt images,
#                                     NaN odometry, stamps backwards, odometry gaps, bad intrinsics
#                                     (kestrel-test-perception-poke): counted, reported, survived
kestrel_executable(NAME kestrel-test-perception-check SOURCES perception_check.cpp
  LIBS kestrel_test_program kestrel_mapping_msgs kestrel_evaluation_msgs kestrel_test_wait kestrel_runtime spdlog::spdlog)
kestrel_executable(NAME kestrel-test-perception-poke SOURCES perception_poke.cpp
  LIBS kestrel_test_program kestrel_test_wait kestrel_runtime spdlog::spdlog)

set(here ${CMAKE_CURRENT_SOURCE_DIR})
kestrel_script_test(NAME integration_perception_sim DOMAIN 133 TIMEOUT 120
  COMMAND ${CMAKE_BINARY_DIR}/bin/kestrel launch ${here}/walkers.yaml --arg tests_dir=${here}
          --arg fc_port=24780 --arg bridge_port=24740)
kestrel_script_test(NAME integration_perception_bad_input DOMAIN 134 TIMEOUT 120 COMMAND ${here}/perception_bad_input.sh)
