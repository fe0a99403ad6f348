// Python exceptions, one per kind of error, carrying the messages the CLI
// prints (the CLI adds only its "fsg COMMAND: " prefix):
//   fsg.Error          base of all three
//   fsg.QueryError     a malformed query: line, column, hint; str() is the caret text
//   fsg.DatabaseError  the store (missing, not fsg, too new, corrupt, busy, read-only, no such node)
//   fsg.InputError     bad input (frames, detections, configs, arguments); also a ValueError
#pragma once

#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>

namespace fsg::py {

// Thrown by the binding for bad arguments; becomes fsg.InputError.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Creates the exception classes in `m` and translates the C++ exceptions
// (ql::QueryError, StoreError, SequenceError, InputError, std::invalid_argument).
void register_errors(pybind11::module_& m);

}  // namespace fsg::py
