# Docs that run: every README.md / docs/*.md with a block marked runnable
# (```console doctest, ```sh doctest; convention in docs/README.md) is one
# test, DocTest.<file>, run against the fresh build. Blocks that need ../shared
# skip visibly without it; a file whose every block skipped reports "skipped".
find_package(Python3 COMPONENTS Interpreter)
file(GLOB FSG_DOC_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/*.md)
foreach(doc ${FSG_DOC_FILES})
  # Re-configure when a doc changes, so a newly marked file gets its test.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${doc})
  file(STRINGS ${doc} marks REGEX "^```[a-z]+ .*doctest")
  if(NOT marks)
    continue()
  endif()
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${doc})
  if(Python3_Interpreter_FOUND)
    add_test(NAME DocTest.${rel}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_doc_blocks.py ${doc}
              --fsg $<TARGET_FILE:fsg> --source ${PROJECT_SOURCE_DIR} --shared ${FSG_SHARED_DIR})
  else()
    add_test(NAME DocTest.${rel} COMMAND sh -c "echo 'SKIP: python3 is not installed (scripts/install-deps.sh)'; exit 77")
  endif()
  set_tests_properties(DocTest.${rel} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
endforeach()

# The runner's own test: rotted examples fail and say which block and why.
if(Python3_Interpreter_FOUND)
  add_test(NAME DocTestRunner
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_run_doc_blocks.py $<TARGET_FILE:fsg> ${PROJECT_SOURCE_DIR})
  set_tests_properties(DocTestRunner PROPERTIES TIMEOUT 600)
endif()
