// spreadsim.Scenario and spreadsim.run(): a scenario read, checked and run as `spreadsim run`
// does it.
#include <omp.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <streambuf>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "core/config.hpp"
#include "core/data_dir.hpp"
#include "core/error.hpp"
#include "core/idle_cores.hpp"
#include "process/run_document.hpp"
#include "process/scenario_check.hpp"

namespace spreadsim::python {
namespace {

namespace py = pybind11;
namespace fs = std::filesystem;

// A Python value as the TOML text of `--set key=value`: strings quoted, so that a string is never
// read as a number or an array.
std::string toml_value(const std::string& key, const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value))
    return py::module_::import("json").attr("dumps")(value).cast<std::string>();
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string text = "[";
    for (const auto& item : value) text += (text.size() > 1 ? ", " : "") + toml_value(key, item);
    return text + "]";
  }
  if (py::hasattr(value, "__float__") && !py::isinstance<py::dict>(value)) {
    const auto number = py::reinterpret_borrow<py::object>(value);
    const bool integral = py::hasattr(value, "__index__");
    return py::repr(integral ? py::object(py::int_(number)) : py::object(py::float_(number)))
        .cast<std::string>();
  }
  throw Error("set['" + key + "']: a " +
              py::str(value.get_type().attr("__name__")).cast<std::string>() +
              " is no scenario value (numbers, booleans, strings and lists of them are)");
}

// A scenario file and what is set and unset on it. Each use reads the file afresh, so that a
// check or a run sees the file as it is and no use leaves marks on the next.
class Scenario {
 public:
  Scenario(fs::path path, std::vector<std::string> unset, std::vector<std::string> overrides)
      : path_(std::move(path)), unset_(std::move(unset)), overrides_(std::move(overrides)) {
    document();  // a missing file or a bad key is an error now, not at the run
  }

  static Scenario load(const fs::path& path, const py::dict& set,
                       const std::vector<std::string>& unset) {
    std::vector<std::string> overrides;
    for (const auto& [key, value] : set) {
      const std::string name = py::str(key);
      overrides.push_back(name + "=" + toml_value(name, value));
    }
    return {path, unset, overrides};
  }

  ConfigDocument document() const {
    ConfigDocument document = ConfigDocument::from_file(path_);
    for (const auto& key : unset_) document.remove_key(key);
    for (const auto& assignment : overrides_) document.apply_override(assignment);
    return document;
  }

  py::dict check() const {
    ConfigDocument d = document();
    const process::ScenarioCheck c = process::check_scenario(d);
    return py::dict(py::arg("kind") = c.kind, py::arg("name") = c.name,
                    py::arg("particles") = c.particles, py::arg("steps") = c.steps,
                    py::arg("simulated_s") = c.simulated_s);
  }

  const fs::path& path() const { return path_; }
  const std::vector<std::string>& overrides() const { return overrides_; }
  const std::vector<std::string>& unset() const { return unset_; }

 private:
  fs::path path_;
  std::vector<std::string> unset_, overrides_;
};

// Progress lines to a Python callable, one call per line, with the interpreter's lock taken for
// it (the run itself goes on without it). An exception the callable raises is kept and raised
// once the run has ended.
class LineCallback : public std::streambuf {
 public:
  explicit LineCallback(py::function callback) : callback_(std::move(callback)) {}
  std::exception_ptr error() const { return error_; }

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return c;
    if (c != '\n') {
      line_ += static_cast<char>(c);
      return c;
    }
    py::gil_scoped_acquire lock;
    try {
      if (!error_) callback_(line_);
    } catch (...) {
      error_ = std::current_exception();
    }
    line_.clear();
    return c;
  }

 private:
  py::function callback_;
  std::string line_;
  std::exception_ptr error_;
};

// omp_set_num_threads for the length of a run, the caller's setting restored afterwards.
class ThreadsForRun {
 public:
  explicit ThreadsForRun(std::optional<int> threads) : previous_(omp_get_max_threads()) {
    if (threads && *threads < 1)
      throw Error("threads: must be 1 or more, got " + std::to_string(*threads));
    if (threads) omp_set_num_threads(*threads);
  }
  ~ThreadsForRun() { omp_set_num_threads(previous_); }
  ThreadsForRun(const ThreadsForRun&) = delete;
  ThreadsForRun& operator=(const ThreadsForRun&) = delete;

