// The SQLite result store: lookups by request id and by contents, first answer wins, persistence
// across a reopen of the same file.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include <sqlite3.h>

#include "seatpan/dds/answer_json.hpp"
#include "seatpan/dds/result_store.hpp"

namespace {

using seatpan::dds::Answer;
using seatpan::dds::ResultStore;

Answer ok_answer(double angle) {
  Answer a;
  a.status = seatpan_OK;
  a.message = "ok";
  a.result.optimal_angle_deg = angle;
  a.result.objective = 1.25;
  a.result.disc_pressure_max_mpa = std::nan("");  // "not modelled" must survive the store
  a.result.evaluations = {{10.0, 1.5, 1.2, std::nan("")}, {angle, 1.25, 1.1, std::nan("")}};
  a.result.stht = {1.0, 2.0};
  a.result.stht_frequency_hz = {1.0, 5.0};
  return a;
}

std::filesystem::path temp_db() {
  return std::filesystem::temp_directory_path() /
         ("seatpan-store-test-" + std::to_string(getpid()) + ".sqlite");
}

TEST(ResultStore, FindsByRequestAndByContent) {
  ResultStore store(":memory:");
  EXPECT_FALSE(store.find_request("c1", "r1"));
  EXPECT_TRUE(store.put("c1", "r1", "key-a", ok_answer(12.5)));
  const auto by_id = store.find_request("c1", "r1");
  ASSERT_TRUE(by_id);
  EXPECT_EQ(by_id->content_key, "key-a");
  EXPECT_TRUE(by_id->answer.cached);
  EXPECT_EQ(by_id->answer.result.optimal_angle_deg, 12.5);
  ASSERT_EQ(by_id->answer.result.evaluations.size(), 2u);
  EXPECT_TRUE(std::isnan(by_id->answer.result.disc_pressure_max_mpa));
  const auto by_content = store.find_content("key-a");
  ASSERT_TRUE(by_content);
  EXPECT_EQ(by_content->result.optimal_angle_deg, 12.5);
  EXPECT_FALSE(store.find_content("key-b"));
}

TEST(ResultStore, FirstAnswerWins) {
  ResultStore store(":memory:");
  EXPECT_TRUE(store.put("c1", "r1", "key-a", ok_answer(12.5)));
  EXPECT_FALSE(store.put("c1", "r1", "key-a", ok_answer(30.0)));
  EXPECT_EQ(store.find_request("c1", "r1")->answer.result.optimal_angle_deg, 12.5);
  EXPECT_EQ(store.size(), 1u);
}

// A request id is only unique per client: the same id from two clients is two requests.
TEST(ResultStore, RequestIdsAreScopedByClient) {
  ResultStore store(":memory:");
  EXPECT_TRUE(store.put("alice", "r1", "key-a", ok_answer(12.5)));
  EXPECT_FALSE(store.find_request("bob", "r1"));
  EXPECT_TRUE(store.put("bob", "r1", "key-b", ok_answer(30.0)));
  EXPECT_EQ(store.find_request("alice", "r1")->answer.result.optimal_angle_deg, 12.5);
  EXPECT_EQ(store.find_request("bob", "r1")->answer.result.optimal_angle_deg, 30.0);
  EXPECT_EQ(store.size(), 2u);
}

// A store written by a service that keyed answers by request id alone is migrated at open, rows kept.
TEST(ResultStore, MigratesAStoreKeyedByRequestIdAlone) {
  const auto path = temp_db();
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + suffix);
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    const std::string row = seatpan::dds::to_json(ok_answer(17.0)).dump();
    const std::string sql =
        "CREATE TABLE answers (request_id TEXT PRIMARY KEY, client_id TEXT NOT NULL, content_key TEXT NOT "
        "NULL,"
        " status TEXT NOT NULL, answer TEXT NOT NULL, created REAL NOT NULL DEFAULT (julianday('now')));"
        "INSERT INTO answers(request_id, client_id, content_key, status, answer) VALUES ('r1', 'c1', "
        "'key-a', "
        "'OK', '" +
        row + "');";
    ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    sqlite3_close(db);
  }
  {
    ResultStore store(path.string());
    ASSERT_TRUE(store.find_request("c1", "r1"));
    EXPECT_EQ(store.find_request("c1", "r1")->answer.result.optimal_angle_deg, 17.0);
    EXPECT_TRUE(store.find_content("key-a"));
    EXPECT_TRUE(store.put("c2", "r1", "key-b", ok_answer(3.0)));
  }
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + suffix);
}

TEST(ResultStore, OnlyOkAnswersAreReusedForIdenticalContents) {
  ResultStore store(":memory:");
  Answer busy;
  busy.status = seatpan_BUSY;
  busy.message = "queue full";
  store.put("c1", "r1", "key-a", busy);
  EXPECT_FALSE(store.find_content("key-a"));
  EXPECT_EQ(store.find_request("c1", "r1")->answer.status, seatpan_BUSY);  // the id itself keeps its answer
}

TEST(ResultStore, SurvivesReopen) {
  const auto path = temp_db();
  std::filesystem::remove(path);
  {
    ResultStore store(path.string());
    store.put("c1", "r1", "key-a", ok_answer(17.0));
  }
  {
    ResultStore store(path.string());
    ASSERT_TRUE(store.find_request("c1", "r1"));
    EXPECT_EQ(store.find_request("c1", "r1")->answer.result.optimal_angle_deg, 17.0);
  }
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + suffix);
}

TEST(ResultStore, UnopenablePathIsNamed) {
  try {
    ResultStore store("/nonexistent-dir/x.sqlite");
    FAIL() << "opened";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.sqlite"), std::string::npos) << e.what();
  }
}

// A store the service cannot write is refused when it is opened (not at the first answer, long after a
// "ready"). Root may write any file, so the opening is tried by a child that dropped to user "nobody".
TEST(ResultStore, ReadOnlyStoreIsRefusedAtOpen) {
  const auto dir = std::filesystem::temp_directory_path() / ("seatpan-ro-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::filesystem::permissions(dir, std::filesystem::perms::all);
  const auto path = dir / "store.sqlite";
  { ResultStore store(path.string()); }
  chmod(path.c_str(), 0444);
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    if (geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) _exit(4);
    try {
      ResultStore store(path.string());
      _exit(0);
    } catch (const std::exception& e) {
      const std::string why = e.what();
      if (write(fds[1], why.data(), why.size()) < 0) _exit(5);
      _exit(3);
    }
  }
  close(fds[1]);
  std::string why;
  char buf[512];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) why.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3) << "a read-only store was opened without complaint";
  EXPECT_NE(why.find("read-only"), std::string::npos) << why;
  EXPECT_NE(why.find(path.string()), std::string::npos) << why;
}

}  // namespace
