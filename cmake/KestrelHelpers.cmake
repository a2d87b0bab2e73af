# Small helpers so every component's CMakeLists reads the same way.

set(KESTREL_WARNINGS -Wall -Wextra -Wpedantic -Wno-unused-parameter)

# kestrel_library(NAME <target> SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# A component library: headers in include/, sources in src/.
function(kestrel_library)
  cmake_parse_arguments(K "" "NAME" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(${K_NAME} STATIC ${K_SOURCES})
  target_include_directories(${K_NAME} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_options(${K_NAME} PRIVATE ${KESTREL_WARNINGS})
  set_target_properties(${K_NAME} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(${K_NAME} PUBLIC ${K_PUBLIC_LIBS} PRIVATE ${K_PRIVATE_LIBS})
endfunction()

# kestrel_msgs_library(NAME <target> SOURCES ... INCLUDE_DIR <dir> LIBS ... [PRIVATE_LIBS ...])
# A component's conversions between its types and the DDS messages, a library of their own on
# kestrel_runtime so its process, the tests and the tools share them; headers in INCLUDE_DIR
# (relative to the component).
function(kestrel_msgs_library)
  cmake_parse_arguments(K "" "NAME;INCLUDE_DIR" "SOURCES;LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(${K_NAME} STATIC ${K_SOURCES})
  target_include_directories(${K_NAME} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${K_INCLUDE_DIR})
  target_compile_options(${K_NAME} PRIVATE ${KESTREL_WARNINGS})
  target_link_libraries(${K_NAME} PUBLIC ${K_LIBS} kestrel_runtime PRIVATE ${K_PRIVATE_LIBS})
endfunction()

# kestrel_executable(NAME <binary> SOURCES ... [LIBS ...])
function(kestrel_executable)
  cmake_parse_arguments(K "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${K_NAME} ${K_SOURCES})
  target_compile_options(${K_NAME} PRIVATE ${KESTREL_WARNINGS})
  target_link_libraries(${K_NAME} PRIVATE ${K_LIBS})
endfunction()

# kestrel_gtest(NAME <test> SOURCES ... [LIBS ...] [LABELS ...] [TIMEOUT s])
# One GoogleTest binary, registered with ctest as one test (label "unit" by default).
function(kestrel_gtest)
  cmake_parse_arguments(K "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT K_LABELS)
    set(K_LABELS unit)
  endif()
  if(NOT K_TIMEOUT)
    set(K_TIMEOUT 120)
  endif()
  add_executable(${K_NAME} ${K_SOURCES})
  target_compile_options(${K_NAME} PRIVATE ${KESTREL_WARNINGS})
  target_link_libraries(${K_NAME} PRIVATE ${K_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${K_NAME} PRIVATE
    KESTREL_SOURCE_DIR="${CMAKE_SOURCE_DIR}" KESTREL_BINARY_DIR="${CMAKE_BINARY_DIR}")
  add_test(NAME ${K_NAME} COMMAND ${K_NAME})
  set_tests_properties(${K_NAME} PROPERTIES LABELS "${K_LABELS}" TIMEOUT ${K_TIMEOUT})
endfunction()

# kestrel_script_test(NAME <test> COMMAND ... [LABELS ...] [TIMEOUT s] [DOMAIN id])
# A test driven by a script (bash or node) that starts real processes.
# Each gets its own DDS domain so tests running in parallel never see each other.
function(kestrel_script_test)
  cmake_parse_arguments(K "" "NAME;TIMEOUT;DOMAIN" "COMMAND;LABELS;DEPENDS_TARGETS" ${ARGN})
  if(NOT K_LABELS)
    set(K_LABELS integration)
  endif()
  if(NOT K_TIMEOUT)
    set(K_TIMEOUT 180)
  endif()
  add_test(NAME ${K_NAME} COMMAND ${K_COMMAND})
  set(env "KESTREL_BIN_DIR=${CMAKE_BINARY_DIR}/bin;KESTREL_SOURCE_DIR=${CMAKE_SOURCE_DIR};KESTREL_BINARY_DIR=${CMAKE_BINARY_DIR}")
  if(K_DOMAIN)
    list(APPEND env "ROS_DOMAIN_ID=${K_DOMAIN}")
  endif()
  set_tests_properties(${K_NAME} PROPERTIES LABELS "${K_LABELS}" TIMEOUT ${K_TIMEOUT}
    ENVIRONMENT "${env}")
endfunction()

# kestrel_benchmark(NAME <binary> SOURCES ... [LIBS ...])
# A benchmark program (Google Benchmark or a tools/bench JSON writer); never run by ctest.
function(kestrel_benchmark)
  cmake_parse_arguments(K "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${K_NAME} ${K_SOURCES})
  target_compile_options(${K_NAME} PRIVATE ${KESTREL_WARNINGS})
  target_link_libraries(${K_NAME} PRIVATE ${K_LIBS})
  target_compile_definitions(${K_NAME} PRIVATE KESTREL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endfunction()
