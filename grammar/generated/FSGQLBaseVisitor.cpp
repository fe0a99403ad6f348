
// Generated from FSGQL.g4 by ANTLR 4.7.2


#include "FSGQLBaseVisitor.h"


using namespace fsgql;

