# The kestrel CLI: topic list/echo/hz, top, launch, record, play, bag info/recover.
# kestrel_cli_core (no DDS): launch files, the process supervisor, IDL schemas and the CDR printer.
kestrel_library(NAME kestrel_cli_core
  SOURCES src/launch_file.cpp src/launch_checks.cpp src/supervisor.cpp src/idl_schema.cpp src/cdr_yaml.cpp
  PUBLIC_LIBS kestrel_common
  PRIVATE_LIBS kestrel_idl_sources)

kestrel_executable(NAME kestrel
  SOURCES src/main.cpp src/tool_node.cpp src/cmd_topic.cpp src/cmd_top.cpp src/cmd_launch.cpp
          src/cmd_record.cpp src/cmd_play.cpp src/cmd_bag.cpp
  LIBS kestrel_cli_core kestrel_idl_sources kestrel_recording kestrel_runtime kestrel_json CLI11::CLI11)
