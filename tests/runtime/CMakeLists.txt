file(GLOB LTLC_RUNTIME_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
ltlc_add_test(runtime_tests SOURCES ${LTLC_RUNTIME_TEST_SOURCES} DEPS ltlc::runtime LABELS unit)

# The runtime alone under the embedded flags of generated code (docs/codegen.md), with
# every template instantiated for float and double, at C++17 and C++20.
set(LTLC_RUNTIME_STRICT_FLAGS -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror
    -fno-exceptions -fno-rtti)
foreach(std IN ITEMS 17 20)
  add_library(runtime_strict_cxx${std} OBJECT strict_instantiation.cpp)
  target_link_libraries(runtime_strict_cxx${std} PRIVATE ltlc::runtime)
  set_target_properties(runtime_strict_cxx${std} PROPERTIES CXX_STANDARD ${std})
  target_compile_options(runtime_strict_cxx${std} PRIVATE ${LTLC_RUNTIME_STRICT_FLAGS})
  add_dependencies(runtime_tests runtime_strict_cxx${std})
endforeach()
