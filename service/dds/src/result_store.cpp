#include "seatpan/dds/result_store.hpp"

#include <sqlite3.h>

#include <filesystem>
#include <stdexcept>

#include "seatpan/dds/answer_json.hpp"
#include "seatpan/dds/log.hpp"

namespace seatpan::dds {

namespace {

// One row per (client id, request id): the request id alone is only unique per client. A request accepted
// into the queue has a row with status QUEUED and its job (JSON) before it is queued, so that a restarted
// service resumes it; its final answer replaces that row.
constexpr const char* kCreateTable =
    "CREATE TABLE IF NOT EXISTS answers ("
    " client_id TEXT NOT NULL, request_id TEXT NOT NULL, content_key TEXT NOT NULL,"
    " status TEXT NOT NULL, answer TEXT NOT NULL, created REAL NOT NULL DEFAULT (julianday('now')),"
    " seq INTEGER NOT NULL DEFAULT 0, job TEXT,"
    " PRIMARY KEY (client_id, request_id))";
constexpr const char* kQueued = "QUEUED";

// Resets a prepared statement whatever way the scope is left.
struct Reset {
  sqlite3_stmt* stmt;
  ~Reset() {
    sqlite3_reset(stmt);
    sqlite3_clear_bindings(stmt);
  }
};

void bind_text(sqlite3_stmt* stmt, int index, std::string_view text) {
  // A view of an empty string may have a null data(), which SQLite would store as NULL.
  const char* data = text.data() ? text.data() : "";
  if (const int rc = sqlite3_bind_text(stmt, index, data, static_cast<int>(text.size()), SQLITE_TRANSIENT);
      rc != SQLITE_OK)
    throw std::runtime_error(std::string("result store: cannot bind parameter ") + std::to_string(index) +
                             ": " + sqlite3_errstr(rc));
}

std::string column_text(sqlite3_stmt* stmt, int col) {
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt, col));
  return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt, col))) : std::string();
}

// A stored answer, or nothing when the row does not decode (a damaged or hand-edited row): the caller
// then treats the request as not stored, computes it again and replaces the row.
std::optional<Answer> decode(const std::string& json_text, const std::string& path) {
  try {
    Answer a = answer_from_json(nlohmann::json::parse(json_text));
    a.cached = true;
    return a;
  } catch (const std::exception& e) {
    log_event("warn", "store.bad_row", {{"store", path}, {"reason", e.what()}});
    return std::nullopt;
  }
}

}  // namespace

ResultStore::ResultStore(const std::string& path, std::size_t max_rows) : path_(path), max_rows_(max_rows) {
  if (max_rows_ < 1) throw std::invalid_argument("result store: the row cap must be at least 1");
  std::error_code ec;
  // SQLite would take a 0-byte file for a new, empty database; but a store is never 0 bytes once it was
  // created, so such a file is a truncated store (or a wrong path) and must not start silently empty.
  if (path != ":memory:" && std::filesystem::is_regular_file(path, ec) &&
      std::filesystem::file_size(path, ec) == 0)
    throw std::runtime_error(
        "result store '" + path +
        "' is an empty (0-byte) file, not a store: restore it from a backup, or delete it "
        "to start with an empty store");
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX,
                      nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw std::runtime_error("result store '" + path + "': cannot open: " + why);
  }
  try {
    // SQLite opens a file it may not write read-only without an error; every answer would then fail.
    if (sqlite3_db_readonly(db_, "main") == 1)
      throw std::runtime_error("result store '" + path_ +
                               "' is read-only for this process: give it write access (the file and its "
                               "folder, for the -wal and -shm files) or choose another --store");
    sqlite3_busy_timeout(db_, 5000);
    if (const std::string why = damage(); !why.empty())
      throw StoreDamaged("result store '" + path_ + "' is damaged (" + why + ")");
    // The write lock is taken too: a file that cannot be written is found now, not at the first answer.
    exec("BEGIN IMMEDIATE");
    exec("ROLLBACK");
    // WAL + NORMAL: a commit survives the service being killed (not a power loss) without an fsync per
    // request. The busy timeout lets a second reader (tests) look at the file while the service runs.
    exec("PRAGMA journal_mode=WAL");
    exec("PRAGMA synchronous=NORMAL");
    migrate_v1();
    exec(kCreateTable);
    exec("CREATE INDEX IF NOT EXISTS answers_ok_content ON answers(content_key) WHERE status = 'OK'");
    const auto prepare = [&](const char* sql, sqlite3_stmt** stmt) {
      if (sqlite3_prepare_v2(db_, sql, -1, stmt, nullptr) != SQLITE_OK)
        throw std::runtime_error("result store '" + path_ + "': " + sqlite3_errmsg(db_));
    };
    prepare(
        "SELECT content_key, answer, rowid FROM answers"
        " WHERE client_id = ?1 AND request_id = ?2 AND status != 'QUEUED'",
        &find_request_);
    prepare("SELECT answer, rowid FROM answers WHERE content_key = ?1 AND status = 'OK' LIMIT 1",
            &find_content_);
    // A final answer replaces the request's QUEUED row, never an earlier final answer.
    prepare(
        "INSERT INTO answers(client_id, request_id, content_key, status, answer) VALUES (?1, ?2, ?3, ?4, ?5)"
        " ON CONFLICT(client_id, request_id) DO UPDATE SET status = excluded.status, answer = "
        "excluded.answer,"
        " job = NULL WHERE answers.status = 'QUEUED'",
        &insert_);
    prepare(
        "INSERT INTO answers(client_id, request_id, content_key, status, answer, seq, job)"
        " VALUES (?1, ?2, ?3, 'QUEUED', '', ?4, ?5)",
        &insert_pending_);
    prepare("DELETE FROM answers WHERE client_id = ?1 AND request_id = ?2 AND status = 'QUEUED'",
            &drop_pending_);
    rows_ = count_rows();
    evict();  // a smaller cap than the store was written with
  } catch (...) {
    close();
    throw;
  }
}

