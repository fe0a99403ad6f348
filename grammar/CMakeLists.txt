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
# clang rejects one header of Debian's ANTLR 4.9 runtime (InterpreterDataReader.h,
# unused here): with clang, compile against a copy of the umbrella header without it.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  file(READ ${FSG_ANTLR4_INCLUDE_DIR}/antlr4-runtime.h FSG_ANTLR_UMBRELLA)
  string(REGEX REPLACE "#include \"misc/InterpreterDataReader.h\"\n" "" FSG_ANTLR_UMBRELLA "${FSG_ANTLR_UMBRELLA}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/antlr-shim/antlr4-runtime.h "${FSG_ANTLR_UMBRELLA}")
  target_include_directories(fsg_grammar SYSTEM BEFORE PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/antlr-shim)
endif()
target_include_directories(fsg_grammar SYSTEM PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/generated ${FSG_ANTLR4_INCLUDE_DIR})
target_link_libraries(fsg_grammar PUBLIC ${FSG_ANTLR4_LIB})
# Generated code: not ours to make warning-clean.
target_compile_options(fsg_grammar PRIVATE -w)
