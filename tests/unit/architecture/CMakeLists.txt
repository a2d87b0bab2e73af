# The architecture the top README draws, checked on the real link lines.
kestrel_script_test(NAME architecture_link_lines LABELS unit TIMEOUT 60
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_link_lines.sh ${CMAKE_BINARY_DIR})
