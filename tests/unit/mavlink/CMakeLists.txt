# kestrel_mavlink tests: codec and parser (test_mavlink), links over loopback UDP and a
# pseudo-terminal pair (test_mavlink_links), and the independent check against node-mavlink
# (mavlink_node_interop: interop_test.js drives kestrel_mavlink_interop both ways).
kestrel_gtest(NAME test_mavlink
  SOURCES crc_test.cpp frame_test.cpp messages_test.cpp parser_test.cpp frames_test.cpp
  LIBS kestrel_mavlink)

kestrel_gtest(NAME test_mavlink_links
  SOURCES udp_link_test.cpp serial_link_test.cpp
  LIBS kestrel_mavlink)

kestrel_executable(NAME kestrel_mavlink_interop SOURCES interop_tool.cpp LIBS kestrel_mavlink kestrel_json)
kestrel_script_test(NAME mavlink_node_interop
  COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/interop_test.js
  LABELS unit
  TIMEOUT 60)
