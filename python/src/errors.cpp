#include "python/src/errors.h"
#include "io/printable.h"

#include "ingest/sequence/sequence_reader.h"
#include "query/errors.h"
#include "storage/store.h"

namespace fsg::py {
namespace {

namespace pyb = pybind11;

// Owned for the life of the interpreter (module globals hold them too).
PyObject* g_error = nullptr;
PyObject* g_query_error = nullptr;
PyObject* g_database_error = nullptr;
PyObject* g_input_error = nullptr;

const char* kind_name(StoreError::Kind k) {
  using K = StoreError::Kind;
  switch (k) {
    case K::Io: return "io";
    case K::NotFsg: return "not_fsg";
    case K::TooNew: return "too_new";
    case K::Corrupt: return "corrupt";
    case K::NotFound: return "not_found";
    case K::Invalid: return "invalid";
    case K::Busy: return "busy";
    case K::ReadOnly: return "read_only";
  }
  return "io";
}

// Raises `type(message)` with extra attributes set on the instance.
void raise(PyObject* type, const std::string& message, const pyb::dict& attributes) {
  // Escaped as the CLI's messages are: a traceback prints it to a terminal.
  pyb::object instance = pyb::reinterpret_borrow<pyb::object>(type)(io::printable(message));
  for (auto item : attributes) pyb::setattr(instance, item.first, item.second);
  PyErr_SetObject(type, instance.ptr());
}

void raise_query(const ql::QueryError& e) {
  pyb::dict a;
  a["message"] = e.message();
  a["hint"] = e.hint().empty() ? pyb::none() : pyb::object(pyb::str(e.hint()));
  a["line"] = e.has_position() ? pyb::object(pyb::int_(e.span().line)) : pyb::none();
  a["column"] = e.has_position() ? pyb::object(pyb::int_(e.span().column)) : pyb::none();
  raise(g_query_error, e.what(), a);
}

PyObject* new_class(pyb::module_& m, const char* name, const char* doc, PyObject* bases) {
  const std::string full = std::string("fsg.") + name;
  PyObject* cls = PyErr_NewExceptionWithDoc(full.c_str(), doc, bases, nullptr);
  if (!cls) throw pyb::error_already_set();
  m.add_object(name, pyb::reinterpret_borrow<pyb::object>(cls));
  return cls;
}

}  // namespace

void register_errors(pyb::module_& m) {
  g_error = new_class(m, "Error", "Base class of the errors fsg raises.", PyExc_Exception);
  g_query_error = new_class(m, "QueryError",
                            "A malformed FSGQL statement. str(e) is the CLI's message: 'line L, column C: "
                            "MESSAGE (HINT)' then the query line with a caret under the offending token. "
                            "Attributes: message, hint (or None), line and column (1-based; None when the "
                            "error has no position, e.g. an ambiguous scene).",
                            g_error);
  g_database_error = new_class(m, "DatabaseError",
                               "The database could not be opened or read (missing, not an fsg database, newer "
                               "schema, corrupt, busy, read-only, no such node or scene). Attribute kind: 'io', "
                               "'not_fsg', 'too_new', 'corrupt', 'not_found', 'invalid', 'busy' or 'read_only'.",
                               g_error);
  PyObject* input_bases = PyTuple_Pack(2, g_error, PyExc_ValueError);
  g_input_error = new_class(m, "InputError",
                            "Bad input: a frame, detection, pose, image, configuration or argument. The "
                            "message names the field, as the sequence readers do.",
                            input_bases);
  Py_DECREF(input_bases);

  pyb::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ql::QueryError& e) {
      if (e.kind() == ql::QueryError::Kind::Store) {
        pyb::dict a;
        a["kind"] = "io";
        raise(g_database_error, e.what(), a);
      } else {
        raise_query(e);
      }
    } catch (const StoreError& e) {
      pyb::dict a;
      a["kind"] = kind_name(e.kind());
      raise(g_database_error, e.what(), a);
    } catch (const SequenceError& e) {
      raise(g_input_error, e.what(), pyb::dict());
    } catch (const InputError& e) {
      raise(g_input_error, e.what(), pyb::dict());
    } catch (const std::invalid_argument& e) {
      raise(g_input_error, e.what(), pyb::dict());
    }
  });
}

}  // namespace fsg::py