ResultStore::~ResultStore() { close(); }

void ResultStore::close() {
  sqlite3_finalize(find_request_);
  sqlite3_finalize(find_content_);
  sqlite3_finalize(insert_);
  sqlite3_finalize(insert_pending_);
  sqlite3_finalize(drop_pending_);
  find_request_ = find_content_ = insert_ = insert_pending_ = drop_pending_ = nullptr;
  sqlite3_close(db_);
  db_ = nullptr;
}

void ResultStore::exec(const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : sqlite3_errmsg(db_);
    sqlite3_free(err);
    throw std::runtime_error("result store '" + path_ + "': " + why + " (in: " + sql + ")");
  }
}

std::string ResultStore::damage() {
  // Damage is what SQLite reports as corruption (or a file that is not a database at all); any other
  // failure (locked, I/O, out of memory) is an error to report, never a reason to set the file aside.
  const auto damaged = [&] {
    const int rc = sqlite3_errcode(db_);
    return rc == SQLITE_CORRUPT || rc == SQLITE_NOTADB;
  };
  // Reading the schema first: a garbled first page fails here ("file is not a database").
  if (sqlite3_exec(db_, "SELECT COUNT(*) FROM sqlite_schema", nullptr, nullptr, nullptr) != SQLITE_OK) {
    if (damaged()) return sqlite3_errmsg(db_);
    throw std::runtime_error("result store '" + path_ + "': " + sqlite3_errmsg(db_));
  }
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db_, "PRAGMA integrity_check(8)", -1, &stmt, nullptr) != SQLITE_OK) {
    if (damaged()) return sqlite3_errmsg(db_);
    throw std::runtime_error("result store '" + path_ + "': " + sqlite3_errmsg(db_));
  }
  std::string report;
  int rc;
  while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) {
    const std::string line = column_text(stmt, 0);
    if (line != "ok") report += (report.empty() ? "" : "; ") + line;
  }
  const bool step_damaged = rc != SQLITE_DONE && damaged();
  const std::string step_error = rc != SQLITE_DONE ? sqlite3_errmsg(db_) : "";
  sqlite3_finalize(stmt);
  if (step_damaged) return step_error;
  if (!step_error.empty()) throw std::runtime_error("result store '" + path_ + "': " + step_error);
  return report.empty() ? "" : "integrity_check: " + report;
}

