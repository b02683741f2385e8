// Faults of the result store are contained: a damaged file is set aside at start (the service runs on a
// fresh store and reports it), a row that does not decode is recomputed and replaced, a 0-byte file is
// refused with a clear reason; invalid requests never reach the store, and the store has a row cap.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>

#include <fstream>

#include "seatpan/dds/client.hpp"
#include "service_fixture.hpp"

namespace seatpan::itest {

namespace {

using namespace std::chrono_literals;

// Runs `sql` on the store file from outside the service; returns the first column of the first row.
std::string sql_on(const std::filesystem::path& db, const std::string& sql) {
  sqlite3* h = nullptr;
  std::string out;
  if (sqlite3_open(db.c_str(), &h) == SQLITE_OK) {
    sqlite3_busy_timeout(h, 5000);
    sqlite3_exec(
        h, sql.c_str(),
        [](void* o, int n, char** v, char**) {
          if (n > 0 && v[0] && static_cast<std::string*>(o)->empty()) *static_cast<std::string*>(o) = v[0];
          return 0;
        },
        &out, nullptr);
  }
  sqlite3_close(h);
  return out;
}

}  // namespace

TEST_F(ServiceTest, DamagedStoreIsSetAsideAndTheServiceKeepsAnswering) {
  start_service();
  for (int i = 0; i < 4; ++i)
    ASSERT_EQ(request({"--model", "lumped7", "--range", "0," + std::to_string(20 + i)}).exit_code, 0);
  kill_service(SIGTERM);
  ASSERT_EQ(wait_service(20s), 0);
  ASSERT_GE(std::filesystem::file_size(store_path()), 4u * 4096);
  {
    // Two garbled pages (SQLite's default page size is 4096 bytes; page 1 holds the schema).
    std::fstream f(store_path(), std::ios::in | std::ios::out | std::ios::binary);
    const std::string junk(2 * 4096, '\xA5');
    f.seekp(4096);
    f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
  }
  start_service();
  EXPECT_EQ(log_lines({"store.damaged"}).size(), 1u);
  const Command c = request({"--model", "lumped7", "--range", "0,20", "--json"});
  EXPECT_EQ(c.exit_code, 0) << c.out;
  EXPECT_NE(c.out.find("\"OK\""), std::string::npos) << c.out;
}

TEST_F(ServiceTest, UndecodableStoredRowIsRecomputedAndReplaced) {
  start_service();
  const std::vector<std::string> args = {"--model", "kim4",        "--range",    "5,35",  "--request-id",
                                         "row-1",   "--client-id", "row-client", "--json"};
  const Command first = request(args);
  ASSERT_EQ(first.exit_code, 0) << first.out;
  kill_service(SIGTERM);
  ASSERT_EQ(wait_service(20s), 0);
  sql_on(store_path(), "UPDATE answers SET answer = '{\"status\": \"OK\", \"mess'");
  start_service();
  // The same request id, and identical contents under a new id: both recomputed, both OK.
  const Command again = request(args);
  EXPECT_EQ(again.exit_code, 0) << again.out;
  auto renamed = args;
  renamed[5] = "row-2";
  const Command other = request(renamed);
  EXPECT_EQ(other.exit_code, 0) << other.out;
  EXPECT_NE(again.out.find("\"cached\":false"), std::string::npos) << again.out;
  // The replacement decodes: a third ask is answered from the store.
  const Command third = request(args);
  EXPECT_EQ(third.exit_code, 0) << third.out;
  EXPECT_NE(third.out.find("\"cached\":true"), std::string::npos) << third.out;
}

TEST_F(ServiceTest, ZeroByteStoreIsRefusedAtStart) {
  std::ofstream(store_path()).close();
  ASSERT_EQ(std::filesystem::file_size(store_path()), 0u);
  EXPECT_EQ(run_service_to_exit({}, 20s), 1);
  const auto fatal = log_lines({"\"fatal\""});
  ASSERT_EQ(fatal.size(), 1u);
  EXPECT_NE(fatal[0].find("0-byte"), std::string::npos) << fatal[0];
}

TEST_F(ServiceTest, InvalidRequestsAreNotStored) {
  start_service();
  const Command bad = request({"--model", "lumped7", "--points", "1", "--request-id", "bad-1"});
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_EQ(sql_on(store_path(), "SELECT COUNT(*) FROM answers"), "0");
  // And a re-sent invalid request gets its own reason, not the first one's.
  const Command bad2 = request({"--model", "lumped7", "--maxeval", "0", "--request-id", "bad-1", "--json"});
  EXPECT_EQ(bad2.exit_code, 2) << bad2.out;
  EXPECT_NE(bad2.out.find("'maxeval'"), std::string::npos) << bad2.out;
}

TEST_F(ServiceTest, StoreKeepsAtMostItsRowCapOldestEvictedFirst) {
  start_service({"--store-max-rows", "3"});
  for (int i = 0; i < 6; ++i) {
    const Command c = request({"--model", "lumped7", "--range", "0," + std::to_string(20 + i), "--request-id",
                               "cap-" + std::to_string(i)});
    ASSERT_EQ(c.exit_code, 0) << c.out;
  }
  EXPECT_EQ(sql_on(store_path(), "SELECT COUNT(*) FROM answers"), "3");
  EXPECT_EQ(
      sql_on(store_path(), "SELECT COUNT(*) FROM answers WHERE request_id IN ('cap-3','cap-4','cap-5')"),
      "3");
}

}  // namespace seatpan::itest
