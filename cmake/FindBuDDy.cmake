# FindBuDDy: Debian's libbdd-dev (BuDDy 2.4) ships no CMake or pkg-config file.
# Defines the imported target BuDDy::BuDDy.
find_path(BuDDy_INCLUDE_DIR NAMES bdd.h)
find_library(BuDDy_LIBRARY NAMES bdd)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(BuDDy REQUIRED_VARS BuDDy_LIBRARY BuDDy_INCLUDE_DIR)
if(BuDDy_FOUND AND NOT TARGET BuDDy::BuDDy)
  add_library(BuDDy::BuDDy UNKNOWN IMPORTED)
  set_target_properties(BuDDy::BuDDy PROPERTIES
      IMPORTED_LOCATION "${BuDDy_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${BuDDy_INCLUDE_DIR}")
endif()
mark_as_advanced(BuDDy_INCLUDE_DIR BuDDy_LIBRARY)
