# The shell around the query language: output modes, the REPL (script mode and
# a real terminal), CLI conventions, progress, pictures.
fsg_test(test_shell
  shell/test_text_table.cpp
  shell/test_repl_input.cpp
  shell/test_repl_script.cpp
  shell/test_cli_conventions.cpp
  shell/test_progress.cpp
  shell/test_export_pictures.cpp
  shell/test_show_export.cpp)
target_link_libraries(test_shell PRIVATE fsg_query_core)

# forkpty: the REPL on a pseudo-terminal (Ctrl-C, history across restarts).
fsg_test(test_repl_terminal shell/test_repl_terminal.cpp)
target_link_libraries(test_repl_terminal PRIVATE util)