void ResultStore::migrate_v1() {
  // Stores written before answers were keyed by (client id, request id) have request_id as the primary
  // key; their rows move to the new table under the client id they were stored with.
  sqlite3_stmt* stmt = nullptr;
  bool v1 = false;
  if (sqlite3_prepare_v2(db_, "SELECT pk FROM pragma_table_info('answers') WHERE name = 'request_id'", -1,
                         &stmt, nullptr) != SQLITE_OK)
    throw std::runtime_error("result store '" + path_ + "': " + sqlite3_errmsg(db_));
  if (sqlite3_step(stmt) == SQLITE_ROW) v1 = sqlite3_column_int(stmt, 0) == 1;
  sqlite3_finalize(stmt);
  if (!v1) return;
  exec("BEGIN IMMEDIATE");
  try {
    exec("ALTER TABLE answers RENAME TO answers_v1");
    exec("DROP INDEX IF EXISTS answers_ok_content");
    exec(kCreateTable);
    exec(
        "INSERT OR IGNORE INTO answers(client_id, request_id, content_key, status, answer, created)"
        " SELECT client_id, request_id, content_key, status, answer, created FROM answers_v1"
        " WHERE status NOT IN ('INVALID_REQUEST', 'BUSY')");
    exec("DROP TABLE answers_v1");
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

std::optional<StoredAnswer> ResultStore::find_request(std::string_view client_id,
                                                      std::string_view request_id) {
  std::lock_guard lock(mutex_);
  std::optional<StoredAnswer> out;
  sqlite3_int64 bad_row = 0;
  {
    Reset reset{find_request_};
    bind_text(find_request_, 1, client_id);
    bind_text(find_request_, 2, request_id);
    const int rc = sqlite3_step(find_request_);
    if (rc == SQLITE_DONE) return std::nullopt;
    if (rc != SQLITE_ROW) throw std::runtime_error("result store '" + path_ + "': " + sqlite3_errmsg(db_));
    if (auto a = decode(column_text(find_request_, 1), path_))
      out = StoredAnswer{column_text(find_request_, 0), std::move(*a)};
    else
      bad_row = sqlite3_column_int64(find_request_, 2);
  }
  if (bad_row != 0) delete_row(bad_row);
  return out;
}

std::optional<Answer> ResultStore::find_content(std::string_view content_key) {
  std::lock_guard lock(mutex_);
  // A row that does not decode is deleted and the next one tried (bounded: a few at most are bad).
  for (int attempt = 0; attempt < 8; ++attempt) {
    sqlite3_int64 bad_row = 0;
    {
      Reset reset{find_content_};
      bind_text(find_content_, 1, content_key);
      const int rc = sqlite3_step(find_content_);
      if (rc == SQLITE_DONE) return std::nullopt;
      if (rc != SQLITE_ROW) throw std::runtime_error("result store '" + path_ + "': " + sqlite3_errmsg(db_));
      if (auto a = decode(column_text(find_content_, 0), path_)) return a;
      bad_row = sqlite3_column_int64(find_content_, 1);
    }
    delete_row(bad_row);
  }
  return std::nullopt;
}

void ResultStore::delete_row(std::int64_t rowid) {
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db_, "DELETE FROM answers WHERE rowid = ?1", -1, &stmt, nullptr) == SQLITE_OK) {
    sqlite3_bind_int64(stmt, 1, rowid);
    if (sqlite3_step(stmt) == SQLITE_DONE && sqlite3_changes(db_) > 0) --rows_;
  }
  sqlite3_finalize(stmt);
}

void ResultStore::evict() {
  // Oldest first (rowid order is the order requests were accepted or answered), never a QUEUED row: a
  // job in the queue keeps its row until its answer replaces it.
  if (rows_ <= max_rows_) return;
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(
          db_,
          "DELETE FROM answers WHERE rowid IN (SELECT rowid FROM answers WHERE status != 'QUEUED'"
          " ORDER BY rowid LIMIT ?1)",
          -1, &stmt, nullptr) != SQLITE_OK)
    throw std::runtime_error("result store '" + path_ + "': " + sqlite3_errmsg(db_));
  sqlite3_bind_int64(stmt, 1, static_cast<sqlite3_int64>(rows_ - max_rows_));
  const int rc = sqlite3_step(stmt);
  const auto removed = static_cast<std::size_t>(sqlite3_changes(db_));
  sqlite3_finalize(stmt);
  if (rc != SQLITE_DONE) throw std::runtime_error("result store '" + path_ + "': " + sqlite3_errmsg(db_));
  rows_ -= removed;
  evicted_ += removed;
}

