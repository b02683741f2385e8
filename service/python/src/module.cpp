// seatpan._native: the blocking parts of the Python API. The GIL is released while a job solves or a
// reply is awaited; the calling thread wakes every kSlice to hand progress to the Python callback and to
// look for Ctrl-C (PyErr_CheckSignals works on the main thread only, so the waiting is done there and the
// solving on a worker thread). Jobs and answers cross as JSON text (bridge.hpp); the seatpan package
// turns them into dicts and exceptions.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "bridge.hpp"

namespace py = pybind11;

namespace {

using Clock = std::chrono::steady_clock;
using Seconds = std::chrono::duration<double>;
// How long Ctrl-C may go unnoticed; also the latency of a progress callback.
constexpr Seconds kSlice{0.1};

py::dict to_dict(const seatpan::python::ProgressInfo& p) {
  py::dict d;
  d["evaluations"] = p.evaluations;
  d["max_evaluations"] = p.max_evaluations;
  d["best_angle_deg"] = p.best_angle_deg;
  d["best_objective"] = p.best_objective;
  d["phase"] = p.phase;
  if (!p.request_id.empty()) d["request_id"] = p.request_id;
  return d;
}

// Progress gathered without the GIL (by the solver's or DDS's thread), handed out with it.
class ProgressQueue {
 public:
  seatpan::python::ProgressSink sink(const py::object& callback) {
    if (callback.is_none()) return {};
    return [this](const seatpan::python::ProgressInfo& p) {
      std::lock_guard lock(mutex_);
      items_.push_back(p);
    };
  }
  // Calls `callback` for every queued update, oldest first; needs the GIL. Exceptions propagate.
  void deliver(const py::object& callback) {
    std::vector<seatpan::python::ProgressInfo> items;
    {
      std::lock_guard lock(mutex_);
      items.swap(items_);
    }
    if (callback.is_none()) return;
    for (const auto& p : items) callback(to_dict(p));
  }

 private:
  std::mutex mutex_;
  std::vector<seatpan::python::ProgressInfo> items_;
};

void check_signals() {
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // KeyboardInterrupt, usually
}

// run_job on a worker thread; Ctrl-C or an exception from the callback sets the job's cancel flag, waits
// for the solver to stop at its next check, then propagates.
std::string run_local(const std::string& job_json, const py::object& progress) {
  ProgressQueue queue;
  std::atomic<bool> cancel{false};
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::string answer;
  const auto sink = queue.sink(progress);
  std::thread worker([&] {
    std::string a = seatpan::python::run_local(job_json, sink, &cancel);
    std::lock_guard lock(mutex);
    answer = std::move(a);
    done = true;
    finished.notify_all();
  });
  std::exception_ptr failure;
  for (bool over = false; !over;) {
    {
      py::gil_scoped_release nogil;
      std::unique_lock lock(mutex);
      over = finished.wait_for(lock, kSlice, [&] { return done; });
    }
    try {
      queue.deliver(progress);
      check_signals();
    } catch (...) {
      failure = std::current_exception();
      cancel = true;
      over = true;
    }
  }
  {
    py::gil_scoped_release nogil;
    worker.join();
  }
  if (failure) std::rethrow_exception(failure);
  return answer;
}

// One DDS participant for the seatpan package; a mutex keeps Python threads from sharing it at once.
class Link {
 public:
  Link(std::optional<int> domain, const std::string& client_id, std::optional<std::string> security,
       std::optional<std::string> identity)
      : link_(domain, client_id, std::move(security), std::move(identity)) {}

  std::optional<int> domain() const {
    return link_.domain() < 0 ? std::nullopt : std::optional<int>(link_.domain());
  }
  std::string client_id() const { return link_.client_id(); }

  bool wait_for_service(double timeout_s) {
    const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(Seconds(timeout_s));
    for (;;) {
      const Seconds left = end - Clock::now();
      bool matched = false;
      {
        py::gil_scoped_release nogil;
        std::lock_guard lock(mutex_);
        matched = link_.wait_for_service(std::clamp(left, Seconds(0), kSlice));
      }
      if (matched) return true;
      check_signals();
      if (Clock::now() >= end) return false;
    }
  }

  std::string publish(const std::string& job_json) {
    py::gil_scoped_release nogil;
    std::lock_guard lock(mutex_);
    return link_.publish(job_json);
  }

  // timeout_s: None = no limit (Ctrl-C still stops the wait).
  std::optional<std::string> await_any(const std::vector<std::string>& request_ids,
                                       std::optional<double> timeout_s, const py::object& progress) {
    const std::set<std::string> ids(request_ids.begin(), request_ids.end());
    const auto end = timeout_s
                         ? Clock::now() + std::chrono::duration_cast<Clock::duration>(Seconds(*timeout_s))
                         : Clock::time_point::max();
    ProgressQueue queue;
    const auto sink = queue.sink(progress);
    for (;;) {
      std::optional<std::string> answer;
      {
        py::gil_scoped_release nogil;
        std::lock_guard lock(mutex_);
        const Seconds left = timeout_s ? Seconds(end - Clock::now()) : kSlice;
        answer = link_.await_any(ids, std::clamp(left, Seconds(0), kSlice), sink);
      }
      queue.deliver(progress);
      if (answer) return answer;
      check_signals();
      if (Clock::now() >= end) return std::nullopt;
    }
  }

 private:
  std::mutex mutex_;
  seatpan::python::ServiceLink link_;
};

}  // namespace

PYBIND11_MODULE(_native, m) {
  m.doc() = "seatpan's compiled core; use the seatpan package, not this module";
  m.def("checked_job", &seatpan::python::checked_job, py::arg("job_json"),
        "The job as JSON text with every default filled in; ValueError naming the field if invalid.");
  m.def("run_local", &run_local, py::arg("job_json"), py::arg("progress") = py::none(),
        "Runs a job in this process; returns the answer as JSON text. Ctrl-C cancels it.");
  py::class_<Link>(m, "ServiceLink")
      .def(py::init<std::optional<int>, const std::string&, std::optional<std::string>,
                    std::optional<std::string>>(),
           py::arg("domain") = py::none(), py::arg("client_id") = "", py::arg("security") = py::none(),
           py::arg("identity") = py::none())
      .def_property_readonly("domain", &Link::domain)
      .def_property_readonly("client_id", &Link::client_id)
      .def("wait_for_service", &Link::wait_for_service, py::arg("timeout_s"))
      .def("publish", &Link::publish, py::arg("job_json"))
      .def("await_any", &Link::await_any, py::arg("request_ids"), py::arg("timeout_s") = py::none(),
           py::arg("progress") = py::none());
}
