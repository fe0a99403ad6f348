# The Python module `fsg` (pybind11) over the same libraries as the CLI: the
# query engine (fsg_query_core), the store (fsg_storage) and the online ingest
# (fsg_pipeline). The built module lands in ${CMAKE_BINARY_DIR}/python, so
#   PYTHONPATH=build/python python3 -c "import fsg"
# works after the build, and `cmake --install` puts it in Debian's
# dist-packages for the install prefix (/usr/local/lib/python3.11/dist-packages
# by default), which Debian's python3 has on sys.path.
#
# The target interpreter is Debian's /usr/bin/python3 (python3-numpy,
# python3-pytest, python3-open3d live there); a pyenv or conda python that is
# first on PATH is NOT used unless -DPython_EXECUTABLE=... says so.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the fsg module is built for")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(FSG_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "Where the built fsg module lives")

pybind11_add_module(fsg_python MODULE
  src/module.cpp
  src/errors.cpp
  src/model.cpp
  src/results.cpp
  src/database.cpp
  src/frame_input.cpp
  src/ingest.cpp
  src/image_files.cpp
  src/interop.cpp
)
set_target_properties(fsg_python PROPERTIES
  OUTPUT_NAME fsg
  LIBRARY_OUTPUT_DIRECTORY ${FSG_PYTHON_DIR})
target_include_directories(fsg_python PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(fsg_python PRIVATE FSG_VERSION="${PROJECT_VERSION}")
# GCC 12 flags pybind11's own Eigen caster (pybind11/eigen/matrix.h, inlined
# into our TU) with a false -Wmaybe-uninitialized; the warning is not ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/ingest.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
target_link_libraries(fsg_python PRIVATE
  fsg_query_core fsg_storage fsg_pipeline fsg_planning fsg_ingest fsg_io nlohmann_json::nlohmann_json fsg_warnings)

# Type stubs beside the module, so editors complete from the build tree too.
add_custom_command(TARGET fsg_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/fsg.pyi ${FSG_PYTHON_DIR}/fsg.pyi)

# Install into the interpreter's platform site directory, relative to the
# install prefix. Debian's scheme ("posix_local") maps the system prefix to
# /usr/local/lib/python3.11/dist-packages, which is on its sys.path; other
# pythons give lib/python3.X/site-packages.
execute_process(
  COMMAND ${Python_EXECUTABLE} -c "import sysconfig; p = sysconfig.get_path('platlib', vars={'platbase': '@P@', 'base': '@P@'}); print(p.replace('@P@/local/', '').replace('@P@/', ''))"
  OUTPUT_VARIABLE FSG_PYTHON_SITE_REL OUTPUT_STRIP_TRAILING_WHITESPACE)
set(FSG_PYTHON_INSTALL_DIR "${FSG_PYTHON_SITE_REL}" CACHE PATH "Install folder of the fsg Python module, relative to the prefix")
install(TARGETS fsg_python LIBRARY DESTINATION ${FSG_PYTHON_INSTALL_DIR} COMPONENT python)
install(FILES fsg.pyi DESTINATION ${FSG_PYTHON_INSTALL_DIR} COMPONENT python)

# Its tests (pytest, run by ctest) are registered by tests/python.cmake.
