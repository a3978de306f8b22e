// spreadsim xray analyze-set: every image pair of a manifest analysed as `xray analyze` does, then
// each parameter set's repeats summarised together: pooled CDF, mean PSD, their peak wavelengths,
// and the repeats' spread, in summary.csv/json with the columns of a study summary.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numeric>

#include "core/error.hpp"
#include "io/map_report.hpp"
#include "io/report_files.hpp"
#include "io/run_folder.hpp"
#include "xray/image_set.hpp"
#include "xray_image_analysis.hpp"

namespace spreadsim::cli {
namespace {

namespace fs = std::filesystem;

struct AnalyzeSetArguments {
  std::string manifest;
  ImageAnalysisOptions options;
  std::string out;
};

nlohmann::json optional_json(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

// The parameters of a manifest row, under the study summary's names.
nlohmann::json parameters_of(const xray::ManifestRow& r) {
  return {{"frequency_hz", optional_json(r.frequency_hz)},
          {"amplitude_um", optional_json(r.amplitude_um)},
          {"amplitude_mm", r.amplitude_um ? nlohmann::json(*r.amplitude_um * 1e-3) : nullptr},
          {"traverse_velocity_mm_s", optional_json(r.traverse_velocity_mm_s)},
          {"nominal_thickness_um", r.nominal_thickness_um}};
}

// Mean and (sample) standard deviation over the repeats of one metric; null where a repeat has
// none (no peak in the band).
void add_spread(nlohmann::json& row, const std::vector<nlohmann::json>& repeats,
                const std::string& key) {
  std::vector<double> values;
  for (const auto& m : repeats)
    if (m[key].is_number()) values.push_back(m[key].get<double>());
  if (values.size() != repeats.size()) return;
  const double mean = std::accumulate(values.begin(), values.end(), 0.0) / values.size();
  double squares = 0.0;
  for (const double v : values) squares += (v - mean) * (v - mean);
  row[key + "_repeats_mean"] = mean;
  row[key + "_repeats_std"] =
      values.size() > 1 ? nlohmann::json(std::sqrt(squares / (values.size() - 1))) : nullptr;
}

const std::vector<std::string> per_image_keys{"coverage",
                                              "effective_depth_mean_um",
                                              "effective_depth_mean_covered_um",
                                              "packing_fraction_mean",
                                              "psd_peak_wavelength_mm_total",
                                              "psd_peak_wavelength_mm_spreading",
                                              "psd_peak_wavelength_mm_transverse"};

// Analyses the set's pairs into images/, summarises them into sets/<name>/; returns its row.
nlohmann::json analyze_set(const xray::ParameterSet& set,
                           const std::vector<xray::ManifestRow>& rows, const AnalyzeSetArguments& a,
                           const process::ResolvedConversion& conversion, const fs::path& out,
                           nlohmann::json& image_rows) {
  std::vector<process::AnalyzedImage> images;
  std::vector<nlohmann::json> metrics;
  for (const std::size_t k : set.rows) {
    const xray::ManifestRow& r = rows[k];
    const std::string name = set.name + "_" + r.repeat;
    const fs::path folder = out / "images" / name;
    fs::create_directories(folder);
    const ImagePair pair{r.powder.string(), r.bare.string(), r.dark ? r.dark->string() : "",
                         r.nominal_thickness_um};
    images.push_back(analyze_image_into(pair, a.options, conversion, folder, "analyze-set"));
    nlohmann::json row = {{"image", name},
                          {"set", set.name},
                          {"repeat", r.repeat},
                          {"powder", io::absolute_path(r.powder)}};
    row.update(parameters_of(r));
    for (const auto& key : per_image_keys) row[key] = images.back().metrics[key];
    image_rows.push_back(row);
    metrics.push_back(images.back().metrics);
  }
  std::vector<const analysis::Map2D*> maps;
  std::vector<const analysis::RadialSpectrum*> spectra;
  for (const auto& image : images) {
    maps.push_back(&image.layer.effective_depth);
    spectra.push_back(&image.layer.depth.spectrum);
  }
  const auto& settings = images.front().settings;
  const analysis::MapSummary summary = xray::summarise_set(set.name, maps, spectra, settings);
  nlohmann::json row = {{"set", set.name}, {"repeats", set.rows.size()}};
  row.update(parameters_of(rows[set.rows.front()]));
  row.update(io::depth_statistics_metrics(summary, settings));
  row["packing_fraction_mean"] =
      summary.statistics.mean / (rows[set.rows.front()].nominal_thickness_um * 1e-6);
  // The study summary's wavelength: the total PSD's peak, which xray fit-wavelength reads.
  row["wavelength_mm"] = row["psd_peak_wavelength_mm_total"];
  for (const auto& key : per_image_keys) add_spread(row, metrics, key);
  const fs::path folder = out / "sets" / set.name;
  fs::create_directories(folder);
  io::write_depth_tables(folder, summary);
  io::write_json_file(folder / "set.json", row);
  return row;
}

std::vector<std::string> columns_of(const nlohmann::json& rows) {
  std::vector<std::string> columns;
  for (const auto& row : rows)
    for (const auto& [key, value] : row.items())
      if (!value.is_structured() && std::find(columns.begin(), columns.end(), key) == columns.end())
        columns.push_back(key);
  return columns;
}

void analyze_set_command(const AnalyzeSetArguments& a) {
  const auto rows = xray::read_image_manifest(a.manifest);
  const auto sets = xray::parameter_sets(rows);
  const auto conversion = process::resolve_conversion(a.options.conversion, "analyze-set");
  const fs::path out =
      a.out.empty() ? fs::path(a.manifest).parent_path() / "xray_set" : fs::path(a.out);
  io::RunFolder folder(out);
  nlohmann::json set_rows = nlohmann::json::array(), image_rows = nlohmann::json::array();
  for (const auto& set : sets) {
    std::cerr << "spreadsim xray analyze-set: " << set.name << " (" << set.rows.size()
              << " repeats)\n";
    set_rows.push_back(analyze_set(set, rows, a, conversion, folder.path(), image_rows));
  }
  io::write_rows_csv(folder.file("summary.csv"), columns_of(set_rows), set_rows);
  io::write_rows_csv(folder.file("images.csv"), columns_of(image_rows), image_rows);
  nlohmann::json summary = {
      {"manifest", io::absolute_path(a.manifest)}, {"sets", set_rows}, {"images", image_rows}};
  summary.update(conversion.record);
  io::write_json_file(folder.file("summary.json"), summary);
  folder.commit();
  std::cout << "xray set folder: " << out.string() << "\n";
  for (const auto& row : set_rows)
    std::cout << row["set"].get<std::string>() << ": repeats " << row["repeats"] << ", coverage "
              << row["coverage"] << ", effective_depth_mean_um " << row["effective_depth_mean_um"]
              << ", wavelength_mm " << row["wavelength_mm"] << "\n";
}

}  // namespace

void add_xray_analyze_set_command(CLI::App& xray) {
  auto a = std::make_shared<AnalyzeSetArguments>();
  CLI::App* cmd = xray.add_subcommand(
      "analyze-set",
      "Image sets: every pair of a manifest, then each parameter set's repeats together");
  cmd->add_option("manifest", a->manifest,
                  "CSV: powder, bare, [dark], [frequency_hz], [amplitude_um], "
                  "[traverse_velocity_mm_s], nominal_thickness_um, repeat (paths relative to it)")
      ->required()
      ->check(CLI::ExistingFile);
  add_image_analysis_options(cmd, a->options);
  cmd->add_option("--out", a->out, "Folder to write (default: xray_set/ beside the manifest)");
  cmd->callback([a] { analyze_set_command(*a); });
}

}  // namespace spreadsim::cli
