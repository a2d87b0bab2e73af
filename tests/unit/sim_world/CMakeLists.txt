# kestrel_sim_world: geometry, BVH, agents, scenarios, depth renderer, truth, pictures.
kestrel_gtest(NAME test_sim_world
  SOURCES
    primitives_test.cpp
    bvh_test.cpp
    agents_test.cpp
    scenario_test.cpp
    world_test.cpp
    depth_camera_test.cpp
    noise_test.cpp
    truth_test.cpp
    plot_test.cpp
  LIBS kestrel_sim_world
  TIMEOUT 300)
# The noise test checks the library's internal normal-quantile table directly.
target_include_directories(test_sim_world PRIVATE ${CMAKE_SOURCE_DIR}/components/sim/src)
