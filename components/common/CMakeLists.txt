# kestrel_common: what every library and process shares and that needs no DDS:
# strict YAML configuration and the one declaration of each parameter (parameters.hpp) with the
# shipped file and README table rendered from it, statistics, clocks (clock.hpp), logging set-up, camera and
# ellipsoid geometry.
kestrel_library(NAME kestrel_common
  SOURCES src/config.cpp src/parameters.cpp src/parameter_docs.cpp src/paths.cpp src/stats.cpp src/log.cpp src/camera.cpp src/ellipsoid.cpp src/process_stats.cpp
  PUBLIC_LIBS Eigen3::Eigen
  PRIVATE_LIBS yaml-cpp spdlog::spdlog)

# kestrel_json: JSON writing and reading (nlohmann-json) for the reports, benchmark results and
# test fixtures; linked only by what writes or reads JSON.
kestrel_library(NAME kestrel_json SOURCES src/json.cpp PUBLIC_LIBS kestrel_common nlohmann_json::nlohmann_json)
# The source tree's config/ is the last place find_config_dir() looks (a build outside the tree).
target_compile_definitions(kestrel_common PRIVATE KESTREL_SOURCE_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
