# lcm_add_types(TARGET <name> TYPES <file.lcm>...)
# Generates C++ headers with lcm-gen into the build tree (never the source tree)
# and makes an INTERFACE library <name> that carries the include path and -llcm.
# Debian's LCM 1.3.1 ships no CMake config, so we find the pieces by hand.
find_program(LCM_GEN_EXECUTABLE lcm-gen REQUIRED)
find_path(LCM_INCLUDE_DIR lcm/lcm-cpp.hpp REQUIRED)
find_library(LCM_LIBRARY lcm REQUIRED)

function(lcm_add_types)
  cmake_parse_arguments(ARG "" "TARGET;PACKAGE" "TYPES" ${ARGN})
  set(out_dir ${CMAKE_BINARY_DIR}/generated/lcmtypes)
  set(headers)
  foreach(lcm_file ${ARG_TYPES})
    get_filename_component(abs ${lcm_file} ABSOLUTE)
    get_filename_component(stem ${lcm_file} NAME_WE)
    set(hpp ${out_dir}/${ARG_PACKAGE}/${stem}.hpp)
    add_custom_command(
      OUTPUT ${hpp}
      COMMAND ${LCM_GEN_EXECUTABLE} -x --cpp-std c++11 --cpp-hpath ${out_dir} ${abs}
      DEPENDS ${abs}
      COMMENT "lcm-gen ${stem}"
      VERBATIM)
    list(APPEND headers ${hpp})
  endforeach()
  add_custom_target(${ARG_TARGET}_gen DEPENDS ${headers})
  add_library(${ARG_TARGET} INTERFACE)
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_gen)
  target_include_directories(${ARG_TARGET} INTERFACE ${out_dir} ${LCM_INCLUDE_DIR})
  target_link_libraries(${ARG_TARGET} INTERFACE ${LCM_LIBRARY})
endfunction()
