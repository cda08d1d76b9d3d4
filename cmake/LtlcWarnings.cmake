# ltlc_set_warnings(<target>): the project's warning policy for its own code.
function(ltlc_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
                         -Wnon-virtual-dtor -Wimplicit-fallthrough)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 at -O2/-O3 reports -Wmaybe-uninitialized false positives from
    # inlined nlohmann-json and Eigen code; uninitialised reads are caught by
    # the ASan/UBSan preset and valgrind instead.
    # Likewise -Wrestrict inside libstdc++'s std::string (GCC bug 105329).
    target_compile_options(${target} PRIVATE -Wshadow=local -Wno-maybe-uninitialized
                           -Wno-restrict)
  endif()
  if(LTLC_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# ltlc_add_library(<name> SOURCES ... DEPS ...): one library per folder, alias ltlc::<name>.
function(ltlc_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(ltlc_${name} STATIC ${ARG_SOURCES})
  add_library(ltlc::${name} ALIAS ltlc_${name})
  target_include_directories(ltlc_${name} PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
      $<INSTALL_INTERFACE:include/ltlc>)
  target_link_libraries(ltlc_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(ltlc_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON
                        EXPORT_NAME ${name})
  ltlc_set_warnings(ltlc_${name})
endfunction()
