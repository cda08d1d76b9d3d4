# ltlc_generate(TARGET <target> SPEC <file.ltlc> [NAMESPACE <ns>] [OUT_DIR <dir>]
#               [LTLC_EXECUTABLE <path>] [OPTIONS <extra codegen options>...])
#
# Generates the header-only controller of a spec at build time with
# `ltlc codegen` and makes it available to <target> (created as an INTERFACE
# library if it does not exist). The header is regenerated when the spec or the
# ltlc executable changes. When cross-compiling, point LTLC_EXECUTABLE (cache
# variable or argument) at a host ltlc.
set(LTLC_EXECUTABLE "" CACHE FILEPATH "ltlc executable used by ltlc_generate (host binary)")

function(ltlc_generate)
  cmake_parse_arguments(ARG "" "TARGET;SPEC;NAMESPACE;OUT_DIR;LTLC_EXECUTABLE" "OPTIONS" ${ARGN})
  if(NOT ARG_TARGET OR NOT ARG_SPEC)
    message(FATAL_ERROR "ltlc_generate: TARGET and SPEC are required")
  endif()
  get_filename_component(spec "${ARG_SPEC}" ABSOLUTE)
  get_filename_component(stem "${spec}" NAME_WE)
  if(NOT ARG_OUT_DIR)
    set(ARG_OUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/ltlc_generated/${ARG_TARGET}")
  endif()
  set(exe "${ARG_LTLC_EXECUTABLE}")
  if(NOT exe)
    set(exe "${LTLC_EXECUTABLE}")
  endif()
  if(NOT exe)
    if(CMAKE_CROSSCOMPILING)
      find_program(LTLC_HOST_EXECUTABLE ltlc REQUIRED)
      set(exe "${LTLC_HOST_EXECUTABLE}")
    elseif(TARGET ltlc::ltlc)
      set(exe "$<TARGET_FILE:ltlc::ltlc>")
    elseif(TARGET ltlc)
      set(exe "$<TARGET_FILE:ltlc>")
    else()
      find_program(LTLC_HOST_EXECUTABLE ltlc REQUIRED)
      set(exe "${LTLC_HOST_EXECUTABLE}")
    endif()
  endif()
  set(ns_args)
  if(ARG_NAMESPACE)
    set(ns_args --namespace ${ARG_NAMESPACE})
  endif()
  set(header "${ARG_OUT_DIR}/${stem}_controller.h")
  add_custom_command(
    OUTPUT "${header}"
    COMMAND "${exe}" codegen "${spec}" -o "${ARG_OUT_DIR}" ${ns_args} ${ARG_OPTIONS}
    DEPENDS "${spec}" ${exe}
    COMMENT "ltlc: generating the controller of ${stem}"
    VERBATIM)
  add_custom_target(${ARG_TARGET}_ltlc_generate DEPENDS "${header}")
  if(NOT TARGET ${ARG_TARGET})
    add_library(${ARG_TARGET} INTERFACE)
  endif()
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_ltlc_generate)
  get_target_property(type ${ARG_TARGET} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${ARG_TARGET} INTERFACE "${ARG_OUT_DIR}")
  else()
    target_include_directories(${ARG_TARGET} PUBLIC "${ARG_OUT_DIR}")
  endif()
endfunction()
