// How the Python module calls a job: on its own thread with the GIL released, so that other
// Python threads run meanwhile, while the calling thread wakes every tenth of a second to hand
// the job's progress to the Python callback (on the calling thread; of a run, the latest report
// of each phase)
// and to check for Ctrl-C. A callback that returns False, raises, or a KeyboardInterrupt
// requests the job's stop token: the job stops after its current batch of steps and cleans up
// as the command line does on SIGINT, and the call then raises repose.Stopped, the callback's
// exception or KeyboardInterrupt.
#pragma once

#include <pybind11/pybind11.h>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "jobs/progress.hpp"
#include "pile/stop_token.hpp"

namespace repose::python {

namespace py = pybind11;

class JobCall {
 public:
  explicit JobCall(py::object progress) : progress_(std::move(progress)) {}
  JobCall(const JobCall&) = delete;
  JobCall& operator=(const JobCall&) = delete;

  const StopToken* stop() const { return &stop_; }

  // The job's progress callback: queues the report for the calling thread.
  ProgressCallback reporter() {
    if (progress_.is_none()) return {};
    return [this](const Progress& p) {
      std::lock_guard<std::mutex> lock(mutex_);
      // A run's reports within a phase replace each other; each phase and each finished run
      // of a job of many arrive.
      if (p.job == "run" && !queue_.empty() && queue_.back().job == "run" &&
          queue_.back().phase == p.phase)
        queue_.back() = p;
      else
        queue_.push_back(p);
    };
  }

  // Wires a job's spec to this call: its progress to the callback, its stop to Ctrl-C and to
  // a callback that returns False. Every job wants both.
  template <class Spec>
  void attach(Spec& spec) {
    spec.progress = reporter();
    spec.stop = stop();
  }

  // Runs job() (which must not touch Python objects) and returns its result.
  template <class Job>
  auto operator()(Job&& job) -> decltype(job()) {
    using Result = decltype(job());
    std::optional<Result> result;
    std::exception_ptr error;
    bool done = false;
    std::thread worker([&] {
      try {
        result.emplace(job());
      } catch (...) {
        error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex_);
      done = true;
      wake_.notify_all();
    });
    for (bool finished = false; !finished;) {
      {
        py::gil_scoped_release release;
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait_for(lock, std::chrono::milliseconds(100), [&] { return done; });
        finished = done;
      }
      if (PyErr_CheckSignals() != 0) hold(py::error_already_set(), SIGINT);
      deliver();
    }
    worker.join();
    if (pending_) throw std::move(*pending_);
    if (error) std::rethrow_exception(error);
    return std::move(*result);
  }

 private:
  // The first Python exception (a KeyboardInterrupt, the callback's) is raised at the end.
  void hold(py::error_already_set&& e, int signal) {
    if (!pending_) pending_.emplace(std::move(e));
    stop_.request(signal);
  }

  void deliver() {
    std::deque<Progress> reports;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      reports.swap(queue_);
    }
    for (const Progress& p : reports) {
      if (pending_ || stop_.requested()) return;  // stopping: no more reports
      try {
        const py::object answer = progress_(p);
        if (answer.ptr() == Py_False) stop_.request(kStopByCaller);
      } catch (py::error_already_set& e) {
        hold(std::move(e), kStopByCaller);
      }
    }
  }

  py::object progress_;
  StopToken stop_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Progress> queue_;
  std::optional<py::error_already_set> pending_;
};

}  // namespace repose::python
