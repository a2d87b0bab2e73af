# kestrel_recording (no DDS): MCAP files written and read against the specification (no MCAP
# library is packaged for Debian 12), chunk compression with Debian's libzstd and liblz4, the ROS 2
# schema texts rosbag2 writes, and the recorder behind `kestrel record`. The CLI (components/cli) is
# the DDS shell; kestrel-capture reads recorded depth through it.

# ROS 2 Jazzy's .msg text of the standard types Kestrel records (ros2msg/), embedded like idl/.
set(ros2msg_embedded ${CMAKE_CURRENT_BINARY_DIR}/kestrel_ros2msg_sources.cpp)
file(GLOB_RECURSE ros2msg_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ros2msg/*.msg)
add_custom_command(
  OUTPUT ${ros2msg_embedded}
  COMMAND ${CMAKE_COMMAND} -DIDL_DIR=${CMAKE_CURRENT_SOURCE_DIR}/ros2msg -DOUT=${ros2msg_embedded}
          -DPATTERN=*.msg -DFUNCTION=embedded_ros2msg -P ${CMAKE_SOURCE_DIR}/cmake/EmbedIdl.cmake
  DEPENDS ${ros2msg_files} ${CMAKE_SOURCE_DIR}/cmake/EmbedIdl.cmake
  COMMENT "Embedding ROS 2 .msg definitions"
  VERBATIM)

kestrel_library(NAME kestrel_recording
  SOURCES src/record_codec.cpp src/compression.cpp src/mcap_writer.cpp src/mcap_reader.cpp src/mcap_verify.cpp src/mcap_recover.cpp
          src/ros2_schema.cpp src/qos_metadata.cpp src/recorder.cpp src/playback.cpp src/bag_info.cpp
          ${ros2msg_embedded}
  PUBLIC_LIBS Threads::Threads
  PRIVATE_LIBS kestrel_idl_sources yaml-cpp PkgConfig::KESTREL_ZSTD PkgConfig::KESTREL_LZ4 ZLIB::ZLIB)
