// The `fsg` Python module: functional scene graphs from Python, over the same
// libraries as the `fsg` CLI (docs/python.md).
#include "python/src/database.h"
#include "python/src/errors.h"
#include "python/src/model.h"
#include "python/src/results.h"

#include "storage/store.h"

namespace fsg::py {
void register_ingest(pybind11::module_& m);
void register_images(pybind11::module_& m);
void register_interop(pybind11::module_& m);
}  // namespace fsg::py

PYBIND11_MODULE(fsg, m) {
  m.doc() =
      "fsg: hierarchical functional 3D scene graphs (objects <- carriers <- units) stored in SQLite and "
      "queried with FSGQL.\n\n"
      "    db = fsg.open('kitchen.fsg')\n"
      "    for row in db.query('handle <- drawer[2] <- cabinet near kettle'):\n"
      "        print(row.label, row.centroid, row.confidence)\n\n"
      "Online ingest: fsg.IngestSession(db, intrinsics, up, scene=...).feed(...). Errors: fsg.QueryError, "
      "fsg.DatabaseError, fsg.InputError (all fsg.Error).";
  m.attr("__version__") = FSG_VERSION;
  m.attr("schema_version") = fsg::Store::code_schema_version();
  fsg::py::register_errors(m);
  fsg::py::register_model(m);
  fsg::py::register_results(m);
  fsg::py::register_database(m);
  fsg::py::register_ingest(m);
  fsg::py::register_images(m);
  fsg::py::register_interop(m);
}
