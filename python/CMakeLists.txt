# The Python module `ltlc` (docs/python.md): a package python/ltlc/ around the pybind11
# extension `_ltlc`, which wraps the pipeline library (not the command line).  In the
# build tree the package is assembled in ${CMAKE_CURRENT_BINARY_DIR} (PYTHONPATH=that
# folder); `cmake --install` puts it into LTLC_PYTHON_INSTALL_DIR under the prefix.
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.6 CONFIG REQUIRED)

file(GLOB LTLC_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation or stripping (the libraries are built without LTO,
# and two cores are better spent elsewhere); symbols are hidden by hand below.
pybind11_add_module(ltlc_python MODULE NO_EXTRAS ${LTLC_PYTHON_SOURCES})
set_target_properties(ltlc_python PROPERTIES
    OUTPUT_NAME _ltlc
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ltlc
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(ltlc_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(ltlc_python PRIVATE ltlc::pipeline nlohmann_json::nlohmann_json)
target_compile_definitions(ltlc_python PRIVATE LTLC_VERSION_STRING="${PROJECT_VERSION}")
ltlc_set_warnings(ltlc_python)

# The pure-Python part of the package and its type stubs, copied next to the extension.
set(LTLC_PYTHON_FILES __init__.py _ltlc.pyi py.typed)
set(LTLC_PYTHON_COPIES)
foreach(f IN LISTS LTLC_PYTHON_FILES)
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/ltlc/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/ltlc/${f}
            ${CMAKE_CURRENT_BINARY_DIR}/ltlc/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ltlc/${f}
    VERBATIM)
  list(APPEND LTLC_PYTHON_COPIES ${CMAKE_CURRENT_BINARY_DIR}/ltlc/${f})
endforeach()
add_custom_target(ltlc_python_files ALL DEPENDS ${LTLC_PYTHON_COPIES})
add_dependencies(ltlc_python ltlc_python_files)

# Where `cmake --install` puts the package, relative to the prefix: Debian's interpreter
# reads lib/python3/dist-packages under /usr and lib/python3.X/dist-packages under
# /usr/local; elsewhere the scheme of the interpreter (site-packages) is used.
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
    "import sysconfig, sys, os
prefix = sys.argv[1]
if 'deb_system' in sysconfig.get_scheme_names():
    print('lib/python3/dist-packages' if os.path.normpath(prefix) == '/usr'
          else 'lib/python%d.%d/dist-packages' % sys.version_info[:2])
else:
    p = sysconfig.get_path('platlib', 'posix_prefix', vars={'base': '/', 'platbase': '/'})
    print(os.path.relpath(p, '/'))"
    ${CMAKE_INSTALL_PREFIX}
  OUTPUT_VARIABLE LTLC_PYTHON_DEFAULT_INSTALL_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
set(LTLC_PYTHON_INSTALL_DIR ${LTLC_PYTHON_DEFAULT_INSTALL_DIR} CACHE STRING
    "Install folder of the Python package ltlc, relative to the prefix")
install(TARGETS ltlc_python LIBRARY DESTINATION ${LTLC_PYTHON_INSTALL_DIR}/ltlc)
install(FILES ${LTLC_PYTHON_COPIES} DESTINATION ${LTLC_PYTHON_INSTALL_DIR}/ltlc)
