#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "core/error.hpp"
#include "io/run_folder.hpp"
#include "plot_script.hpp"
#include "report/study_report.hpp"

namespace spreadsim::cli {
namespace {

namespace fs = std::filesystem;

struct ReportArguments {
  std::string study;
  std::string experiment;
  std::string out;
  bool no_plots = false;
};

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", &utc);
  return text;
}

// The report replaces an older report at `out`, never anything else: not a folder without
// index.html, not the study or the experiment, nor a folder holding them.
void require_replaceable(const fs::path& out, const report::StudyReportInputs& inputs) {
  const auto inside = [&](const fs::path& folder) {
    const fs::path a = fs::weakly_canonical(folder), o = fs::weakly_canonical(out);
    const auto [end, _] = std::mismatch(o.begin(), o.end(), a.begin(), a.end());
    return end == o.end();
  };
  if (inside(inputs.study) || (inputs.experiment && inside(*inputs.experiment)))
    throw Error("--out " + out.string() +
                " is or holds the study or the image set; name a folder of its own");
  if (fs::exists(out) && !fs::exists(out / "index.html"))
    throw Error("--out " + out.string() +
                " exists and holds no report (index.html); name another folder");
}

void require_summary(const fs::path& folder, const std::string& what) {
  if (!fs::exists(folder / "summary.json"))
    throw Error((folder / "summary.json").string() + ": not there; " + what);
}

// A figure by one of the tools, drawn into the report folder; its absence is said on the page.
void draw(report::StudyReportInputs& inputs, const std::string& script,
          const std::string& arguments, const fs::path& data, const fs::path& png,
          const std::string& caption) {
  run_plot_script(script, "--output '" + png.string() + "' " + arguments, data, "report");
  if (fs::exists(png))
    inputs.figures.push_back({png, caption});
  else
    inputs.missing_figures.push_back("No figure by tools/" + script +
                                     ": it failed (it needs Debian's python3-matplotlib; run it "
                                     "by hand to see its error).");
}

void draw_figures(report::StudyReportInputs& inputs, const fs::path& folder) {
  draw(inputs, "plot_study.py", "", inputs.study, folder / "study.png",
       "Mean packing fraction against the equivalent rotational velocity, one line per kinematic "
       "(tools/plot_study.py).");
  if (inputs.experiment)
    draw(inputs, "plot_xray_set.py", "--study '" + inputs.study.string() + "'", *inputs.experiment,
         folder / "xray_set.png",
         "The image set with the simulated layers on the same axes: coverage and covered depth "
         "against frequency, CDFs, directional PSDs, peak wavelength against 1/(f A) with the C_f "
         "fit, and the packing fraction on one metric (tools/plot_xray_set.py --study).");
}

void report_command(const ReportArguments& a) {
  report::StudyReportInputs inputs;
  inputs.study = a.study;
  require_summary(inputs.study, "a study folder holds it once `spreadsim study` has ended");
  if (!a.experiment.empty()) {
    inputs.experiment = a.experiment;
    require_summary(*inputs.experiment,
                    "an image set's folder holds it (`spreadsim xray analyze-set`)");
  }
  const fs::path out = a.out.empty() ? inputs.study / "report" : fs::path(a.out);
  require_replaceable(out, inputs);
  io::RunFolder folder(out);
  if (!a.no_plots) draw_figures(inputs, folder.path());
  inputs.made_at = utc_now();
  const std::string html = report::study_report_html(inputs);
  const fs::path page = folder.file("index.html");
  std::ofstream(page, std::ios::binary) << html;
  if (!std::ifstream(page) || fs::file_size(page) != html.size())
    throw Error(page.string() + ": write failed");
  folder.commit();
  std::cout << "report: " << (out / "index.html").string() << "\n";
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto a = std::make_shared<ReportArguments>();
  CLI::App* cmd = app.add_subcommand(
      "report", "One self-contained HTML page of a study: figures, cases, fits, layers, scenario");
  cmd->add_option("study", a->study, "Study folder (the one `spreadsim study` wrote)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--experiment", a->experiment,
                  "An image set's folder (`spreadsim xray analyze-set`) to put beside the study")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", a->out,
                  "Folder to write index.html into, replacing an older report there (default: "
                  "STUDY/report)");
  cmd->add_flag("--no-plots", a->no_plots, "No figures by the tools/ scripts (matplotlib)");
  cmd->callback([a] { report_command(*a); });
}

}  // namespace spreadsim::cli
