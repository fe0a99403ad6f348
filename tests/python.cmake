# The Python module's pytest suites (python/tests/), run by ctest.
if(TARGET fsg_python)
  include(${PROJECT_SOURCE_DIR}/python/tests/python_tests.cmake)
endif()
