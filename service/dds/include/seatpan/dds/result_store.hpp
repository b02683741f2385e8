#pragma once
// The embedded result store (SQLite): every final answer by (client id, request id), so that a repeated
// request is answered again with exactly the same result, also after a restart, and identical contents
// under a new id can reuse a computed result. A request id means nothing without its client id: two
// clients may use the same one. Thread-safe (one connection behind a mutex).
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "seatpan/dds/answer.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace seatpan::dds {

// A request accepted into the queue and not yet answered (see put_pending).
struct PendingRequest {
  std::string client_id, request_id;
  std::uint64_t seq = 0;
  std::string content_key, job;  // job: app::to_json(JobSpec)
};

struct StoredAnswer {
  std::string content_key;  // of the request that produced it
  Answer answer;            // cached = true
};

// The file is damaged (SQLite reports corruption at open, or integrity_check fails).
struct StoreDamaged : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr std::size_t kDefaultStoreRows = 20000;

class ResultStore {
 public:
  // `path` is a file (created if missing) or ":memory:". At most `max_rows` rows are kept: beyond, the
  // oldest answers are evicted. Throws StoreDamaged for a damaged file, std::runtime_error naming the
  // path and what to do for a 0-byte or read-only file or any other failure.
  explicit ResultStore(const std::string& path, std::size_t max_rows = kDefaultStoreRows);
  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;
  ~ResultStore();

  // The final answer to a request (a QUEUED row is not one).
  std::optional<StoredAnswer> find_request(std::string_view client_id, std::string_view request_id);
  // An OK answer computed for identical contents, if any.
  std::optional<Answer> find_content(std::string_view content_key);
  // Keeps the first answer stored under a (client id, request id): a request is never answered
  // differently. Returns false if an answer was already stored for it.
  bool put(std::string_view client_id, std::string_view request_id, std::string_view content_key,
           const Answer& a);
  // Records an accepted request before it is queued: committed (durable against a kill of the service)
  // when this returns. Its final answer (put) replaces the row; drop_pending removes it unanswered.
  void put_pending(std::string_view client_id, std::string_view request_id, std::uint64_t seq,
                   std::string_view content_key, std::string_view job);
  void drop_pending(std::string_view client_id, std::string_view request_id);
  // Every accepted request without a final answer, oldest first (resumed by a restarted service).
  std::vector<PendingRequest> pending();
  std::size_t size();
  std::size_t evicted();  // rows evicted by the cap since the store was opened

 private:
  void exec(const char* sql);
  std::string damage();  // what is damaged, empty if nothing
  void migrate_v1();
  std::size_t count_rows();
  void delete_row(std::int64_t rowid);
  void evict();
  void close();
  std::string path_;
  std::size_t max_rows_;
  std::size_t rows_ = 0, evicted_ = 0;
  std::mutex mutex_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* find_request_ = nullptr;
  sqlite3_stmt* find_content_ = nullptr;
  sqlite3_stmt* insert_ = nullptr;
  sqlite3_stmt* insert_pending_ = nullptr;
  sqlite3_stmt* drop_pending_ = nullptr;
};

}  // namespace seatpan::dds
