// `spreadsim report`: the page of a study holds its cases, the C_f fit of its layers, its failed
// cases' errors, the layers' pictures inside the page, an image set against the simulated layers,
// and the resolved scenario; bad folders are refused with nothing written; the page renders in
// headless Chromium with every image loaded.
#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>

#include "cli_fixture.hpp"
#include "io/png_image.hpp"
#include "report/base64.hpp"
#include "report/html_page.hpp"
#include "tiny_study.hpp"

namespace spreadsim::test {
namespace {

namespace fs = std::filesystem;

TEST(Base64, EncodesTheRfc4648Vectors) {
  EXPECT_EQ(report::base64(""), "");
  EXPECT_EQ(report::base64("f"), "Zg==");
  EXPECT_EQ(report::base64("fo"), "Zm8=");
  EXPECT_EQ(report::base64("foo"), "Zm9v");
  EXPECT_EQ(report::base64("foob"), "Zm9vYg==");
  EXPECT_EQ(report::base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(report::base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(report::base64(std::string("\xff\xfe\x00", 3)), "//4A");  // high bits and a zero byte
}

class ReportPage : public CliTest {};

TEST_F(ReportPage, EscapesTextAndCarriesItsFiguresInside) {
  const fs::path png = dir_ / "dot.png";
  io::write_png_rgb(png, io::RgbImage(3, 2, {10, 20, 30}));
  report::HtmlPage page("A <b>&</b> \"study\"");
  page.table({"case", "coverage"}, {{"<script>", "0.5"}});
  page.figure({png, "a dot's 'caption'"});
  const std::string html = page.html();
  EXPECT_NE(html.find("<title>A &lt;b&gt;&amp;&lt;/b&gt; &quot;study&quot;</title>"),
            std::string::npos);
  EXPECT_NE(html.find("<td>&lt;script&gt;</td><td class=\"number\">0.5</td>"), std::string::npos);
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_NE(html.find("alt=\"a dot&#39;s &#39;caption&#39;\""), std::string::npos);
  const std::string bytes = text_of(png);
  EXPECT_NE(html.find("src=\"data:image/png;base64," + report::base64(bytes) + "\""),
            std::string::npos);
  // What is not a PNG is refused, naming it.
  const fs::path text = write("fake.png", "not an image");
  try {
    page.figure({text, "fake"});
    FAIL() << "a text file was taken for a PNG";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("fake.png: not a PNG image"), std::string::npos);
  }
}

class ReportCli : public CliTest {
 protected:
  // A study folder as `spreadsim study` leaves it: two transverse-oscillation layers with the
  // wavelengths of C_f = 8,700 mm um/s (lambda f A: 0.5 x 200 x 87 and 0.25 x 400 x 87) and a
  // failed case.
  fs::path write_study() const {
    write("study/summary.json", R"({"study": "wave_study", "base": "base.toml", "cases": [
      {"case": "case_0000", "state": "done", "parameters": {"kinematics.rpm": "250.0"},
       "kinematics_type": "transverse_oscillation", "frequency_hz": 200.0, "amplitude_um": 87.0,
       "traverse_velocity_mm_s": 25.0, "wavelength_mm": 0.5, "coverage": 0.875,
       "effective_depth_mean_um": 25.0, "packing_fraction_mean": 0.37, "wall_time_s": 1800.0},
      {"case": "case_0001", "state": "done", "parameters": {"kinematics.rpm": "500.0"},
       "kinematics_type": "transverse_oscillation", "frequency_hz": 400.0, "amplitude_um": 87.0,
       "traverse_velocity_mm_s": 25.0, "wavelength_mm": 0.25, "coverage": 0.9,
       "effective_depth_mean_um": 30.0, "packing_fraction_mean": 0.4, "wall_time_s": 1800.0},
      {"case": "case_0002", "state": "failed", "parameters": {"kinematics.rpm": "750.0"}}]})");
    write("study/summary.csv",
          "case,state,kinematics.rpm,kinematics_type,frequency_hz,amplitude_um,"
          "traverse_velocity_mm_s,wavelength_mm,equivalent_rpm,packing_fraction_mean\n"
          "case_0000,done,250.0,transverse_oscillation,200,87,25,0.5,250,0.37\n"
          "case_0001,done,500.0,transverse_oscillation,400,87,25,0.25,500,0.4\n"
          "case_0002,failed,750.0,,,,,,,\n");
    write("study/cases/case_0000/metrics.json",
          R"({"spreadsim_version": "0.1.0", "spreadsim_commit": "abc123"})");
    write("study/cases/case_0001/metrics.json",
          R"({"spreadsim_version": "0.1.0", "spreadsim_commit": "abc123"})");
    write("study/cases/case_0000/scenario.toml", "[kinematics]\ntype = 'transverse_oscillation'\n");
    io::write_png_rgb(dir_ / "study/cases/case_0000/layer_top.png", io::RgbImage(8, 4));
    io::write_png_rgb(dir_ / "study/cases/case_0001/effective_depth.png", io::RgbImage(8, 4));
    write("study/cases/case_0002.failed", "exit status 3: the run went unstable at t = 0.2 s\n");
    return dir_ / "study";
  }
  // An image set as `xray analyze-set` leaves it: one set spread as case_0000 was.
  fs::path write_set() const {
    write("set/summary.json", R"({"manifest": "manifest.csv", "images": [{}, {}], "sets": [
      {"set": "set_01", "frequency_hz": 200.0, "amplitude_um": 87.0, "nominal_thickness_um": 50.0,
       "repeats": 2, "coverage": 0.8, "effective_depth_mean_um": 20.0,
       "packing_fraction_mean": 0.4, "wavelength_mm": 0.45}]})");
    write("set/summary.csv", "set,frequency_hz,amplitude_um,wavelength_mm\nset_01,200,87,0.45\n");
    return dir_ / "set";
  }
  std::string page() const { return text_of(dir_ / "report" / "index.html"); }
};

