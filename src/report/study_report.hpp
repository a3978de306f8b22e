#pragma once
// The page of a study (`spreadsim report`): what ran and with which spreadsim, the figures, each
// case's parameters and layer metrics, the defect-wavelength fit, the layers' pictures, an
// experiment's image set against the simulated layers, and the resolved scenario.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "report/html_page.hpp"

namespace spreadsim::report {

struct StudyReportInputs {
  std::filesystem::path study;                      // a study folder: summary.json, cases/
  std::optional<std::filesystem::path> experiment;  // an `xray analyze-set` folder
  std::vector<Figure> figures;                      // drawn by the tools, shown first
  std::vector<std::string> missing_figures;         // why a figure is not there, said on the page
  std::string made_at;                              // when the page was made, as it is shown
};

// Throws spreadsim::Error naming the file when the study or experiment folder has no readable
// summary.json.
std::string study_report_html(const StudyReportInputs& inputs);

}  // namespace spreadsim::report
