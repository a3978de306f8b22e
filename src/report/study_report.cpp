#include "report/study_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/format.hpp"
#include "spreadsim/build_info.hpp"
#include "study/summary.hpp"
#include "xray/wavelength_fit.hpp"

namespace spreadsim::report {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using Rows = std::vector<std::vector<std::string>>;

// The per-set columns of an image set's summary the experiment table shows, where present.
constexpr const char* set_columns[] = {"set",
                                       "frequency_hz",
                                       "amplitude_um",
                                       "traverse_velocity_mm_s",
                                       "nominal_thickness_um",
                                       "repeats",
                                       "coverage",
                                       "coverage_repeats_std",
                                       "effective_depth_mean_um",
                                       "effective_depth_mean_covered_um",
                                       "packing_fraction_mean",
                                       "psd_peak_wavelength_mm_total",
                                       "psd_peak_wavelength_mm_spreading",
                                       "psd_peak_wavelength_mm_transverse"};
// A layer's pictures in a case folder, with what each shows.
const std::pair<const char*, const char*> layer_pictures[] = {
    {"layer_top.png", "top view of the layer"},
    {"effective_depth.png", "simulated X-ray effective depth"},
    {"packing_field.png", "packing-fraction field"}};

json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot read it");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw Error(file.string() + ": not valid JSON (" + e.what() + ")");
  }
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string cell(const json& value) {
  if (value.is_number_integer()) return value.dump();
  if (value.is_number()) return format_number(value.get<double>());
  if (value.is_string()) return value.get<std::string>();
  if (value.is_boolean()) return value.get<bool>() ? "yes" : "no";
  return "";
}

std::string parameters_text(const json& c) {
  std::string text;
  const json parameters = c.value("parameters", json::object());
  for (const auto& [key, value] : parameters.items())
    text += (text.empty() ? "" : ", ") + key + " = " + cell(value);
  return text;
}

bool is_done(const json& c) {
  return c.value("state", "") == "done";
}

std::string duration_text(double seconds) {
  if (seconds < 120.0) return format_number(seconds, "s");
  if (seconds < 7200.0) return format_number(seconds / 60.0, "min");
  return format_number(seconds / 3600.0, "h");
}

// summary.json is written when a study ends: a case finished since is not in it yet.
void finished_since(HtmlPage& page, const fs::path& study, const json& cases) {
  std::string names;
  for (const auto& c : cases)
    if (!is_done(c) && fs::exists(study / "cases" / c.value("case", "") / "metrics.json"))
      names += (names.empty() ? "" : ", ") + c.value("case", "");
  if (!names.empty())
    page.note("Finished after the study last wrote summary.json, so not on this page: " + names +
              ". Start the study again (it skips finished cases and rewrites its summary), then "
              "the report.");
}

void overview(HtmlPage& page, const StudyReportInputs& inputs, const json& summary,
              const json& cases) {
  std::map<std::string, int> states;
  double wall_time_s = 0.0;
  std::set<std::string> run_by;
  for (const auto& c : cases) {
    ++states[c.value("state", "unknown")];
    if (!is_done(c)) continue;
    wall_time_s += c.value("wall_time_s", 0.0);
    const fs::path metrics = inputs.study / "cases" / c.value("case", "") / "metrics.json";
    if (fs::exists(metrics)) {
      const json m = read_json(metrics);
      run_by.insert("spreadsim " + m.value("spreadsim_version", "?") + " (" +
                    m.value("spreadsim_commit", "?") + ")");
    }
  }
  std::string counts;
  for (const auto& [state, count] : states)
    counts += (counts.empty() ? "" : ", ") + std::to_string(count) + " " + state;
  std::string runs;
  for (const auto& version : run_by) runs += (runs.empty() ? "" : "; ") + version;
  page.facts({{"study folder", fs::absolute(inputs.study).lexically_normal().string()},
              {"base scenario", summary.value("base", "")},
              {"cases", std::to_string(cases.size()) + ": " + counts},
              {"wall time of the finished cases", duration_text(wall_time_s)},
              {"cases run by", runs.empty() ? "no finished case" : runs}});
  finished_since(page, inputs.study, cases);
}

void figures(HtmlPage& page, const StudyReportInputs& inputs) {
  if (inputs.figures.empty() && inputs.missing_figures.empty()) return;
  page.heading("Figures");
  for (const auto& figure : inputs.figures) page.figure(figure);
  for (const auto& why : inputs.missing_figures) page.note(why);
}

