// Text -> typed AST. Throws QueryError (with line, column and a caret) on
// lexical, syntax and statement-level semantic errors (unknown unit, attribute,
// role, edge filter, zero ordinal). The ANTLR parse tree never leaves parse.cpp.
#pragma once

#include "query/ast.h"

#include <string>
#include <vector>

namespace fsg::ql {

ast::Statement parse_statement(const std::string& text);

// The language's keywords (lower case), for completion and hints.
const std::vector<std::string>& keywords();

}  // namespace fsg::ql
