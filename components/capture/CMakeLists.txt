# kestrel_capture: depth sources for kestrel-capture (no DDS): the backend interface, the replay
# backend (TUM RGB-D / Bonn layout and Kestrel's own recordings), the recorder, and the librealsense
# D455 backend when CMake finds realsense2. OpenCV (PNG coding, kestrel_opencv_draw) stays private.
# kestrel-capture (main.cpp + process/) is the DDS shell around it.

# realsense2_FOUND comes from cmake/KestrelDependencies.cmake (KESTREL_WITH_REALSENSE=AUTO|ON|OFF).
if(realsense2_FOUND)
  set(_capture_realsense src/realsense_backend.cpp)
  message(STATUS "kestrel_capture: RealSense backend ON (librealsense2 ${realsense2_VERSION})")
else()
  set(_capture_realsense src/realsense_absent.cpp)
  message(STATUS "kestrel_capture: RealSense backend OFF (librealsense2 not found); replay backend only")
endif()

kestrel_library(NAME kestrel_capture
  SOURCES
    src/depth_frame.cpp
    src/depth_units.cpp
    src/decimal_time.cpp
    src/depth_png.cpp
    src/tum_dataset.cpp
    src/recording_format.cpp
    src/recorder.cpp
    src/groundtruth.cpp
    src/replay_timeline.cpp
    src/replay_backend.cpp
    src/mcap_depth.cpp
    src/frame_clock.cpp
    src/stream_health.cpp
    src/realsense_config.cpp
    src/capture_config.cpp
    ${_capture_realsense}
  PUBLIC_LIBS kestrel_common Eigen3::Eigen Threads::Threads
  PRIVATE_LIBS kestrel_opencv_draw kestrel_recording kestrel_msgs)
if(realsense2_FOUND)
  target_link_libraries(kestrel_capture PRIVATE realsense2::realsense2)
  target_compile_definitions(kestrel_capture PUBLIC KESTREL_HAVE_REALSENSE=1)
endif()

# The process: message conversions (a library: the unit and integration tests use them too) and
# the thin shell around a DepthBackend.
if(TARGET kestrel_runtime)
  kestrel_msgs_library(NAME kestrel_capture_msgs SOURCES process/capture_messages.cpp INCLUDE_DIR process LIBS kestrel_capture)
  kestrel_executable(NAME kestrel-capture
    SOURCES main.cpp process/capture_process.cpp process/step_input.cpp
    LIBS kestrel_capture_msgs kestrel_runtime spdlog::spdlog)
endif()
