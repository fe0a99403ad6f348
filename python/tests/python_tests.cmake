# pytest suites of the Python module, one ctest each, with Debian's python3
# (the interpreter the module is built for) and the built module first on
# sys.path. Tests that need ../shared/ skip, visibly, when it is absent.
set(FSG_PYTEST_ENV
  "PYTHONPATH=${FSG_PYTHON_DIR}"
  "PYTHONDONTWRITEBYTECODE=1"
  "FSG_BINARY=$<TARGET_FILE:fsg>"
  "FSG_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "FSG_SHARED_DIR=${FSG_SHARED_DIR}"
  "FSG_BUILD_DIR=${CMAKE_BINARY_DIR}"
  "FSG_PYTHON_INSTALL_DIR=${FSG_PYTHON_INSTALL_DIR}")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/python)
foreach(suite query_parity ingest errors arrays examples stubs install results_api networkx look)
  add_test(NAME Python.${suite}
    COMMAND ${Python_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider
            ${PROJECT_SOURCE_DIR}/python/tests/test_${suite}.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/python)
  set_tests_properties(Python.${suite} PROPERTIES ENVIRONMENT "${FSG_PYTEST_ENV}" TIMEOUT 600
                       SKIP_REGULAR_EXPRESSION "\n[0-9]+ skipped in ")  # every test of the suite skipped
endforeach()
