# kestrel_capture: replay (TUM and Kestrel layouts), recording, pacing, ground-truth odometry,
# clock mapping, fault counting, parameters; the process's message conversions.
kestrel_gtest(NAME test_capture
  SOURCES
    depth_units_test.cpp
    decimal_time_test.cpp
    tum_dataset_test.cpp
    groundtruth_test.cpp
    replay_timeline_test.cpp
    replay_backend_test.cpp
    bad_input_test.cpp
    recording_test.cpp
    frame_clock_test.cpp
    stream_health_test.cpp
    capture_config_test.cpp
  LIBS kestrel_capture kestrel_sim_world kestrel_opencv_draw)
if(TARGET kestrel_capture_msgs)
  kestrel_gtest(NAME test_capture_messages SOURCES capture_messages_test.cpp LIBS kestrel_capture_msgs)
  # MCAP replay on recordings of exactly what capture publishes (its message conversions).
  kestrel_gtest(NAME test_capture_mcap SOURCES mcap_replay_test.cpp
    LIBS kestrel_capture_msgs kestrel_recording kestrel_opencv_draw)
endif()
