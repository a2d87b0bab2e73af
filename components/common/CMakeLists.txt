# kestrel_common: what every library and process shares and that needs no DDS:
# strict YAML configuration, statistics, logging set-up, camera and ellipsoid geometry.
kestrel_library(NAME kestrel_common
  SOURCES src/config.cpp src/stats.cpp src/log.cpp src/camera.cpp src/ellipsoid.cpp src/process_stats.cpp
  PUBLIC_LIBS Eigen3::Eigen
  PRIVATE_LIBS yaml-cpp spdlog::spdlog)
