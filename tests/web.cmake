# The viewer (`fsg view`, web/): server tests over HTTP, and the real-browser test.
fsg_test(test_web web/viewer_fixture.cpp web/test_web_endpoints.cpp web/test_web_sessions.cpp web/test_web_limits.cpp
  web/test_web_look.cpp)
target_link_libraries(test_web PRIVATE fsg_web fsg_planning PkgConfig::FSG_HTTPLIB)
target_compile_definitions(test_web PRIVATE
  FSG_WEB_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/web-example"
  FSG_THREE_DIR="${FSG_THREE_DIR}"
  FSG_WEB_ASSETS_DIR="${FSG_WEB_BUILD_DIR}"
  FSG_BUILD_DIR="${PROJECT_BINARY_DIR}"
  FSG_CMAKE_COMMAND="${CMAKE_COMMAND}")
add_dependencies(test_web fsg_web_page)
# /api/look and /api/version on the PostgreSQL backend: the built-store tests
# again on the test server (tests/store_backends.cmake's cluster fixture; they
# skip without it).
gtest_discover_tests(test_web TEST_PREFIX "pg." TEST_FILTER "WebLookBuilt.*:LookOverHandles.*:WebVersion.*" DISCOVERY_TIMEOUT 120
  PROPERTIES ENVIRONMENT FSG_TEST_BACKEND=postgres ${FSG_PG_TEST_PROPERTIES})

# Headless Debian chromium driven by puppeteer-core (tests/web/browser, npm ci by
# scripts/install-deps.sh). Skips (exit 77) when chromium is absent. Also writes
# build/tests/viewer.png, the screenshot in web/README.md.
find_program(FSG_NODE node)
if(FSG_NODE)
  add_test(NAME web_browser
    COMMAND ${FSG_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/web/browser/viewer.test.mjs
      --fsg $<TARGET_FILE:fsg> --source ${PROJECT_SOURCE_DIR} --out ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(web_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
  # Without chromium the test says so and exits 77 (ctest's "skipped").
  add_test(NAME web_browser_skips_without_chromium
    COMMAND bash -c "out=$(\"$0\" \"$1\" --fsg /nonexistent --source /nonexistent --out /tmp --chromium /nonexistent/chromium); code=$?; echo \"$out\"; [ $code -eq 77 ] && [[ $out == 'SKIP: no chromium at /nonexistent/chromium'* ]]"
      ${FSG_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/web/browser/viewer.test.mjs)
else()
  message(STATUS "node not found: the viewer's browser test is not added (scripts/install-deps.sh installs it)")
endif()
