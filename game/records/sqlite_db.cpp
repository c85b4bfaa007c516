#include "records/sqlite_db.hpp"

#include "core/errors.hpp"
#include "core/text_quote.hpp"

namespace pourlab::records {

Db::Db(const std::string& path, int flags) : path_(path) {
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError(at(quote(path, 200), "cannot open the records database: " + why));
  }
  sqlite3_extended_result_codes(db_, 1);
}

Db::~Db() { sqlite3_close(db_); }

namespace {

// SQLite's words for a damaged file, said plainly.
std::string plain(int code, const char* message) {
  if (code == SQLITE_CORRUPT || code == SQLITE_NOTADB) return std::string("the file is corrupt (") + message + ")";
  return message;
}

}  // namespace

void Db::fail(const std::string& what) const {
  const int code = sqlite3_errcode(db_) & 0xff;
  const std::string msg = at(quote(path_, 200), what + ": " + plain(code, sqlite3_errmsg(db_)));
  if (code == SQLITE_BUSY || code == SQLITE_LOCKED) throw BusyError(msg);
  throw InputError(msg);
}

void Db::exec(const std::string& sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    sqlite3_free(err);  // the same text as sqlite3_errmsg, which fail() reads
    fail("cannot read or write it");
  }
}

std::int64_t Db::integer(const std::string& sql) {
  Stmt s(*this, sql);
  return s.step() ? s.column_int(0) : 0;
}

std::string Db::text(const std::string& sql) {
  Stmt s(*this, sql);
  return s.step() ? s.column_text(0) : std::string();
}

Stmt::Stmt(Db& db, const std::string& sql) : db_(db) {
  if (sqlite3_prepare_v2(db.handle(), sql.c_str(), static_cast<int>(sql.size()), &st_, nullptr) != SQLITE_OK)
    db.fail("cannot read it as a records database");
}

Stmt::~Stmt() { sqlite3_finalize(st_); }

Stmt& Stmt::bind(int i, std::string_view text) {
  if (sqlite3_bind_text(st_, i, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT) != SQLITE_OK)
    db_.fail("bind");
  return *this;
}
Stmt& Stmt::bind(int i, std::int64_t value) {
  if (sqlite3_bind_int64(st_, i, value) != SQLITE_OK) db_.fail("bind");
  return *this;
}
Stmt& Stmt::bind(int i, double value) {
  if (sqlite3_bind_double(st_, i, value) != SQLITE_OK) db_.fail("bind");
  return *this;
}
Stmt& Stmt::bind_blob(int i, std::string_view bytes) {
  if (sqlite3_bind_blob64(st_, i, bytes.data(), bytes.size(), SQLITE_TRANSIENT) != SQLITE_OK) db_.fail("bind");
  return *this;
}
Stmt& Stmt::bind_null(int i) {
  if (sqlite3_bind_null(st_, i) != SQLITE_OK) db_.fail("bind");
  return *this;
}

bool Stmt::step() {
  const int rc = sqlite3_step(st_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  db_.fail("cannot read or write it");
}

void Stmt::run() {
  while (step()) {
  }
  reset();
}

void Stmt::reset() {
  sqlite3_reset(st_);
  sqlite3_clear_bindings(st_);
}

std::string Stmt::column_text(int i) const {
  const void* p = sqlite3_column_blob(st_, i);
  const int n = sqlite3_column_bytes(st_, i);
  return p ? std::string(static_cast<const char*>(p), static_cast<std::size_t>(n)) : std::string();
}
std::int64_t Stmt::column_int(int i) const { return sqlite3_column_int64(st_, i); }
double Stmt::column_double(int i) const { return sqlite3_column_double(st_, i); }
bool Stmt::column_null(int i) const { return sqlite3_column_type(st_, i) == SQLITE_NULL; }

}  // namespace pourlab::records
