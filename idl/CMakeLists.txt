# Generates C++ from every idl/<pkg>/msg/<Name>.idl with fastddsgen at build time and
# compiles the result into one library, kestrel_msgs.
#
# fastddsgen writes code for every type a file #includes beside that file's own output
# (generating Image.idl also writes a second Header and Time), so each package is generated
# into <build>/idl_gen/<pkg>/msg/ and only the sources of the package's own types are
# compiled; <build>/idl_gen is on the include path, so the generated
# #include "std_msgs/msg/Header.h" finds the one real Header.
set(KESTREL_IDL_GEN_DIR ${CMAKE_BINARY_DIR}/idl_gen)
file(GLOB KESTREL_IDL_PACKAGES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
file(GLOB_RECURSE KESTREL_ALL_IDL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.idl)

set(msg_sources)
set(msg_headers)
foreach(pkg IN LISTS KESTREL_IDL_PACKAGES)
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${pkg}/msg)
    continue()
  endif()
  file(GLOB pkg_idl CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${pkg}/msg/*.idl)
  set(out_dir ${KESTREL_IDL_GEN_DIR}/${pkg}/msg)
  set(pkg_outputs)
  set(pkg_idl_rel)
  foreach(idl IN LISTS pkg_idl)
    get_filename_component(name ${idl} NAME_WE)
    list(APPEND pkg_outputs ${out_dir}/${name}.cxx ${out_dir}/${name}PubSubTypes.cxx
                            ${out_dir}/${name}.h ${out_dir}/${name}PubSubTypes.h)
    list(APPEND msg_sources ${out_dir}/${name}.cxx ${out_dir}/${name}PubSubTypes.cxx)
    list(APPEND msg_headers ${out_dir}/${name}.h)
    list(APPEND pkg_idl_rel ${pkg}/msg/${name}.idl)
  endforeach()
  add_custom_command(
    OUTPUT ${pkg_outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
    COMMAND ${FASTDDSGEN} -typeros2 -cs -replace -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${out_dir} ${pkg_idl_rel}
            > ${out_dir}/fastddsgen.log
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    DEPENDS ${KESTREL_ALL_IDL}
    COMMENT "fastddsgen: ${pkg}"
    VERBATIM)
endforeach()

add_library(kestrel_msgs STATIC ${msg_sources})
target_include_directories(kestrel_msgs PUBLIC ${KESTREL_IDL_GEN_DIR})
target_link_libraries(kestrel_msgs PUBLIC fastcdr fastrtps)
set_target_properties(kestrel_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Generated code: not ours to warn about.
target_compile_options(kestrel_msgs PRIVATE -w)

# The IDL text itself, embedded, so the CLI can print any topic with field names
# (kestrel topic echo) without generated printers.
set(embedded ${KESTREL_IDL_GEN_DIR}/kestrel_idl_sources.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DIDL_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${embedded}
          -P ${CMAKE_SOURCE_DIR}/cmake/EmbedIdl.cmake
  DEPENDS ${KESTREL_ALL_IDL} ${CMAKE_SOURCE_DIR}/cmake/EmbedIdl.cmake
  COMMENT "Embedding IDL sources"
  VERBATIM)
add_library(kestrel_idl_sources STATIC ${embedded})
set_target_properties(kestrel_idl_sources PROPERTIES POSITION_INDEPENDENT_CODE ON)
