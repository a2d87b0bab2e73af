# The map server's integration tests: real processes, real topics.
#   integration_map_sim        kestrel-sim + truth-fed scans + kestrel-map through `kestrel launch`:
#                              map/local marks the box ahead, free space in front, stamps in order
#   integration_map_bad_input  kestrel-map alone: unreadable priors, NaN points, malformed clouds,
#                              unwritable SAVE, SIGUSR1, SIGTERM, the saved map as a prior
# kestrel-sim's depth frames paired with the true camera pose: shared by the truth-fed stand-ins
# of perception (here and tests/integration/planner).
add_library(kestrel_test_truth_depth_feed STATIC truth_depth_feed.cpp)
target_include_directories(kestrel_test_truth_depth_feed PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(kestrel_test_truth_depth_feed PRIVATE ${KESTREL_WARNINGS})
target_link_libraries(kestrel_test_truth_depth_feed PUBLIC kestrel_evaluation_msgs kestrel_runtime)
kestrel_executable(NAME kestrel-test-truth-scan-pub SOURCES truth_scan_pub.cpp
  LIBS kestrel_test_program kestrel_test_truth_depth_feed kestrel_mapping_msgs kestrel_evaluation kestrel_runtime spdlog::spdlog)
kestrel_executable(NAME kestrel-test-local-map-check SOURCES local_map_check.cpp LIBS kestrel_test_program kestrel_mapping_msgs kestrel_runtime)
kestrel_executable(NAME kestrel-test-map-poke SOURCES map_poke.cpp LIBS kestrel_test_program kestrel_mapping_msgs kestrel_runtime)

set(here ${CMAKE_CURRENT_SOURCE_DIR})
kestrel_script_test(NAME integration_map_sim DOMAIN 140 TIMEOUT 120
  COMMAND ${CMAKE_BINARY_DIR}/bin/kestrel launch ${here}/map_sim.yaml --arg tests_dir=${here}
          --arg fc_port=24690 --arg gcs_port=24650)
kestrel_script_test(NAME integration_map_bad_input DOMAIN 141 TIMEOUT 180 COMMAND ${here}/map_bad_input.sh)

# kestrel-scan-pcd (components/mapping/pcd_export): perception/scan -> PCD files, over DDS.
if(TARGET kestrel-scan-pcd)
  kestrel_executable(NAME kestrel-test-scan-pcd-feed SOURCES scan_pcd_feed.cpp
    LIBS kestrel_test_program kestrel_scan_pcd kestrel_pcl_io kestrel_runtime)
  kestrel_script_test(NAME integration_scan_pcd DOMAIN 142 TIMEOUT 120 COMMAND ${here}/scan_pcd.sh)
endif()