void cases_table(HtmlPage& page, const json& cases) {
  page.heading("Cases");
  page.paragraph(
      "One row per case: its parameters, its state and its layer metrics, as "
      "summary.csv names them (lengths in um and mm, times in s).");
  const auto keys = study::parameter_keys(cases);
  std::vector<std::string> header{"case", "state"};
  header.insert(header.end(), keys.begin(), keys.end());
  header.push_back("equivalent_rpm");
  header.insert(header.end(), std::begin(study::summary_metrics), std::end(study::summary_metrics));
  Rows rows;
  for (const auto& c : cases) {
    std::vector<std::string> row{c.value("case", ""), c.value("state", "")};
    const json parameters = c.value("parameters", json::object());
    for (const auto& key : keys) row.push_back(cell(parameters.value(key, json())));
    row.push_back(cell(c.value("equivalent_rpm", json())));
    for (const char* column : study::summary_metrics) row.push_back(cell(c.value(column, json())));
    rows.push_back(row);
  }
  page.table(header, rows);
}

void failed_cases(HtmlPage& page, const fs::path& study, const json& cases) {
  bool any = false;
  for (const auto& c : cases) {
    if (c.value("state", "") != "failed") continue;
    if (!any) page.heading("Failed cases");
    any = true;
    const fs::path failure = study / "cases" / (c.value("case", "") + ".failed");
    page.subheading(c.value("case", "") + ": " + parameters_text(c));
    page.preformatted(fs::exists(failure) ? read_text(failure) : failure.string() + " is gone");
  }
}

// A summary.csv's C_f fits as table rows, one per traverse velocity, or one over every run when
// some lack it; why there is none, as a note.
void add_wavelength_fits(const std::string& what, const fs::path& summary_csv, Rows& rows,
                         std::vector<std::string>& notes) {
  std::vector<xray::WavelengthRun> runs;
  try {
    runs = xray::read_wavelength_runs(summary_csv);
  } catch (const Error& e) {
    return notes.push_back(what + ": no fit (" + e.what() + ")");
  }
  std::vector<xray::VelocityFit> fits;
  const bool every_velocity = std::all_of(
      runs.begin(), runs.end(), [](const auto& r) { return r.traverse_velocity_mm_s.has_value(); });
  if (every_velocity)
    fits = xray::fit_wavelength_by_velocity(runs);
  else if (runs.size() >= 2)
    fits.push_back({std::nan(""), xray::fit_wavelength(runs)});
  if (fits.empty())
    return notes.push_back(what + ": " + std::to_string(runs.size()) +
                           " transverse-oscillation runs with a peak wavelength; a fit needs two "
                           "at one traverse velocity");
  for (const auto& [velocity, fit] : fits)
    rows.push_back(
        {what, std::isnan(velocity) ? "not given" : format_number(velocity),
         std::to_string(fit.runs),
         format_number(fit.c_f_mm_um_per_s) + " ± " + format_number(fit.c_f_std_error_mm_um_per_s),
         format_number(fit.r_squared)});
}

void wavelength_section(HtmlPage& page, const StudyReportInputs& inputs) {
  page.heading("Defect wavelength");
  page.paragraph(
      "Least squares of λ = C_f / (f A) over the transverse-oscillation layers (λ the "
      "total PSD's peak wavelength in mm, f in Hz, A in um), as `spreadsim xray "
      "fit-wavelength` fits a summary.csv.");
  Rows rows;
  std::vector<std::string> notes;
  add_wavelength_fits("simulation", inputs.study / "summary.csv", rows, notes);
  if (inputs.experiment)
    add_wavelength_fits("experiment", *inputs.experiment / "summary.csv", rows, notes);
  if (!rows.empty())
    page.table({"layers", "traverse_velocity_mm_s", "runs", "C_f [mm um/s]", "R²"}, rows);
  for (const auto& note : notes) page.note(note);
}

bool same_value(const json& a, const json& b) {
  if (!a.is_number() || !b.is_number()) return a.is_null() && b.is_null();
  return std::abs(a.get<double>() - b.get<double>()) <= 1e-6 * std::abs(b.get<double>());
}

// A value both sides give must agree; one side without it does not decide.
bool agrees(const json& set, const json& c, const char* key) {
  const json a = set.value(key, json()), b = c.value(key, json());
  return a.is_null() || b.is_null() || same_value(a, b);
}

// The finished cases spread as the set was: the same frequency, amplitude and traverse velocity
// (where both give one); a set spread without oscillation goes with the cases of no kinematics.
std::vector<const json*> matching_cases(const json& set, const json& cases) {
  std::vector<const json*> matches;
  for (const auto& c : cases) {
    if (!is_done(c) || !agrees(set, c, "traverse_velocity_mm_s")) continue;
    const bool still = c.value("kinematics_type", "") == "none";
    const bool same_motion =
        set.value("frequency_hz", json()).is_null()
            ? still
            : same_value(c.value("frequency_hz", json()), set["frequency_hz"]) &&
                  same_value(c.value("amplitude_um", json()), set.value("amplitude_um", json()));
    if (same_motion) matches.push_back(&c);
  }
  return matches;
}

