// Change detection for readers that keep snapshots (the Python module's query
// engine): SQLite's PRAGMA data_version changes whenever another connection
// commits, and costs no read of the data.
#include "storage/internal/store_impl.h"

namespace fsg {

std::int64_t SqliteBackend::data_version() const {
  return guarded(*impl_, [&] { return impl_->db.query_int64("PRAGMA data_version"); });
}

}  // namespace fsg
