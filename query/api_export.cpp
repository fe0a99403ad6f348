// fsg_query (the shared library) is fsg_query_core linked whole; this file
// only gives the target a source of its own.
#include "fsg/query.h"
