# fsg_grammar: the ANTLR4-generated FSGQL lexer/parser (grammar/generated/,
# checked in; regenerate with scripts/regenerate-grammar.sh). No Java at build time.
find_path(FSG_ANTLR4_INCLUDE_DIR antlr4-runtime.h PATH_SUFFIXES antlr4-runtime REQUIRED)
find_library(FSG_ANTLR4_LIB antlr4-runtime REQUIRED)

add_library(fsg_grammar STATIC
  generated/FSGQLLexer.cpp
  generated/FSGQLParser.cpp
  generated/FSGQLVisitor.cpp
  generated/FSGQLBaseVisitor.cpp
)
target_include_directories(fsg_grammar SYSTEM PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/generated ${FSG_ANTLR4_INCLUDE_DIR})
target_link_libraries(fsg_grammar PUBLIC ${FSG_ANTLR4_LIB})
# Generated code: not ours to make warning-clean.
target_compile_options(fsg_grammar PRIVATE -w)
