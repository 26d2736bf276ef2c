// _kubir: the C++ half of the Python module `kubir` (python/kubir/ is the
// Python half). It binds the runner, the log reader, the sweep API and the
// model description; nothing here re-implements them. docs/PYTHON.md.
#include <mujoco/mujoco.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "controllers/pd_hold.h"
#include "log/log_reader.h"
#include "log/log_writer.h"
#include "runner/model_info.h"
#include "runner/runner.h"
#include "runner/scenario.h"
#include "sim/handlers.h"
#include "sim/mujoco_handles.h"
#include "sweep/sweep_file.h"
#include "sweep/sweep_run.h"

namespace py = pybind11;

namespace {

// bad input found before anything runs (scenario, options, model)
class ScenarioError : public kubir::Error {
 public:
  using kubir::Error::Error;
};
// a run that started and did not complete (divergence, a controller's
// exception, a write error)
class RunFailed : public kubir::Error {
 public:
  using kubir::Error::Error;
};

// MuJoCo's errors become C++ exceptions (the handler must not return, and
// the library's default waits on stdin and exits): they unwind through
// MuJoCo's C frames (its x86-64 build has unwind tables) to the binding,
// which raises them in Python
void ThrowMujocoError(const char* msg) {
  throw kubir::Error(std::string("MuJoCo error: ") + msg);
}

kubir::Scenario LoadNamed(const std::string& name,
                          const std::string& overrides_yaml) {
  try {
    if (overrides_yaml.empty())
      return kubir::LoadScenario(kubir::ResolveScenarioPath(name));
    const std::string origin = name + " with overrides";
    const std::string text =
        kubir::ScenarioWithValues(name, overrides_yaml, origin);
    return kubir::ParseScenario(
        text, origin, kubir::PathFolder(kubir::ResolveScenarioPath(name)));
  } catch (const kubir::Error& e) {
    throw ScenarioError(e.what());
  }
}

std::unique_ptr<kubir::Runner> MakeRunner(const kubir::Scenario& sc,
                                          const kubir::RunOptions& opt) {
  try {
    return std::make_unique<kubir::Runner>(sc, opt);
  } catch (const kubir::Error& e) {
    throw ScenarioError(e.what());
  }
}

// a row-major table as a (rows, cols) float64 array owning `values`
py::array_t<double> Table(std::vector<double>&& values, size_t cols) {
  auto* v = new std::vector<double>(std::move(values));
  py::capsule owner(
      v, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  const size_t rows = cols ? v->size() / cols : 0;
  return py::array_t<double>(
      {rows, cols}, {cols * sizeof(double), sizeof(double)}, v->data(), owner);
}

// every logged sample, as log.csv gets it
class Collector : public kubir::RunObserver {
 public:
  void Begin(const mjModel*, const mjData*,
             const std::vector<std::string>& columns,
             const kubir::Controller*) override {
    columns_ = columns;
    has_phase_ = !columns.empty() && columns.back() == kubir::kPhaseColumn;
    if (has_phase_) columns_.pop_back();
  }
  void Sample(const mjModel*, const mjData*, const double* row,
              const kubir::BalanceState& bal, const char* phase) override {
    values_.insert(values_.end(), row, row + columns_.size());
    if (has_phase_) phases_.emplace_back(phase ? phase : "");
    if (polygons_) {
      // the support polygon's vertices, NaN past its size
      for (size_t i = 0; i < bal.polygon.size(); ++i) {
        const bool in = static_cast<int>(i) < bal.polygon_size;
        polygon_.push_back(in ? bal.polygon[i].x() : NAN);
        polygon_.push_back(in ? bal.polygon[i].y() : NAN);
      }
    }
  }
  static constexpr size_t kPolygonCells = 2 * 16;  // BalanceState::polygon
  bool polygons_ = false;
  std::vector<double> polygon_;
  std::vector<std::string> columns_, phases_;
  std::vector<double> values_;
  bool has_phase_ = false;
};

py::tuple RunScenario(const std::string& scenario,
                      const std::optional<std::string>& out,
                      std::optional<double> duration,
                      const std::string& overrides_yaml, bool handle_signals,
                      bool polygons) {
  const kubir::Scenario sc = LoadNamed(scenario, overrides_yaml);
  kubir::RunOptions opt;
  if (out) {
    if (out->empty())
      throw ScenarioError("kubir.run: out='': expected a folder");
    opt.out_dir = *out;
  }
  if (duration) {
    if (!(*duration > 0 && *duration <= kubir::kMaxRunDuration))
      throw ScenarioError("kubir.run: duration " +
                          kubir::FormatDouble(*duration) +
                          " s: expected a number in (0, " +
                          kubir::FormatDouble(kubir::kMaxRunDuration) + "] s");
    opt.duration = *duration;
  }
  opt.handle_signals = handle_signals;
  std::unique_ptr<kubir::Runner> runner = MakeRunner(sc, opt);
  Collector rows;
  rows.polygons_ = polygons;
  kubir::RunSummary sum;
  try {
    py::gil_scoped_release free;
    sum = runner->Run(&rows);
  } catch (const kubir::RunInterrupted& e) {
    PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    throw py::error_already_set();
  } catch (const kubir::Error& e) {
    throw RunFailed(e.what());
  }
  const size_t cols = rows.columns_.size();
  return py::make_tuple(rows.columns_, Table(std::move(rows.values_), cols),
                        rows.has_phase_ ? py::cast(rows.phases_) : py::none(),
                        kubir::SummaryJson(sum),
                        polygons ? py::object(Table(std::move(rows.polygon_),
                                                    Collector::kPolygonCells))
                                 : py::none());
}

py::tuple ReadRunLog(const std::string& path) {
  kubir::LogTable t = kubir::ReadLog(path);
  const size_t cols = t.columns.size();
  return py::make_tuple(t.columns, Table(std::move(t.values), cols),
                        t.has_phase ? py::cast(t.phases) : py::none());
}

py::list RunSweepFile(const std::string& file, const std::string& out,
                      int jobs) {
  kubir::Sweep sw;
  try {
    sw = kubir::LoadSweep(file);
  } catch (const kubir::Error& e) {
    throw ScenarioError(e.what());
  }
  if (jobs < 1)
    throw ScenarioError("kubir.sweep: jobs=" + std::to_string(jobs) +
                        ": expected at least 1");
  std::vector<kubir::SweepRow> rows;
  bool interrupted = false;
  {
    py::gil_scoped_release free;
    kubir::PrepareSweepDir(sw, out);
    kubir::SweepRunOptions opt;
    opt.out_dir = out;
    opt.jobs = jobs;
    opt.kubir_exe = KUBIR_EXE;
    interrupted = kubir::RunSweep(sw, opt).interrupted;
    rows = kubir::CollectSweep(out);
  }
  if (interrupted) {
    PyErr_SetString(PyExc_KeyboardInterrupt,
                    ("kubir.sweep: interrupted; " + out +
                     " keeps the points that completed (run again to resume)")
                        .c_str());
    throw py::error_already_set();
  }
  py::list table;
  for (const kubir::SweepRow& r : rows) {
    py::dict row;
    row["index"] = r.index;
    for (size_t k = 0; k < sw.axes.size() && k < r.values.size(); ++k)
      row[py::str(sw.axes[k])] = r.values[k];
    row["status"] = r.status;
    row["error"] = r.error;
    for (const auto& [key, value] : r.figures) row[py::str(key)] = value;
    table.append(row);
  }
  return table;
}

std::string ModelInfoJson(const std::string& path, const std::string& pose) {
  std::string warning;
  nlohmann::json j;
  try {
    j = kubir::ModelInfo(path.empty() ? kubir::DefaultModelPath() : path, pose,
                         &warning);
  } catch (const kubir::Error& e) {
    throw ScenarioError(e.what());
  }
  if (!warning.empty())
    throw ScenarioError("model file '" + path + "': MuJoCo warned: " + warning);
  return j.dump();
}

// A scenario stepped from Python (kubir.Sim): the runner's state, one
// physics step at a time, by the scenario's controller, a Python callable
// or the joint-target PD of the environment.
class Sim {
 public:
  enum class Control { kScenario, kCallable, kTargets };

  Sim(const std::string& scenario, py::object controller,
      const std::string& overrides_yaml) {
    sc_ = LoadNamed(scenario, overrides_yaml);
    if (controller.is_none()) {
      mode_ = Control::kScenario;
    } else if (py::isinstance<py::str>(controller)) {
      if (controller.cast<std::string>() != "targets")
        throw ScenarioError("kubir.Sim: controller '" +
                            controller.cast<std::string>() +
                            "': expected None (the scenario's), 'targets' or "
                            "a callable f(sim)");
      mode_ = Control::kTargets;
    } else if (PyCallable_Check(controller.ptr())) {
      mode_ = Control::kCallable;
      callable_ = controller;
    } else {
      throw py::type_error(
          "kubir.Sim: controller must be None, 'targets' or a callable f(sim), "
          "got " +
          py::repr(controller).cast<std::string>());
    }
    Build(sc_.seed);
  }

  void Reset(std::optional<std::uint64_t> seed) {
    const std::uint64_t s = seed ? *seed : seed_;
    if (!sc_.terrain.Flat() && s != seed_) {
      Build(s);  // the terrain is made from the seed: a new model
    } else {
      try {
        runner_->Restart(s);
      } catch (const kubir::Error& e) {
        throw ScenarioError(e.what());
      }
      seed_ = s;
      AfterReset();
    }
  }

  void Step(long n) {
    if (n < 0) throw py::value_error("kubir.Sim.step: n must be >= 0");
    if (!failed_.empty())
      throw RunFailed(failed_ + " (call reset() to start again)");
    for (long i = 0; i < n; ++i) {
      CheckTargets();
      std::string reason;
      bool down = false;
      const double t0 = d()->time;  // the step's time: the runner's fall_time
      try {
        if (mode_ == Control::kScenario) {
          py::gil_scoped_release free;
          down = runner_->StepOnce({}, &reason);
        } else {
          down = runner_->StepOnce(control_, &reason);
        }
      } catch (const py::error_already_set&) {
        throw;  // the Python controller's exception, as it is
      } catch (const kubir::Error& e) {
        failed_ = e.what();
        throw RunFailed(failed_ + " (call reset() to start again)");
      }
      if (down && !fell_) {
        fell_ = true;
        fall_reason_ = reason;
        fall_time_ = t0;
      }
    }
  }

  // numpy views of mjData / the targets, alive as long as the runner
  py::array View(double* p, long n) {
    py::capsule keep(new std::shared_ptr<kubir::Runner>(runner_), [](void* q) {
      delete static_cast<std::shared_ptr<kubir::Runner>*>(q);
    });
    return py::array_t<double>({n}, {sizeof(double)}, p, keep);
  }
  py::array qpos() { return View(d()->qpos, m()->nq); }
  py::array qvel() { return View(d()->qvel, m()->nv); }
  py::array ctrl() { return View(d()->ctrl, m()->nu); }
  py::array sensordata() { return View(d()->sensordata, m()->nsensordata); }
  py::array targets() {
    if (mode_ != Control::kTargets)
      throw py::attribute_error(
          "kubir.Sim.targets: only with controller='targets'");
    return View(targets_->data(), static_cast<long>(targets_->size()));
  }
  py::array target_range() {
    std::vector<double> r;
    for (int i = 0; i < hold_.size(); ++i) {
      const int j = hold_.coord(i).joint;
      const bool lim = m()->jnt_limited[j];
      r.push_back(lim ? m()->jnt_range[2 * j] : -INFINITY);
      r.push_back(lim ? m()->jnt_range[2 * j + 1] : INFINITY);
    }
    return Table(std::move(r), 2);
  }

  // per actuator (actuator order), from controllers/controller_util.h's
  // coordinates: what its PD servos and where
  std::vector<int> Coords(int kubir::ctl::Coordinate::*field) const {
    std::vector<int> out;
    for (int i = 0; i < hold_.size(); ++i) out.push_back(hold_.coord(i).*field);
    return out;
  }
  std::vector<int> servo_qpos_adr() const {
    return Coords(&kubir::ctl::Coordinate::xadr);
  }
  std::vector<int> servo_dof_adr() const {
    return Coords(&kubir::ctl::Coordinate::vadr);
  }
  std::vector<int> joint_qpos_adr() const {
    return Coords(&kubir::ctl::Coordinate::qadr);
  }
  std::vector<bool> linkage() const {
    std::vector<bool> out;
    for (int i = 0; i < hold_.size(); ++i)
      out.push_back(hold_.coord(i).linkage);
    return out;
  }
  std::vector<double> gear() const {
    std::vector<double> out;
    for (int a = 0; a < m()->nu; ++a) out.push_back(m()->actuator_gear[6 * a]);
    return out;
  }
  py::array ctrl_range() {
    std::vector<double> r;
    for (int i = 0; i < hold_.size(); ++i) {
      r.push_back(hold_.coord(i).ctrl_lo);
      r.push_back(hold_.coord(i).ctrl_hi);
    }
    return Table(std::move(r), 2);
  }

  double time() { return d()->time; }
  double timestep() { return m()->opt.timestep; }
  std::uint64_t seed() const { return seed_; }
  bool fell() const { return fell_; }
  py::object fall_time() const {
    return fell_ ? py::object(py::float_(fall_time_)) : py::none();
  }
  py::object fall_reason() const {
    return fell_ ? py::object(py::str(fall_reason_)) : py::none();
  }
  std::string scenario() const { return sc_.name; }
  std::vector<std::string> Names(mjtObj type, int n) {
    std::vector<std::string> out;
    for (int i = 0; i < n; ++i) {
      const char* s = mj_id2name(m(), type, i);
      out.emplace_back(s ? s : "");
    }
    return out;
  }
  std::vector<std::string> actuators() {
    return Names(mjOBJ_ACTUATOR, m()->nu);
  }
  std::vector<std::string> sensors() {
    return Names(mjOBJ_SENSOR, m()->nsensor);
  }
  // per sensor: (first index in sensordata, dimension)
  std::vector<std::pair<int, int>> sensor_slices() {
    std::vector<std::pair<int, int>> out;
    for (int i = 0; i < m()->nsensor; ++i)
      out.emplace_back(m()->sensor_adr[i], m()->sensor_dim[i]);
    return out;
  }

 private:
  const mjModel* m() const { return runner_->model(); }
  mjData* d() const { return runner_->data(); }

  void Build(std::uint64_t seed) {
    kubir::Scenario sc = sc_;
    sc.seed = seed;
    runner_ = MakeRunner(sc, kubir::RunOptions{});
    seed_ = seed;
    if (mode_ == Control::kCallable) {
      control_ = [this] {
        callable_(py::cast(this, py::return_value_policy::reference));
      };
    }
    // the coordinates and the stand controller's gains (the scenario's
    // controller.params, else pd_hold.h's defaults)
    hold_.Reset(m(), sc_.params, "");
    if (mode_ == Control::kTargets) {
      targets_ = std::make_shared<std::vector<double>>(hold_.size());
      control_ = [this] {
        const std::vector<double>& q = *targets_;
        for (int i = 0; i < hold_.size(); ++i)
          d()->ctrl[hold_.coord(i).actuator] =
              kubir::ctl::PdJoint(hold_.coord(i), d(), hold_.gains(i), q[i]);
      };
    }
    AfterReset();
  }

  // the targets start at the initial pose's joint angles
  void AfterReset() {
    failed_.clear();
    fell_ = false;
    if (mode_ == Control::kTargets)
      for (int i = 0; i < hold_.size(); ++i)
        (*targets_)[i] = hold_.coord(i).q(d());
  }

  // a NaN written into the targets is refused before it reaches MuJoCo
  // (which would reset the state with a warning: the step then fails)
  void CheckTargets() const {
    if (mode_ != Control::kTargets) return;
    for (int i = 0; i < hold_.size(); ++i)
      if (std::isnan((*targets_)[i]))
        throw py::value_error("kubir.Sim.step: targets[" + std::to_string(i) +
                              "] (" + hold_.coord(i).name + ") is NaN");
  }

  kubir::Scenario sc_;
  std::shared_ptr<kubir::Runner> runner_;
  Control mode_ = Control::kScenario;
  py::object callable_;
  std::function<void()> control_;
  kubir::ctl::PdHold hold_;
  // shared with the views: a view outlives a rebuild without dangling
  std::shared_ptr<std::vector<double>> targets_;
  std::uint64_t seed_ = 0;
  std::string failed_;
  bool fell_ = false;
  double fall_time_ = 0;
  std::string fall_reason_;
};

}  // namespace

PYBIND11_MODULE(_kubir, mod) {
  mod.doc() = "KUBIR-Sim's C++ API (use the `kubir` package)";
  kubir::InstallMujocoHandlers();  // warnings recorded for the runner
  mju_user_error = ThrowMujocoError;

  static py::exception<kubir::Error> error(mod, "Error", PyExc_RuntimeError);
  static py::exception<ScenarioError> scenario_error(mod, "ScenarioError",
                                                     error.ptr());
  static py::exception<RunFailed> run_failed(mod, "RunFailed", error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ScenarioError& e) {
      PyErr_SetString(scenario_error.ptr(), e.what());
    } catch (const RunFailed& e) {
      PyErr_SetString(run_failed.ptr(), e.what());
    } catch (const kubir::Error& e) {
      PyErr_SetString(error.ptr(), e.what());
    }
  });

  mod.def("run", &RunScenario, py::arg("scenario"), py::arg("out"),
          py::arg("duration"), py::arg("overrides_yaml"),
          py::arg("handle_signals"), py::arg("polygons"));
  mod.def("read_log", &ReadRunLog, py::arg("path"));
  mod.def("sweep", &RunSweepFile, py::arg("file"), py::arg("out"),
          py::arg("jobs"));
  mod.def("model_info", &ModelInfoJson, py::arg("path"), py::arg("pose"));
  mod.def("scenarios", &kubir::ListScenarios);
  mod.def("mujoco_version", [] { return mj_version(); });
  // the tests' way into MuJoCo's error path (mju_error -> the handler)
  mod.def("_mujoco_error",
          [](const std::string& msg) { mju_error_s("%s", msg.c_str()); });

  py::class_<Sim>(mod, "Sim")
      .def(py::init<const std::string&, py::object, const std::string&>(),
           py::arg("scenario"), py::arg("controller") = py::none(),
           py::arg("overrides_yaml") = "")
      .def("reset", &Sim::Reset, py::arg("seed") = py::none())
      .def("step", &Sim::Step, py::arg("n") = 1)
      .def_property_readonly("time", &Sim::time)
      .def_property_readonly("timestep", &Sim::timestep)
      .def_property_readonly("seed", &Sim::seed)
      .def_property_readonly("qpos", &Sim::qpos)
      .def_property_readonly("qvel", &Sim::qvel)
      .def_property_readonly("ctrl", &Sim::ctrl)
      .def_property_readonly("sensordata", &Sim::sensordata)
      .def_property_readonly("targets", &Sim::targets)
      .def_property_readonly("target_range", &Sim::target_range)
      .def_property_readonly("ctrl_range", &Sim::ctrl_range)
      .def_property_readonly("servo_qpos_adr", &Sim::servo_qpos_adr)
      .def_property_readonly("servo_dof_adr", &Sim::servo_dof_adr)
      .def_property_readonly("joint_qpos_adr", &Sim::joint_qpos_adr)
      .def_property_readonly("linkage", &Sim::linkage)
      .def_property_readonly("gear", &Sim::gear)
      .def_property_readonly("fell", &Sim::fell)
      .def_property_readonly("fall_time", &Sim::fall_time)
      .def_property_readonly("fall_reason", &Sim::fall_reason)
      .def_property_readonly("scenario", &Sim::scenario)
      .def_property_readonly("actuator_names", &Sim::actuators)
      .def_property_readonly("sensor_names", &Sim::sensors)
      .def_property_readonly("sensor_slices", &Sim::sensor_slices);
}
