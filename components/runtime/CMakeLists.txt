# kestrel_runtime: the only library that includes Fast DDS headers. Participant from an XML
# profile, typed pub/sub on the topic registry, parameters, health, the component entry point.
kestrel_library(NAME kestrel_runtime
  SOURCES src/participant.cpp src/type_support.cpp src/endpoint.cpp src/node.cpp src/health.cpp
          src/health_publisher.cpp src/qos.cpp src/topics.cpp src/convert.cpp src/depth_image.cpp src/discovery.cpp
          src/component.cpp src/raw_type.cpp src/raw_endpoint.cpp
  PUBLIC_LIBS kestrel_common kestrel_msgs Threads::Threads
  PRIVATE_LIBS spdlog::spdlog CLI11::CLI11)
