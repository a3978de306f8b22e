// spreadsim.Run and spreadsim.Study: what a run or a study left in its folder, as Python values
// and numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "core/csv_table.hpp"
#include "core/error.hpp"
#include "io/particle_table.hpp"
#include "study/case_store.hpp"

namespace spreadsim::python {
namespace {

namespace py = pybind11;
namespace fs = std::filesystem;

std::string read_text(const fs::path& file, const std::string& missing) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": not there; " + missing);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

py::object json_of(const fs::path& file, const std::string& missing) {
  return py::module_::import("json").attr("loads")(read_text(file, missing));
}

fs::path existing_folder(const fs::path& folder) {
  if (!fs::is_directory(folder)) throw Error(folder.string() + ": no such folder");
  return folder;
}

// An (n, 3) array of one Vec3 member of every record.
template <typename Member>
py::array_t<double> vectors(const std::vector<io::ParticleRecord>& records, Member member) {
  py::array_t<double> array({records.size(), std::size_t{3}});
  auto view = array.mutable_unchecked<2>();
  for (std::size_t i = 0; i < records.size(); ++i) {
    const Vec3& v = records[i].*member;
    view(i, 0) = v.x;
    view(i, 1) = v.y;
    view(i, 2) = v.z;
  }
  return array;
}

// A particle table as arrays: ids, positions, radii, velocities, angular velocities (SI).
py::dict particle_arrays(const fs::path& file) {
  const auto records = io::read_particle_table(file);
  py::array_t<std::int64_t> ids(records.size());
  py::array_t<double> radii(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    ids.mutable_at(i) = records[i].id;
    radii.mutable_at(i) = 0.5 * records[i].diameter;
  }
  return py::dict(
      py::arg("id") = ids, py::arg("position") = vectors(records, &io::ParticleRecord::position),
      py::arg("radius") = radii,
      py::arg("velocity") = vectors(records, &io::ParticleRecord::velocity),
      py::arg("angular_velocity") = vectors(records, &io::ParticleRecord::angular_velocity));
}

// thermo.csv by column: numbers as float64 arrays, the stage names as a list.
py::dict thermo_columns(const fs::path& file) {
  const CsvTable table(file);
  py::dict columns;
  for (const auto& name : table.header()) {
    if (name == "stage") {
      columns[py::str(name)] = table.texts(name);
      continue;
    }
    const std::vector<double> values = table.numbers(name);
    columns[py::str(name)] = py::array_t<double>(values.size(), values.data());
  }
  return columns;
}

class RunView {
 public:
  explicit RunView(const fs::path& folder) : folder_(existing_folder(folder)) {}
  const fs::path& path() const { return folder_; }
  bool finished() const { return fs::exists(folder_ / "metrics.json"); }
  py::object metrics() const {
    return json_of(folder_ / "metrics.json", "a run writes it when it has finished");
  }
  std::string scenario_toml() const {
    return read_text(folder_ / "scenario.toml", "every run folder holds its resolved scenario");
  }
  py::object scenario() const {
    return py::module_::import("tomllib").attr("loads")(scenario_toml());
  }
  py::dict thermo() const { return thermo_columns(folder_ / "thermo.csv"); }
  py::dict state(const std::string& name) const { return particle_arrays(folder_ / name); }
  // The particles' frames; their numbers are zero-padded, so the name order is the time order
  // (the bodies' frames beside them are left out).
  std::vector<fs::path> frames() const {
    std::vector<fs::path> files;
    if (fs::is_directory(folder_ / "frames"))
      for (const auto& entry : fs::directory_iterator(folder_ / "frames"))
        if (entry.path().extension() == ".vtp" &&
            entry.path().filename().string().starts_with("particles_"))
          files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
  }

 private:
  fs::path folder_;
};

class StudyView {
 public:
  explicit StudyView(const fs::path& folder) : folder_(existing_folder(folder)) {}
  const fs::path& path() const { return folder_; }
  py::object summary_json() const {
    return json_of(folder_ / "summary.json", "a study writes it when it ends");
  }
  // Each case's state as its folder says it now: the cases summary.json lists (pending ones
  // included) and any other the cases/ folder holds (a study that has not ended yet). Reads only.
  py::dict status() const {
    if (!fs::is_directory(folder_ / "cases"))
      throw Error((folder_ / "cases").string() + ": not there; is this a study folder?");
    std::set<std::string> names;
    if (fs::exists(folder_ / "summary.json"))
      for (const auto& c : py::list(summary_json()["cases"]))
        names.insert(c["case"].cast<std::string>());
    for (const auto& entry : fs::directory_iterator(folder_ / "cases"))
      if (const std::string name = entry.path().stem().string(); name.starts_with("case_"))
        names.insert(name);
    const study::CaseStore store(folder_);  // cases/ exists: nothing is written
    py::dict states;
    for (const auto& name : names) {
      study::StudyCase study_case;
      study_case.name = name;
      states[py::str(name)] = study::to_string(store.state(study_case));
    }
    return states;
  }

