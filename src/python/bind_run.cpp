// repose.run(), repose.run_many(), repose.replicates() and the RunResult they return.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>

#include "dem/errors.hpp"
#include "io/option_text.hpp"
#include "io/run_folder.hpp"
#include "jobs/replicates_job.hpp"
#include "jobs/run_job.hpp"
#include "measure/image/bell_compare.hpp"
#include "python/bindings.hpp"
#include "python/call_job.hpp"
#include "python/json_python.hpp"
#include "python/py_scenario.hpp"
#include "python/run_data.hpp"
#include "study/parallel_runs.hpp"

namespace repose::python {
namespace {

// The angle of a run, as result.json's "angle" holds it (the same doubles).
struct AngleView {
  double mean = NAN, sem = NAN, std = NAN, four_mean = NAN, cone = NAN;
  py::list directions;  // dicts: name, angle (deg, NaN when invalid), valid, bins
};

AngleView angle_of(const PileMeasurement& m) {
  AngleView a;
  a.mean = m.angle_mean;
  a.sem = m.angle_sem;
  a.std = m.angle_std;
  a.four_mean = m.four_mean;
  a.cone = m.cone_angle_deg;
  for (const DirectionProfile& d : m.directions) {
    py::dict x;
    x["name"] = d.name;
    x["angle"] = d.valid ? d.angle_deg : NAN;
    x["valid"] = d.valid;
    x["bins"] = d.bins_used;
    a.directions.append(x);
  }
  return a;
}

// A read-only NumPy view of `data` that keeps `owner` alive.
template <class T>
py::array view(const py::object& owner, const T* data, std::vector<py::ssize_t> shape) {
  py::array a = py::array_t<T>(shape, data, owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

std::vector<std::string> overrides_with_seed(const PyScenario& s, const py::object& seed) {
  std::vector<std::string> o = s.overrides;
  if (!seed.is_none()) o.push_back("seed=" + std::string(py::str(seed)));
  return o;
}

std::optional<std::string> optional_path(const py::object& o) {
  if (o.is_none()) return std::nullopt;
  return py::str(o).cast<std::string>();
}

// The runs' scenarios, each checked (and so refused with its message) before any runs.
std::vector<Scenario> scenarios_of(const py::iterable& list) {
  std::vector<Scenario> out;
  for (const auto& s : list) out.push_back(s.cast<const PyScenario&>().checked());
  return out;
}

}  // namespace

std::shared_ptr<RunData> run_data(PileResult&& pile, nlohmann::json&& result,
                                  std::vector<std::string>&& warnings, std::string folder) {
  auto d = std::make_shared<RunData>();
  d->pile = std::move(pile);
  d->result = std::move(result);
  d->warnings = std::move(warnings);
  d->folder = std::move(folder);
  const Particles& p = d->pile.final_state;
  const int n = p.size();
  std::vector<int> row_of_id(n);
  for (int i = 0; i < n; ++i) row_of_id[p.id[i]] = i;
  d->position.reserve(3 * n);
  d->velocity.reserve(3 * n);
  d->spin.reserve(3 * n);
  for (int i : row_of_id) {
    for (const Vec3* v : {&p.position[i], &p.velocity[i], &p.omega[i]}) {
      std::vector<double>& to = v == &p.position[i]   ? d->position
                                : v == &p.velocity[i] ? d->velocity
                                                      : d->spin;
      to.insert(to.end(), {v->x, v->y, v->z});
    }
    d->radius.push_back(p.radius[i]);
    d->material.push_back(p.material[i]);
    d->frozen.push_back(p.frozen[i]);
  }
  return d;
}

py::object run_result(std::shared_ptr<RunData> data) {
  return py::cast(std::move(data));
}

void bind_run(py::module_& m) {
  py::class_<Progress>(m, "Progress", "How far a call is; what its progress callback receives.")
      .def_readonly("job", &Progress::job, "run, runs, replicates, sweep, speed-study, calibrate")
      .def_readonly("message", &Progress::message, "a line for a log: what just happened")
      .def_readonly("done", &Progress::done, "runs finished (failed included)")
      .def_readonly("total", &Progress::total, "runs in all (0 for one run)")
      .def_readonly("failed", &Progress::failed)
      .def_readonly("eta_seconds", &Progress::eta_seconds)
      .def_readonly("phase", &Progress::phase, "one run: fill, settle, lift, final, ...")
      .def_readonly("time", &Progress::time, "one run: s simulated")
      .def_readonly("phase_time", &Progress::phase_time)
      .def_readonly("phase_limit", &Progress::phase_limit)
      .def_readonly("moving", &Progress::moving)
      .def_readonly("max_speed", &Progress::max_speed)
      .def_readonly("steps_per_second", &Progress::steps_per_second)
      .def("__repr__", [](const Progress& p) {
        return "<repose.Progress " + p.job + (p.phase.empty() ? "" : " " + p.phase) + " " +
               std::to_string(p.done) + "/" + std::to_string(p.total) + ">";
      });

  py::class_<AngleView>(m, "Angle", "The angle of repose of one pile, in degrees.")
      .def_readonly("mean", &AngleView::mean, "mean over every direction (result.json's)")
      .def_readonly("sem", &AngleView::sem, "standard error over the eight named directions")
      .def_readonly("std", &AngleView::std, "standard deviation over the named directions")
      .def_readonly("four_mean", &AngleView::four_mean, "mean of +x, -x, +y, -y (the study's)")
      .def_readonly("cone", &AngleView::cone, "the fitted cone's angle")
      .def_readonly("directions", &AngleView::directions)
      .def("__repr__", [](const AngleView& a) {
        return "<repose.Angle " + std::to_string(a.mean) + " deg, sem " + std::to_string(a.sem) +
               ">";
      });

  py::class_<RunData, std::shared_ptr<RunData>>(m, "RunResult",
                                                "One finished pile test (as `repose run`).")
      .def_property_readonly("angle", [](const RunData& d) { return angle_of(d.pile.measurement); })
      .def_property_readonly(
          "result", [](const RunData& d) { return to_python(d.result); },
          "result.json as a dict (written or not)")
      .def_property_readonly("image", [](const RunData& d) { return to_python(d.result["image"]); })
      .def_property_readonly(
          "bell_a",
          [](const RunData& d) {
            try {
              return bell_from_result_json(d.result, "the run").a;
            } catch (const InputError&) {
              return static_cast<double>(NAN);
            }
          },
          "the Gaussian bell's height a in mm (NaN without silhouettes)")
      .def_property_readonly(
          "bell_c",
          [](const RunData& d) {
            try {
              return bell_from_result_json(d.result, "the run").c;
            } catch (const InputError&) {
              return static_cast<double>(NAN);
            }
          },
          "the bell's width c in mm")
      .def_property_readonly("phases",
                             [](const RunData& d) { return to_python(d.result["phases"]); })
      .def_property_readonly("warnings", [](const RunData& d) { return d.warnings; })
      .def_property_readonly("folder",
                             [](const RunData& d) {
                               return d.folder.empty() ? py::object(py::none())
                                                       : py::object(py::str(d.folder));
                             })
      .def_property_readonly("height", [](const RunData& d) { return d.pile.measurement.height; })
      .def_property_readonly("base_radius",
                             [](const RunData& d) { return d.pile.measurement.base_radius; })
      .def_property_readonly("materials", [](const RunData& d) { return d.pile.material_names; })
      .def_property_readonly(
          "scenario",
          [](const RunData& d) {
            PyScenario s;
            s.given = "<result>";
            s.source = {toml_text_of_tables(scenario_to_json(d.pile.scenario), "<result>"),
                        "<result>"};
            s.parse();
            return s;
          },
          "the scenario the run ran, every key resolved (result.json's)")
      .def_property_readonly("steps", [](const RunData& d) { return d.pile.steps; })
      .def_property_readonly("wall_seconds", [](const RunData& d) { return d.pile.wall_seconds; })
      .def_property_readonly("particle_steps_per_second",
                             [](const RunData& d) { return d.pile.particle_steps_per_second; })
      .def_property_readonly(
          "positions",
          [](py::object self) {
            const RunData& d = self.cast<const RunData&>();
            return view(self, d.position.data(), {static_cast<py::ssize_t>(d.radius.size()), 3});
          },
          "(N, 3) float64, m, by particle id (final.csv's rows), base included")
      .def_property_readonly(
          "velocities",
          [](py::object self) {
            const RunData& d = self.cast<const RunData&>();
            return view(self, d.velocity.data(), {static_cast<py::ssize_t>(d.radius.size()), 3});
          },
          "(N, 3) float64, m/s")
      .def_property_readonly(
          "spins",
          [](py::object self) {
            const RunData& d = self.cast<const RunData&>();
            return view(self, d.spin.data(), {static_cast<py::ssize_t>(d.radius.size()), 3});
          },
          "(N, 3) float64, rad/s")
      .def_property_readonly(
          "radii",
          [](py::object self) {
            const RunData& d = self.cast<const RunData&>();
            return view(self, d.radius.data(), {static_cast<py::ssize_t>(d.radius.size())});
          },
          "(N,) float64, m")
      .def_property_readonly(
          "material_ids",
          [](py::object self) {
            const RunData& d = self.cast<const RunData&>();
            return view(self, d.material.data(), {static_cast<py::ssize_t>(d.material.size())});
          },
          "(N,) int32, indices into materials")
      .def_property_readonly(
          "frozen",
          [](py::object self) {
            const RunData& d = self.cast<const RunData&>();
            return view(self, reinterpret_cast<const bool*>(d.frozen.data()),
                        {static_cast<py::ssize_t>(d.frozen.size())});
          },
          "(N,) bool, the glued base's particles")
      .def_property_readonly(
          "sample_mask", [](py::object self) { return self.attr("frozen").attr("__invert__")(); },
          "(N,) bool, the sample's particles (not frozen)")
      .def("__repr__", [](const RunData& d) {
        return "<repose.RunResult " + d.pile.scenario.name + ": " +
               std::to_string(d.pile.measurement.angle_mean) + " deg>";
      });

  m.def(
      "run",
      [](const PyScenario& s, const py::object& seed, int threads, const py::object& progress,
         const py::object& out, const std::optional<double>& checkpoint_every) {
        RunSpec spec;
        spec.scenario = s.source;
        spec.overrides = overrides_with_seed(s, seed);
        spec.out = optional_path(out);
        spec.threads = threads;
        spec.checkpoint_every = checkpoint_every;
        JobCall call(progress);
        call.attach(spec);
        RunJobResult r = call([&] { return run_job(spec); });
        return run_result(
            run_data(std::move(r.pile), std::move(r.result), std::move(r.warnings), r.folder));
      },
      py::arg("scenario"), py::kw_only(), py::arg("seed") = py::none(), py::arg("threads") = 1,
      py::arg("progress") = py::none(), py::arg("out") = py::none(),
      py::arg("checkpoint_every") = py::none(),
      "One pile test (`repose run`); with out= its folder as `repose run --out` writes it.");

  m.def(
      "resume",
      [](const py::object& out, int threads, const py::object& progress) {
        ResumeSpec spec;
        spec.out = py::str(out).cast<std::string>();
        spec.threads = threads;
        JobCall call(progress);
        call.attach(spec);
        RunJobResult r = call([&] { return resume_run_job(spec); });
        return run_result(
            run_data(std::move(r.pile), std::move(r.result), std::move(r.warnings), r.folder));
      },
      py::arg("out"), py::kw_only(), py::arg("threads") = 1, py::arg("progress") = py::none(),
      "Continues a run given checkpoint_every from its last checkpoint (`repose run --resume`).");

  m.def(
      "run_many",
      [](const py::iterable& list, int jobs, const py::object& progress) {
        const std::vector<Scenario> scenarios = scenarios_of(list);
        check_jobs(jobs);
        JobCall call(progress);
        const ProgressCallback report = call.reporter();
        Progress p;
        p.job = "runs";
        p.total = static_cast<int>(scenarios.size());
        auto on_done = [&](std::size_t k, const RunOutcome& o) {
          ++p.done;
          p.failed += !o.ok;
          p.message = "run " + std::to_string(k) + ": " +
                      (o.ok ? std::to_string(o.result.measurement.angle_mean) + " deg"
                            : "failed: " + o.error);
          if (report) report(p);
        };
        std::vector<RunOutcome> outcomes =
            call([&] { return run_in_parallel(scenarios, jobs, on_done, nullptr, call.stop()); });
        py::list results;
        const py::object failure = py::module_::import("repose._core").attr("SimulationError");
        for (RunOutcome& o : outcomes) {
          if (!o.ok) {
            results.append(failure(o.error));
            continue;
          }
          std::vector<std::string> image_warnings;
          nlohmann::json json = run_result_json(o.result, 1, image_warnings);
          std::vector<std::string> warnings = o.result.warnings;
          warnings.insert(warnings.end(), image_warnings.begin(), image_warnings.end());
          results.append(
              run_result(run_data(std::move(o.result), std::move(json), std::move(warnings), "")));
        }
        return results;
      },
      py::arg("scenarios"), py::kw_only(), py::arg("jobs") = 0, py::arg("progress") = py::none(),
      "One-thread runs of the scenarios, `jobs` at a time (0: one per core), in their order; a "
      "failed run gives its SimulationError in its place.");

  m.def(
      "replicates",
      [](const PyScenario& s, int n, int jobs, const py::object& progress, const py::object& out) {
        ReplicatesSpec spec;
        spec.scenario = s.checked();
        spec.count = n;
        spec.jobs = jobs;
        spec.out = optional_path(out);
        JobCall call(progress);
        call.attach(spec);
        ReplicatesJobResult r = call([&] { return replicates_job(spec); });
        py::list runs;
        for (RunOutcome& o : r.outcomes) {
          if (!o.ok) {
            runs.append(py::none());
            continue;
          }
          std::vector<std::string> image_warnings;
          nlohmann::json json = run_result_json(o.result, 1, image_warnings);
          std::vector<std::string> warnings = o.result.warnings;
          warnings.insert(warnings.end(), image_warnings.begin(), image_warnings.end());
          runs.append(
              run_result(run_data(std::move(o.result), std::move(json), std::move(warnings), "")));
        }
        py::dict d;
        d["result"] = to_python(r.result);
        d["runs"] = runs;
        d["folder"] = r.folder.empty() ? py::object(py::none()) : py::object(py::str(r.folder));
        return d;
      },
      py::arg("scenario"), py::arg("n") = 10, py::kw_only(), py::arg("jobs") = 0,
      py::arg("progress") = py::none(), py::arg("out") = py::none(),
      "The test with seeds seed ... seed + n - 1 (`repose run --replicates`).");
}

}  // namespace repose::python
