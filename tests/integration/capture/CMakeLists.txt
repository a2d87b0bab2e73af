# kestrel-capture on the real topics: replay of a simulator-rendered TUM folder, its recording
# replayed again, stepped and looped replay, bad input at the process level.
kestrel_executable(NAME kestrel-test-capture-tum SOURCES tum_gen_main.cpp
  LIBS kestrel_capture kestrel_sim_world kestrel_opencv_draw CLI11::CLI11)
kestrel_executable(NAME kestrel-test-capture-check SOURCES replay_check_main.cpp
  LIBS kestrel_test_program kestrel_runtime kestrel_opencv_draw spdlog::spdlog)

kestrel_script_test(NAME integration_capture_replay DOMAIN 185 TIMEOUT 120
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/replay.sh)
if(realsense2_FOUND)
  set(_have_realsense 1)
else()
  set(_have_realsense 0)
endif()
kestrel_script_test(NAME integration_capture_bad_input DOMAIN 186 TIMEOUT 60
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh ${_have_realsense})

# kestrel-capture (replay) feeding kestrel-perception, when this tree has the perception process.
kestrel_executable(NAME kestrel-test-capture-perception-check SOURCES perception_check_main.cpp
  LIBS kestrel_test_program kestrel_runtime spdlog::spdlog)
if(TARGET kestrel-perception)
  kestrel_script_test(NAME integration_capture_perception DOMAIN 187 TIMEOUT 120
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/perception.sh)
endif()