TEST_F(ReportCli, APageOfTheStudysCasesFitsLayersAndScenario) {
  const fs::path study = write_study();
  ASSERT_EQ(run("report " + study.string() + " --no-plots --out " + (dir_ / "report").string()), 0)
      << stderr_text();
  const std::string html = page();
  EXPECT_NE(html.find("<h1>Study wave_study</h1>"), std::string::npos);
  EXPECT_NE(html.find("3: 2 done, 1 failed"), std::string::npos);
  EXPECT_NE(html.find("<dd>60 min</dd>"), std::string::npos);  // 2 x 1,800 s
  EXPECT_NE(html.find("spreadsim 0.1.0 (abc123)"), std::string::npos);
  EXPECT_NE(html.find("<td>case_0001</td><td>done</td><td class=\"number\">500.0</td>"),
            std::string::npos);
  // lambda = C_f / (f A) through both layers exactly: no error to speak of, R^2 = 1.
  std::smatch fit;
  ASSERT_TRUE(std::regex_search(html, fit,
                                std::regex("<td class=\"number\">8700 ± ([^<]+)</td><td "
                                           "class=\"number\">1</td>")))
      << html;
  EXPECT_LT(std::stod(fit[1]), 1e-9);
  EXPECT_NE(html.find("the run went unstable at t = 0.2 s"), std::string::npos);
  EXPECT_NE(html.find("case_0000: top view of the layer"), std::string::npos);
  EXPECT_NE(html.find("case_0001: simulated X-ray effective depth"), std::string::npos);
  EXPECT_EQ(std::regex_search(html, std::regex("src=\"(?!data:image/png;base64,)")), false)
      << "every image is inside the page";
  EXPECT_NE(html.find("type = &#39;transverse_oscillation&#39;"), std::string::npos);
  EXPECT_NE(html.find("spreadsim report " + study.string()), std::string::npos);
}

