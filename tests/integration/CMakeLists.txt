# Integration tests: real processes started through `kestrel launch`, reading real topics.
add_subdirectory(programs)
add_subdirectory(ros2_wire)