 private:
  fs::path folder_;
};

// summary.json's cases as flat rows: the parameters beside the metrics.
py::list flat_rows(const py::object& summary) {
  py::list rows;
  const py::list cases = summary["cases"];
  for (const auto& c : cases) {
    py::dict row;
    for (const auto& [key, value] : c.cast<py::dict>())
      if (py::str(key).cast<std::string>() != "parameters") row[key] = value;
    for (const auto& [key, value] : c["parameters"].cast<py::dict>()) row[key] = value;
    rows.append(row);
  }
  return rows;
}

}  // namespace

void bind_results(py::module_& m) {
  py::class_<RunView>(m, "Run", "The folder of a finished (or paused) run, as spreadsim wrote it.")
      .def(py::init<const fs::path&>(), py::arg("path"))
      .def_property_readonly("path", &RunView::path)
      .def_property_readonly("finished", &RunView::finished,
                             "Whether the run finished (its metrics.json is there).")
      .def_property_readonly("metrics", &RunView::metrics,
                             "metrics.json as a dict: layer metrics, counts, timings, the "
                             "resolved scenario; raises spreadsim.Error before the run finished.")
      .def_property_readonly("scenario", &RunView::scenario,
                             "The resolved scenario (scenario.toml) as a dict.")
      .def_property_readonly("scenario_toml", &RunView::scenario_toml,
                             "The resolved scenario's text: every value the run used.")
      .def_property_readonly("thermo", &RunView::thermo,
                             "thermo.csv by column: float64 arrays (time_s, particles, "
                             "kinetic_energy_j, each body's force ...), 'stage' a list of names.")
      .def("state", &RunView::state, py::arg("name") = "final.csv",
           "A particle state of the run folder as arrays: id (n,) int64, position (n, 3) m, "
           "radius (n,) m, velocity (n, 3) m/s, angular_velocity (n, 3) rad/s.")
      .def_property_readonly(
          "final_state", [](const RunView& r) { return r.state("final.csv"); },
          "state('final.csv'): the particles at the end of the run.")
      .def_property_readonly("frames", &RunView::frames,
                             "The particles' ParaView frames (frames/particles_*.vtp), in time "
                             "order.")
      .def("__repr__", [](const RunView& r) {
        return "spreadsim.Run('" + r.path().string() + "'" + (r.finished() ? "" : ", unfinished") +
               ")";
      });
  py::class_<StudyView>(m, "Study", "The folder of a parameter study (`spreadsim study`).")
      .def(py::init<const fs::path&>(), py::arg("path"))
      .def_property_readonly("path", &StudyView::path)
      .def_property_readonly(
          "name", [](const StudyView& s) { return py::object(s.summary_json()["study"]); },
          "The study's name.")
      .def_property_readonly(
          "summary", [](const StudyView& s) { return py::object(s.summary_json()["cases"]); },
          "summary.json's cases, a dict each: case, state, parameters, motion and layer metrics "
          "(as the study last ended).")
      .def_property_readonly(
          "rows", [](const StudyView& s) { return flat_rows(s.summary_json()); },
          "The cases as flat dicts, each parameter beside the metrics (summary.csv's columns).")
      .def("status", &StudyView::status,
           "Each case's state as its folder says it now (done, running, partial, failed or "
           "pending), also while the study runs; reads only.")
      .def(
          "to_dataframe",
          [](const StudyView& s) {
            py::object pandas;
            try {
              pandas = py::module_::import("pandas");
            } catch (const py::error_already_set&) {
              throw py::import_error(
                  "Study.to_dataframe needs pandas (Debian's python3-pandas); "
                  "Study.rows has the same table as dicts");
            }
            return pandas.attr("DataFrame")(flat_rows(s.summary_json()));
          },
          "Study.rows as a pandas DataFrame, one row per case.")
      .def("__repr__",
           [](const StudyView& s) { return "spreadsim.Study('" + s.path().string() + "')"; });
}

}  // namespace spreadsim::python