TEST_F(ReportCli, AnImageSetGoesBesideTheCaseSpreadAsItWas) {
  const fs::path study = write_study(), set = write_set();
  ASSERT_EQ(run("report " + study.string() + " --experiment " + set.string() +
                " --no-plots --out " + (dir_ / "report").string()),
            0)
      << stderr_text();
  const std::string html = page();
  // Coverage 0.8 against 0.875, depth 20 against 25 um, depth over the 50 um nominal thickness
  // 0.4 against 0.5, the simulation's own packing 0.37, wavelengths 0.45 against 0.5 mm.
  EXPECT_NE(html.find("<td>set_01</td><td>case_0000</td><td class=\"number\">0.8</td><td "
                      "class=\"number\">0.875</td><td class=\"number\">20</td><td "
                      "class=\"number\">25</td><td class=\"number\">0.4</td><td "
                      "class=\"number\">0.5</td><td class=\"number\">0.37</td><td "
                      "class=\"number\">0.45</td><td class=\"number\">0.5</td>"),
            std::string::npos)
      << html;
  // One set is too few for the experiment's own fit, and the page says so.
  EXPECT_NE(html.find("experiment: 1 transverse-oscillation runs"), std::string::npos);
}

TEST_F(ReportCli, ASetGoesOnlyBesideCasesOfItsTraverseVelocity) {
  const fs::path study = write_study();
  write("study/summary.json", R"({"study": "speeds", "cases": [
    {"case": "case_0000", "state": "done", "frequency_hz": 200.0, "amplitude_um": 87.0,
     "traverse_velocity_mm_s": 25.0, "coverage": 0.875},
    {"case": "case_0001", "state": "done", "frequency_hz": 200.0, "amplitude_um": 87.0,
     "traverse_velocity_mm_s": 50.0, "coverage": 0.7}]})");
  const fs::path set = write_set();
  write("set/summary.json", R"({"sets": [{"set": "set_01", "frequency_hz": 200.0,
    "amplitude_um": 87.0, "traverse_velocity_mm_s": 50.0, "coverage": 0.8}]})");
  ASSERT_EQ(run("report " + study.string() + " --experiment " + set.string() +
                " --no-plots --out " + (dir_ / "report").string()),
            0)
      << stderr_text();
  EXPECT_NE(page().find("<td>set_01</td><td>case_0001</td>"), std::string::npos) << page();
  EXPECT_EQ(page().find("<td>set_01</td><td>case_0000</td>"), std::string::npos);
}

TEST_F(ReportCli, NothingButAnOlderReportIsReplaced) {
  const fs::path study = write_study();
  const auto report_into = [&](const fs::path& out) {
    return run("report " + study.string() + " --no-plots --out " + out.string());
  };
  write("theirs/notes.txt", "keep me");
  EXPECT_EQ(report_into(dir_ / "theirs"), 1);
  EXPECT_NE(stderr_text().find("holds no report (index.html)"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "theirs" / "notes.txt"));
  EXPECT_EQ(report_into(study), 1);
  EXPECT_EQ(report_into(dir_), 1);
  EXPECT_NE(stderr_text().find("is or holds the study"), std::string::npos);
  EXPECT_TRUE(fs::exists(study / "summary.json"));
  // An older report is replaced.
  ASSERT_EQ(report_into(dir_ / "report"), 0) << stderr_text();
  EXPECT_EQ(report_into(dir_ / "report"), 0) << stderr_text();
}

