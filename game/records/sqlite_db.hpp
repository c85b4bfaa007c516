#pragma once
// A thin RAII layer over SQLite's C API for the records store: one connection (Db), prepared
// statements (Stmt) with typed binds and columns, and every failure turned into an
// InputError that names the database file ("records.sqlite: database is locked"). Nothing
// here knows the records' schema (records_schema.hpp does).
#include <sqlite3.h>

#include <cstdint>
#include <string>
#include <string_view>

#include "core/errors.hpp"

namespace pourlab::records {

/// The database was locked by another process past the busy timeout: worth retrying.
class BusyError : public InputError {
 public:
  using InputError::InputError;
};

class Db {
 public:
  /// Opens `path` with SQLite `flags` (SQLITE_OPEN_READWRITE, ...). Throws InputError.
  Db(const std::string& path, int flags);
  ~Db();
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  sqlite3* handle() const { return db_; }
  const std::string& path() const { return path_; }
  /// Runs SQL with no result rows (may hold several statements).
  void exec(const std::string& sql);
  /// The first column of the first row of a one-value query, as an integer / as text.
  std::int64_t integer(const std::string& sql);
  std::string text(const std::string& sql);
  /// "FILE: what: sqlite's message" as an InputError.
  [[noreturn]] void fail(const std::string& what) const;

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

class Stmt {
 public:
  Stmt(Db& db, const std::string& sql);
  ~Stmt();
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;

  // Binds by 1-based index; they return *this so a row's binds chain.
  Stmt& bind(int i, std::string_view text);
  Stmt& bind(int i, std::int64_t value);
  Stmt& bind(int i, double value);
  Stmt& bind_blob(int i, std::string_view bytes);
  Stmt& bind_null(int i);
  /// Steps once: true while there is a row, false when done. Throws InputError otherwise.
  bool step();
  /// Runs a statement that returns no row (an INSERT), then resets it for the next binds.
  void run();
  void reset();

  std::string column_text(int i) const;   // TEXT or BLOB bytes as they are
  std::int64_t column_int(int i) const;
  double column_double(int i) const;
  bool column_null(int i) const;

 private:
  Db& db_;
  sqlite3_stmt* st_ = nullptr;
};

}  // namespace pourlab::records
