# fsg_web: the `fsg view` server (cpp-httplib) over the store and the query
# library, and the page it serves (page/ + three.js from Debian's libjs-three).
# Why these two: web/README.md.
include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
# Debian's libcpp-httplib-dev is a compiled library whose header must be used
# with the flags it was built with (TLS, zlib, brotli): take them from pkg-config.
pkg_check_modules(FSG_HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib>=0.11)

add_library(fsg_web STATIC
  server.cpp
  readers.cpp
  query_slots.cpp
  static_files.cpp
  api_error.cpp
  json_model.cpp
  api_scenes.cpp
  api_node.cpp
  api_query.cpp
  api_look.cpp
  query_params.cpp
)
target_include_directories(fsg_web PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsg_web
  PUBLIC fsg_storage fsg_query_core nlohmann_json::nlohmann_json
  PRIVATE fsg_planning PkgConfig::FSG_HTTPLIB Threads::Threads fsg_io fsg_warnings)

# ---- the page: copied into the build tree with the layout it is installed in ----
# <prefix>/bin/fsg finds it at <prefix>/share/fsg/web; build/cli/fsg at build/share/fsg/web.
set(FSG_THREE_DIR /usr/share/javascript/three CACHE PATH "Debian's libjs-three (three.js r111)")
if(NOT EXISTS ${FSG_THREE_DIR}/build/three.module.js OR
   NOT EXISTS ${FSG_THREE_DIR}/examples/jsm/controls/OrbitControls.js)
  message(FATAL_ERROR "three.js not found in ${FSG_THREE_DIR}: run scripts/install-deps.sh (libjs-three)")
endif()
set(FSG_WEB_BUILD_DIR ${PROJECT_BINARY_DIR}/share/fsg/web CACHE INTERNAL "")

file(GLOB_RECURSE FSG_PAGE_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/page
  ${CMAKE_CURRENT_SOURCE_DIR}/page/*)
set(FSG_WEB_COPIES)
foreach(rel ${FSG_PAGE_FILES})
  set(out ${FSG_WEB_BUILD_DIR}/${rel})
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/page/${rel} ${out}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page/${rel} VERBATIM)
  list(APPEND FSG_WEB_COPIES ${out})
endforeach()
# three.js keeps its own relative layout: OrbitControls imports ../../../build/three.module.js.
foreach(rel build/three.module.js examples/jsm/controls/OrbitControls.js)
  set(out ${FSG_WEB_BUILD_DIR}/vendor/three/${rel})
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E copy ${FSG_THREE_DIR}/${rel} ${out}
    DEPENDS ${FSG_THREE_DIR}/${rel} VERBATIM)
  list(APPEND FSG_WEB_COPIES ${out})
endforeach()
add_custom_target(fsg_web_page ALL DEPENDS ${FSG_WEB_COPIES})

install(DIRECTORY ${FSG_WEB_BUILD_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fsg/web COMPONENT viewer)