void experiment_against_simulation(HtmlPage& page, const json& sets, const json& cases) {
  page.subheading("Experiment against simulation");
  page.paragraph(
      "Each set beside the finished case spread with the same frequency and amplitude. "
      "The packing fraction on one metric for both: the mean effective depth over the "
      "set's nominal thickness (an X-ray image gives no layer height); the simulation's "
      "own, over its actual mean layer height, beside it.");
  Rows rows;
  for (const auto& set : sets)
    for (const json* c : matching_cases(set, cases)) {
      const double nominal_um = set.value("nominal_thickness_um", 0.0);
      const json simulated_depth = c->value("effective_depth_mean_um", json());
      rows.push_back(
          {set.value("set", ""), c->value("case", ""), cell(set.value("coverage", json())),
           cell(c->value("coverage", json())), cell(set.value("effective_depth_mean_um", json())),
           cell(simulated_depth), cell(set.value("packing_fraction_mean", json())),
           simulated_depth.is_number() && nominal_um > 0.0
               ? format_number(simulated_depth.get<double>() / nominal_um)
               : "",
           cell(c->value("packing_fraction_mean", json())),
           cell(set.value("wavelength_mm", json())), cell(c->value("wavelength_mm", json()))});
    }
  if (rows.empty())
    return page.note(
        "no set matches a finished case in frequency, amplitude and traverse velocity");
  page.table({"set", "case", "coverage (exp.)", "coverage (sim.)", "mean depth um (exp.)",
              "mean depth um (sim.)", "depth / nominal (exp.)", "depth / nominal (sim.)",
              "packing over actual height (sim.)", "λ mm (exp.)", "λ mm (sim.)"},
             rows);
}

void experiment_section(HtmlPage& page, const fs::path& folder, const json& cases) {
  const json summary = read_json(folder / "summary.json");
  const json sets = summary.value("sets", json::array());
  page.heading("Experiment");
  page.facts({{"image set", fs::absolute(folder).lexically_normal().string()},
              {"manifest", summary.value("manifest", "")},
              {"parameter sets", std::to_string(sets.size())},
              {"images", std::to_string(summary.value("images", json::array()).size())}});
  std::vector<std::string> header;
  for (const char* column : set_columns)
    if (std::any_of(sets.begin(), sets.end(), [&](const json& s) { return s.contains(column); }))
      header.push_back(column);
  Rows rows;
  for (const auto& set : sets) {
    std::vector<std::string> row;
    for (const auto& column : header) row.push_back(cell(set.value(column, json())));
    rows.push_back(row);
  }
  page.table(header, rows);
  experiment_against_simulation(page, sets, cases);
}

void layers_section(HtmlPage& page, const fs::path& study, const json& cases) {
  page.heading("Layers");
  bool any = false;
  for (const auto& c : cases) {
    if (!is_done(c)) continue;
    std::vector<Figure> pictures;
    for (const auto& [file, what] : layer_pictures)
      if (const fs::path png = study / "cases" / c.value("case", "") / file; fs::exists(png))
        pictures.push_back({png, c.value("case", "") + ": " + what});
    if (pictures.empty()) continue;
    any = true;
    page.subheading(c.value("case", "") + ": " + parameters_text(c));
    page.gallery(pictures);
  }
  if (!any) page.note("no finished case has pictures of its layer (a spreading run draws them)");
}

void scenario_section(HtmlPage& page, const fs::path& study, const json& cases) {
  for (const auto& c : cases) {
    const fs::path scenario = study / "cases" / c.value("case", "") / "scenario.toml";
    if (!is_done(c) || !fs::exists(scenario)) continue;
    page.heading("Resolved scenario");
    page.paragraph("Every value " + c.value("case", "") +
                   " ran with, defaults filled in; the other cases differ from it in the "
                   "parameters of the cases table.");
    return page.preformatted(read_text(scenario));
  }
}

void provenance(HtmlPage& page, const StudyReportInputs& inputs) {
  page.heading("About this page");
  std::string command = "spreadsim report " + inputs.study.string();
  if (inputs.experiment) command += " --experiment " + inputs.experiment->string();
  page.facts({{"made", inputs.made_at},
              {"by", std::string("spreadsim ") + build_info::version + " (" + build_info::commit() +
                         ", " + build_info::build_type + " build)"},
              {"again", command}});
}

}  // namespace

std::string study_report_html(const StudyReportInputs& inputs) {
  const json summary = read_json(inputs.study / "summary.json");
  const json cases = summary.value("cases", json::array());
  HtmlPage page("Study " + summary.value("study", inputs.study.filename().string()));
  overview(page, inputs, summary, cases);
  figures(page, inputs);
  cases_table(page, cases);
  failed_cases(page, inputs.study, cases);
  wavelength_section(page, inputs);
  if (inputs.experiment) experiment_section(page, *inputs.experiment, cases);
  layers_section(page, inputs.study, cases);
  scenario_section(page, inputs.study, cases);
  provenance(page, inputs);
  return page.html();
}

}  // namespace spreadsim::report
