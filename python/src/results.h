// fsg.Result, fsg.Row, fsg.PathStep, fsg.StepEdge: the query library's typed
// result (fsg/query.h) seen from Python, with the same names as the keys of
// `fsg query --json` (query/format.cpp), so a row reads like its JSON.
//
// Rows are not copied into Python objects up front: a Row is a view of the
// C++ row inside its Result (kept alive by it); centroids and boxes are
// read-only (3,) float64 arrays over the C++ vectors.
//
// A field added to ql::Row or ql::PathStep is one more def_readonly line in
// results.cpp (the parity test against `fsg query --json` fails until it is).
#pragma once

#include "fsg/query.h"

#include <nlohmann/json_fwd.hpp>
#include <pybind11/pybind11.h>

namespace fsg::py {

// A JSON document as Python values, through the json module: the keys and
// numbers exactly those of the CLI's --json (its doubles round-trip).
pybind11::object python_of(const nlohmann::json& j);

// Row.to_dict(): the row's object in `fsg query --json`, as Python values.
pybind11::object row_dict(const ql::Row& row);

void register_results(pybind11::module_& m);

}  // namespace fsg::py
