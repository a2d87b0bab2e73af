# kestrel_mavlink: the MAVLink v2 codec (framing, CRC, messages, streaming parser) and its
# UDP / serial links. Plain C++ and POSIX, no DDS; shared by the simulator's flight-controller
# endpoint and fc_bridge.
kestrel_library(NAME kestrel_mavlink
  SOURCES
    src/crc.cpp
    src/frame.cpp
    src/messages.cpp
    src/parser.cpp
    src/fd_wait.cpp
    src/udp_link.cpp
    src/serial_link.cpp)
