# FindBuDDy: Debian's libbdd-dev (BuDDy 2.4) ships no CMake or pkg-config file.
# Defines the imported target BuDDy::BuDDy.  It links the shared library,
# or the static archive (BuDDy_STATIC_LIBRARY, when present) into targets
# whose LTLC_LINK_STATIC property is true (the `ltlc` executable: start-up
# time, see cli/CMakeLists.txt).
find_path(BuDDy_INCLUDE_DIR NAMES bdd.h)
find_library(BuDDy_LIBRARY NAMES bdd)
find_library(BuDDy_STATIC_LIBRARY NAMES libbdd.a)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(BuDDy REQUIRED_VARS BuDDy_LIBRARY BuDDy_INCLUDE_DIR)
if(BuDDy_FOUND AND NOT TARGET BuDDy::BuDDy)
  add_library(BuDDy::BuDDy INTERFACE IMPORTED)
  if(BuDDy_STATIC_LIBRARY)
    set(_bdd_link
        "$<IF:$<BOOL:$<TARGET_PROPERTY:LTLC_LINK_STATIC>>,${BuDDy_STATIC_LIBRARY},${BuDDy_LIBRARY}>")
  else()
    set(_bdd_link "${BuDDy_LIBRARY}")
  endif()
  set_target_properties(BuDDy::BuDDy PROPERTIES
      INTERFACE_LINK_LIBRARIES "${_bdd_link}"
      INTERFACE_INCLUDE_DIRECTORIES "${BuDDy_INCLUDE_DIR}")
endif()
mark_as_advanced(BuDDy_INCLUDE_DIR BuDDy_LIBRARY BuDDy_STATIC_LIBRARY)