bool ResultStore::put(std::string_view client_id, std::string_view request_id, std::string_view content_key,
                      const Answer& a) {
  Answer stored = a;
  stored.cached = false;
  const std::string text = to_json(stored).dump();
  std::lock_guard lock(mutex_);
  Reset reset{insert_};
  bind_text(insert_, 1, client_id);
  bind_text(insert_, 2, request_id);
  bind_text(insert_, 3, content_key);
  bind_text(insert_, 4, status_name(a.status));
  bind_text(insert_, 5, text);
  const sqlite3_int64 last = sqlite3_last_insert_rowid(db_);
  if (sqlite3_step(insert_) != SQLITE_DONE)
    throw std::runtime_error("result store '" + path_ + "': cannot store the answer to request '" +
                             std::string(request_id) + "': " + sqlite3_errmsg(db_));
  const bool changed = sqlite3_changes(db_) > 0;
  if (changed && sqlite3_last_insert_rowid(db_) != last) ++rows_;  // a new row, not a QUEUED one replaced
  evict();
  return changed;
}

void ResultStore::put_pending(std::string_view client_id, std::string_view request_id, std::uint64_t seq,
                              std::string_view content_key, std::string_view job) {
  std::lock_guard lock(mutex_);
  Reset reset{insert_pending_};
  bind_text(insert_pending_, 1, client_id);
  bind_text(insert_pending_, 2, request_id);
  bind_text(insert_pending_, 3, content_key);
  sqlite3_bind_int64(insert_pending_, 4, static_cast<sqlite3_int64>(seq));
  bind_text(insert_pending_, 5, job);
  if (sqlite3_step(insert_pending_) != SQLITE_DONE)
    throw std::runtime_error("result store '" + path_ + "': cannot record request '" +
                             std::string(request_id) + "': " + sqlite3_errmsg(db_));
  ++rows_;
  evict();
}

void ResultStore::drop_pending(std::string_view client_id, std::string_view request_id) {
  std::lock_guard lock(mutex_);
  Reset reset{drop_pending_};
  bind_text(drop_pending_, 1, client_id);
  bind_text(drop_pending_, 2, request_id);
  if (sqlite3_step(drop_pending_) != SQLITE_DONE)
    throw std::runtime_error("result store '" + path_ + "': " + sqlite3_errmsg(db_));
  if (sqlite3_changes(db_) > 0) --rows_;
}

std::vector<PendingRequest> ResultStore::pending() {
  std::lock_guard lock(mutex_);
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db_,
                         "SELECT client_id, request_id, seq, content_key, job FROM answers"
                         " WHERE status = 'QUEUED' ORDER BY rowid",
                         -1, &stmt, nullptr) != SQLITE_OK)
    throw std::runtime_error("result store '" + path_ + "': " + sqlite3_errmsg(db_));
  std::vector<PendingRequest> out;
  int rc;
  while ((rc = sqlite3_step(stmt)) == SQLITE_ROW)
    out.push_back({column_text(stmt, 0), column_text(stmt, 1),
                   static_cast<std::uint64_t>(sqlite3_column_int64(stmt, 2)), column_text(stmt, 3),
                   column_text(stmt, 4)});
  sqlite3_finalize(stmt);
  if (rc != SQLITE_DONE) throw std::runtime_error("result store '" + path_ + "': " + sqlite3_errmsg(db_));
  return out;
}

std::size_t ResultStore::count_rows() {
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT COUNT(*) FROM answers", -1, &stmt, nullptr) != SQLITE_OK)
    throw std::runtime_error("result store '" + path_ + "': " + sqlite3_errmsg(db_));
  std::size_t n = 0;
  if (sqlite3_step(stmt) == SQLITE_ROW) n = static_cast<std::size_t>(sqlite3_column_int64(stmt, 0));
  sqlite3_finalize(stmt);
  return n;
}

std::size_t ResultStore::size() {
  std::lock_guard lock(mutex_);
  return count_rows();
}

std::size_t ResultStore::evicted() {
  std::lock_guard lock(mutex_);
  return evicted_;
}

}  // namespace seatpan::dds