 private:
  int previous_;
};

py::object run(const Scenario& scenario, const std::optional<fs::path>& out,
               std::optional<int> threads, std::optional<py::function> progress, bool overwrite,
               std::optional<double> pause_at_s, bool preparation_only,
               std::optional<fs::path> from_preparation) {
  ConfigDocument document = scenario.document();
  process::DocumentRunOptions options;
  options.out = out.value_or(fs::path());
  options.overwrite = overwrite;
  options.pause_at_s = pause_at_s;
  options.preparation_only = preparation_only;
  options.from_preparation = std::move(from_preparation);
  std::optional<LineCallback> lines;
  std::optional<std::ostream> stream;
  if (progress) {
    lines.emplace(*progress);
    stream.emplace(&*lines);
    options.progress = &*stream;
  }
  process::SpreadingOutcome outcome;
  {
    py::gil_scoped_release unlocked;
    // One run at a time: a run's Ctrl-C handling (StopSignals) and its thread count are the
    // process's, so runs started from several Python threads queue here.
    static std::mutex one_run_at_a_time;
    const std::lock_guard<std::mutex> lock(one_run_at_a_time);
    const ThreadsForRun threads_for_run(threads);
    outcome = process::run_document(document, options);
  }
  if (lines && lines->error()) std::rethrow_exception(lines->error());
  return py::module_::import("spreadsim").attr("Run")(outcome.folder);
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<Scenario>(m, "Scenario",
                       "A scenario file with keys set and unset on it, as `spreadsim run FILE "
                       "--unset KEY --set KEY=VALUE` reads it.")
      .def_static("load", &Scenario::load, py::arg("path"), py::arg("set") = py::dict(),
                  py::arg("unset") = std::vector<std::string>(),
                  "Reads the scenario at `path`; `set` maps dotted keys to values (numbers, "
                  "booleans, strings, lists), `unset` lists keys whose defaults apply. Raises "
                  "spreadsim.Error naming file, line and key.")
      .def("check", &Scenario::check,
           "Resolves everything as the run would before its first step and returns what it "
           "would run: {kind, name, particles, steps, simulated_s}; raises the error the run "
           "would stop at (`spreadsim run --check`).")
      .def(
          "to_toml", [](const Scenario& s) { return s.document().to_toml(); },
          "The scenario as TOML text, set and unset keys applied (a run's folder holds the "
          "resolved one, defaults filled in: Run.scenario_toml).")
      .def_property_readonly("path", &Scenario::path, "The scenario file.")
      .def_property_readonly("overrides", &Scenario::overrides,
                             "The keys set, as `--set` assignments.")
      .def_property_readonly("unset", &Scenario::unset, "The keys unset.")
      .def("__repr__", [](const Scenario& s) {
        return "spreadsim.Scenario('" + s.path().string() + "', " +
               std::to_string(s.overrides().size()) + " set, " + std::to_string(s.unset().size()) +
               " unset)";
      });
  m.def(
      "run", &run, py::arg("scenario"), py::arg("out") = py::none(),
      py::arg("threads") = py::none(), py::arg("progress") = py::none(),
      py::arg("overwrite") = false, py::arg("pause_at_s") = py::none(),
      py::arg("preparation_only") = false, py::arg("from_preparation") = py::none(),
      "Runs the scenario into `out` (default runs/<name>) as `spreadsim run` does and returns "
      "its spreadsim.Run. The interpreter's lock is released while it runs; `progress`, a "
      "callable, gets each progress line; runs started from several threads run one after another. "
      "`threads`: OpenMP threads for this run (default: OMP_NUM_THREADS, else the idle cores). "
      "A spreading "
      "run may pause at `pause_at_s` (a checkpoint; continue with `spreadsim run --restart`), "
      "prepare its powder only, or start `from_preparation`. Raises spreadsim.Error when it "
      "cannot start (an existing `out` needs overwrite=True), spreadsim.RunFailed when it "
      "goes unstable.");
  m.def(
      "default_scenario",
      [] { return data_dir() / "scenarios/spreading_demo/spreading_demo.toml"; },
      "The default job's scenario, the spreading demo.");
}

}  // namespace spreadsim::python
