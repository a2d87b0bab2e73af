kestrel_gtest(NAME test_recording
  SOURCES test_mcap_bytes.cpp test_mcap_files.cpp test_ros2_schema.cpp test_recorder.cpp test_playback.cpp
  LIBS kestrel_recording kestrel_runtime)
