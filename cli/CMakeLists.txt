# The `fsg` executable. Subcommands live in cmd_*.cpp; fsg_cli holds them so
# tests can link the same code.
add_library(fsg_cli STATIC
  args.cpp
  command_list.cpp
  common.cpp
  output_file.cpp
  stdout_check.cpp
  graphviz.cpp
  export_view.cpp
  progress.cpp
  repl_input.cpp
  repl_session.cpp
  repl_completion.cpp
  line_editor.cpp
  scene_summary.cpp
  cmd_init_import.cpp
  cmd_export.cpp
  cmd_inspect.cpp
  cmd_validate.cpp
  cmd_label.cpp
  cmd_synth.cpp
  cmd_ingest.cpp
  cmd_query.cpp
  cmd_repl.cpp
  cmd_eval.cpp
  cmd_view.cpp
  cmd_look.cpp
  look_output.cpp
  cmd_mcp.cpp
  cmd_push_pull.cpp
)
target_link_libraries(fsg_cli
  PUBLIC fsg_storage fsg_labels nlohmann_json::nlohmann_json
  PRIVATE fsg_io fsg_ingest fsg_warnings fsg_sim fsg_pipeline fsg_eval fsg_answer_eval fsg_web fsg_planning fsg_mcp)

add_executable(fsg main.cpp)
target_link_libraries(fsg PRIVATE fsg_cli fsg_warnings)
if(TARGET fsg_sanitizer_defaults)
  target_link_libraries(fsg PRIVATE fsg_sanitizer_defaults)
endif()
# `fsg view` serves the page from ../share/fsg/web next to the executable.
add_dependencies(fsg fsg_web_page)
include(GNUInstallDirs)
install(TARGETS fsg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT viewer)

# Query commands (cmd_query.cpp, cmd_repl.cpp): the query library and libedit.
find_path(FSG_LIBEDIT_INCLUDE_DIR editline/readline.h REQUIRED)
find_library(FSG_LIBEDIT_LIB edit REQUIRED)
target_include_directories(fsg_cli SYSTEM PRIVATE ${FSG_LIBEDIT_INCLUDE_DIR})
target_link_libraries(fsg_cli PUBLIC fsg_query_core PRIVATE ${FSG_LIBEDIT_LIB})
