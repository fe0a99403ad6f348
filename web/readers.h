// Read-only handles on the database, one per request thread at a time.
//
// A Store call reads the database as it is now; a query Connection answers from
// a snapshot of a scene, so a reader refreshes that snapshot when the database
// has changed since it was taken (an ingest committed a batch).
#pragma once

#include "fsg/query.h"
#include "storage/store.h"

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace fsg::web {

// A token that changes whenever a commit reaches the database, the same for
// every reader of the pool (the page may ask any of them). A file: the
// modification times (ns) and sizes of DB and DB-wal, two stat calls (PRAGMA
// data_version is a number of each connection's own, so readers would
// disagree); a change without new data only makes the page fetch again. A
// server (`db_path` a postgresql:// address): "pg:" and its data version
// counter, read through `store`, which every committed write moves on and
// nothing else does (Store::data_version(), one query).
std::string database_version(const std::string& db_path, const Store& store);

struct Reader {
  Store store;
  ql::Connection queries;
  std::string version;  // database_version() when the query snapshot was taken
};

class ReaderPool {
 public:
  // Opens one reader to check the database; throws std::runtime_error when it
  // cannot be opened read-only (missing, not fsg, older schema, corrupt).
  explicit ReaderPool(std::string db_path);

  class Lease {
   public:
    Lease(ReaderPool& pool, std::unique_ptr<Reader> reader) : pool_(pool), reader_(std::move(reader)) {}
    ~Lease();
    Lease(Lease&&) = default;
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    Reader& operator*() const { return *reader_; }
    Reader* operator->() const { return reader_.get(); }

   private:
    ReaderPool& pool_;
    std::unique_ptr<Reader> reader_;
  };

  // A reader whose query snapshot is not older than the database's last commit.
  Lease acquire();
  const std::string& path() const { return path_; }

 private:
  std::unique_ptr<Reader> open_reader() const;
  void give_back(std::unique_ptr<Reader> reader);

  std::string path_;
  std::mutex mu_;
  std::vector<std::unique_ptr<Reader>> idle_;
};

}  // namespace fsg::web