TEST_F(ReportCli, FoldersWithoutASummaryOrWithABadOneWriteNothing) {
  const fs::path out = dir_ / "report";
  fs::create_directories(dir_ / "empty");
  EXPECT_EQ(run("report " + (dir_ / "empty").string() + " --no-plots --out " + out.string()), 1);
  EXPECT_NE(stderr_text().find("empty/summary.json: not there"), std::string::npos)
      << stderr_text();
  write("broken/summary.json", "{\"study\": ");
  EXPECT_EQ(run("report " + (dir_ / "broken").string() + " --no-plots --out " + out.string()), 1);
  EXPECT_NE(stderr_text().find("broken/summary.json: not valid JSON"), std::string::npos);
  const fs::path study = write_study();
  write("study/cases/case_0000/layer_top.png", "truncated");
  EXPECT_EQ(run("report " + study.string() + " --no-plots --out " + out.string()), 1);
  EXPECT_NE(stderr_text().find("layer_top.png: not a PNG image"), std::string::npos);
  EXPECT_EQ(run("report " + study.string() + " --experiment " + (dir_ / "empty").string() +
                " --no-plots --out " + out.string()),
            1);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(fs::directory_iterator(dir_ / "empty"), fs::directory_iterator());
}

TEST_F(ReportCli, AStudyRunHereReadsBack) {
  write_tiny_base(dir_, "1e-4");
  const fs::path study_file = write("study.toml",
                                    "name = \"tiny\"\nbase = \"tiny/base.toml\"\n[[axis]]\n"
                                    "key = \"material.restitution\"\nvalues = [0.5, 0.8]\n");
  ASSERT_EQ(run("study " + study_file.string() + " --out " + (dir_ / "study").string() +
                " --workers 1 --quiet"),
            0)
      << stderr_text();
  ASSERT_EQ(run("report " + (dir_ / "study").string() + " --no-plots"), 0) << stderr_text();
  const std::string html = text_of(dir_ / "study" / "report" / "index.html");
  EXPECT_NE(html.find("<td>case_0001</td><td>done</td><td class=\"number\">0.8</td>"),
            std::string::npos);
  EXPECT_NE(html.find("no finished case has pictures of its layer"), std::string::npos);
  EXPECT_NE(html.find("Resolved scenario"), std::string::npos);
}

// The page, opened by a page beside it in headless Chromium, reports how many of its images
// decoded: every one must.
TEST_F(ReportCli, RendersInChromiumWithEveryImageLoaded) {
  if (std::system("command -v chromium >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "chromium is not installed: the page is not rendered";
  const fs::path study = write_study(), set = write_set();
  ASSERT_EQ(run("report " + study.string() + " --experiment " + set.string() + " --out " +
                (dir_ / "report").string()),
            0)
      << stderr_text();
  write("check.html",
        "<!DOCTYPE html><html><body><iframe id=\"page\" src=\"report/index.html\"></iframe>"
        "<p id=\"result\">not loaded</p><script>document.getElementById('page').onload = "
        "function () { const images = Array.from(this.contentDocument.images); "
        "document.getElementById('result').textContent = 'images ' + images.length + ' decoded ' "
        "+ images.filter(i => i.complete && i.naturalWidth > 0).length + ' title ' + "
        "this.contentDocument.title; };</script></body></html>");
  const std::string command =
      // --disable-dev-shm-usage: containers often give /dev/shm too little for Chromium.
      "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-dev-shm-usage "
      "--allow-file-access-from-files --virtual-time-budget=10000 "
      "--user-data-dir=" +
      (dir_ / "chromium").string() + " --dump-dom file://" + (dir_ / "check.html").string() + " >" +
      (dir_ / "dom.html").string() + " 2>/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::smatch match;
  const std::string dom = text_of(dir_ / "dom.html");
  ASSERT_TRUE(
      std::regex_search(dom, match, std::regex("images (\\d+) decoded (\\d+) title ([^<]*)")))
      << dom;
  // Two layer pictures, and the figures matplotlib drew (where it is installed).
  const int figures =
      fs::exists(dir_ / "report" / "study.png") + fs::exists(dir_ / "report" / "xray_set.png");
  EXPECT_EQ(std::stoi(match[1]), 2 + figures);
  EXPECT_EQ(match[2], match[1]);
  EXPECT_EQ(match[3], "Study wave_study");
}

}  // namespace
}  // namespace spreadsim::test
