#include "service_fixture.hpp"

#include <fcntl.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <functional>
#include <thread>

namespace seatpan::itest {

namespace {

// In a forked child: replaces it with argv, or exits 127 (the shell's "command not found").
[[noreturn]] void exec_or_exit(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  execv(args[0], args.data());
  _exit(127);
}

// Reads fd to its end (EOF, or EIO on a pty master whose child side closed), reaps pid, closes fd.
Command collect(int fd, pid_t pid) {
  Command c;
  char buf[4096];
  for (ssize_t n; (n = read(fd, buf, sizeof buf)) > 0;) c.out.append(buf, static_cast<std::size_t>(n));
  close(fd);
  int status = 0;
  waitpid(pid, &status, 0);
  c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  return c;
}

// fork + exec with stdout to `out_fd` (or the log), stderr to `err_path`, stdin from /dev/null: a child
// that kept the test's pipes would make ctest wait for it (software-notes §5.2).
pid_t spawn(const std::vector<std::string>& argv, int out_fd, const std::filesystem::path& err_path) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int in = open("/dev/null", O_RDONLY);
    const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    dup2(in, 0);
    dup2(out_fd >= 0 ? out_fd : err, 1);
    dup2(err, 2);
    exec_or_exit(argv);
  }
  return pid;
}

}  // namespace

app::JobSpec cheap_spec(double lo, double hi) {
  app::JobSpec s;
  s.model = app::Model::lumped7;
  s.angle_min_deg = lo;
  s.angle_max_deg = hi;
  s.weight_stht = 1.0;
  s.weight_pressure = 1.0;
  s.excitation = {0.1, 0.5, 20.0, 100};
  return s;
}

void ServiceTest::SetUp() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name = std::string(info->test_suite_name()) + "." + info->name();
  domain_ = 50 + static_cast<int>(std::hash<std::string>{}(name) % 150);
  dir_ = std::filesystem::temp_directory_path() / ("seatpan-itest-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir_);
  std::filesystem::create_directories(dir_);
  // Inherited by the service and every client process; read by Cyclone when a domain is created.
  setenv("CYCLONEDDS_URI", "file://" SEATPAN_LOOPBACK_XML, 1);
  setenv("SEATPAN_DDS_TAG", ("itest-" + std::to_string(getpid())).c_str(), 1);
  unsetenv("SEATPAN_DOMAIN");
}

void ServiceTest::TearDown() {
  if (service_pid_ > 0) {
    kill(service_pid_, SIGKILL);
    waitpid(service_pid_, nullptr, 0);
    service_pid_ = -1;
  }
  if (!HasFailure())
    std::filesystem::remove_all(dir_);
  else
    std::fprintf(stderr, "test files kept in %s\n", dir_.c_str());
}

void ServiceTest::spawn_service(const std::vector<std::string>& extra) {
  ASSERT_LT(service_pid_, 0) << "a service is already running";
  log_ = dir_ / ("service-" + std::to_string(++runs_) + ".log");
  std::vector<std::string> argv = {SEATPAN_SERVICE_EXE, "--domain", std::to_string(domain_), "--service-id",
                                   "itest-" + std::to_string(runs_)};
  if (pass_store_) argv.insert(argv.end(), {"--store", store_path().string()});
  argv.insert(argv.end(), extra.begin(), extra.end());
  service_pid_ = spawn(argv, -1, log_);
  ASSERT_GT(service_pid_, 0);
}

int ServiceTest::run_service_to_exit(const std::vector<std::string>& extra, std::chrono::seconds limit) {
  spawn_service(extra);
  return wait_service(limit);
}

void ServiceTest::start_service(const std::vector<std::string>& extra) {
  spawn_service(extra);
  if (HasFatalFailure()) return;
  const bool ready = wait_for_log({"\"event\":\"ready\""}, 1, std::chrono::seconds(10));
  ASSERT_TRUE(ready) << "seatpan-service did not log 'ready' within 10 s; log " << log_;
}

void ServiceTest::kill_service(int signal) { ASSERT_EQ(kill(service_pid_, signal), 0); }

int ServiceTest::wait_service(std::chrono::seconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  int status = 0;
  while (std::chrono::steady_clock::now() < end) {
    if (waitpid(service_pid_, &status, WNOHANG) == service_pid_) {
      service_pid_ = -1;
      return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ADD_FAILURE() << "seatpan-service did not exit within " << limit.count() << " s";
  return -1000;
}

std::vector<std::string> ServiceTest::request_argv(const std::vector<std::string>& args,
                                                   int timeout_s) const {
  std::vector<std::string> argv = {
      "/usr/bin/timeout",     "-s", "KILL", std::to_string(timeout_s), SEATPAN_REQUEST_EXE, "--domain",
      std::to_string(domain_)};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

Command ServiceTest::request(const std::vector<std::string>& args, int timeout_s) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  const pid_t pid = spawn(request_argv(args, timeout_s), fds[1], dir_ / "requests.err");
  close(fds[1]);
  return collect(fds[0], pid);
}

Command ServiceTest::run(const std::vector<std::string>& argv, int timeout_s) {
  std::vector<std::string> bounded = {"/usr/bin/timeout", "-s", "KILL", std::to_string(timeout_s)};
  bounded.insert(bounded.end(), argv.begin(), argv.end());
  int fds[2];
  if (pipe(fds) != 0) return {};
  const pid_t pid = spawn(bounded, fds[1], dir_ / "requests.err");
  close(fds[1]);
  return collect(fds[0], pid);
}

Command ServiceTest::request_on_terminal(const std::vector<std::string>& args, int timeout_s) {
  const auto argv = request_argv(args, timeout_s);
  int master = -1;
  const pid_t pid = forkpty(&master, nullptr, nullptr, nullptr);
  if (pid < 0) return {};
  if (pid == 0) exec_or_exit(argv);
  return collect(master, pid);
}

std::vector<std::string> ServiceTest::log_lines(const std::vector<std::string>& needles) const {
  std::vector<std::string> out;
  std::ifstream in(log_);
  for (std::string line; std::getline(in, line);) {
    bool all = true;
    for (const auto& n : needles) all = all && line.find(n) != std::string::npos;
    if (all) out.push_back(line);
  }
  return out;
}

bool ServiceTest::wait_for_log(const std::vector<std::string>& needles, std::size_t count,
                               std::chrono::seconds limit) const {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (log_lines(needles).size() >= count) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

long ServiceTest::service_rss_kib() const {
  std::ifstream in("/proc/" + std::to_string(service_pid_) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

}  // namespace seatpan::itest
