#include "report/html_page.hpp"

#include <array>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "core/error.hpp"
#include "report/base64.hpp"

namespace spreadsim::report {
namespace {

constexpr std::string_view style = R"(
body { font: 15px/1.45 system-ui, sans-serif; color: #1d232a; max-width: 1180px; margin: 2em auto; padding: 0 1.2em; }
h1 { font-size: 1.7em; margin-bottom: .2em; }
h2 { font-size: 1.3em; border-bottom: 1px solid #cfd6dd; padding-bottom: .2em; margin-top: 2em; }
h3 { font-size: 1.05em; margin-top: 1.4em; }
table { border-collapse: collapse; font-size: 13px; margin: .6em 0; display: block; overflow-x: auto; }
th, td { border: 1px solid #d5dbe1; padding: .25em .55em; white-space: nowrap; }
th { background: #eef2f5; text-align: left; }
td.number { text-align: right; font-variant-numeric: tabular-nums; }
tr:nth-child(even) td { background: #f8fafb; }
dl { display: grid; grid-template-columns: max-content auto; gap: .15em 1.2em; }
dt { color: #55616d; } dd { margin: 0; }
pre { background: #f4f6f8; border: 1px solid #d5dbe1; padding: .8em; font-size: 12px; overflow-x: auto; }
.note { color: #6b4e00; background: #fff8e1; border-left: 4px solid #e0b000; padding: .4em .8em; }
figure { margin: 1em 0; } figure img { max-width: 100%; height: auto; }
figcaption { font-size: 13px; color: #55616d; }
.gallery { display: flex; flex-wrap: wrap; gap: 1em; }
.gallery figure { flex: 1 1 340px; max-width: 560px; margin: 0; }
)";

std::string read_png(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot read the figure");
  std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0)
    throw Error(file.string() + ": not a PNG image");
  return bytes;
}

bool reads_as_number(const std::string& cell) {
  if (cell.empty() || std::isspace(static_cast<unsigned char>(cell.front()))) return false;
  char* end = nullptr;
  std::strtod(cell.c_str(), &end);
  return *end == '\0' || *end == ' ';  // "0.37" and "0.37 ± 0.02"
}

std::string figure_html(const Figure& figure) {
  return "<figure><img alt=\"" + escape_html(figure.caption) + "\" src=\"data:image/png;base64," +
         base64(read_png(figure.png)) + "\"><figcaption>" + escape_html(figure.caption) +
         "</figcaption></figure>\n";
}

}  // namespace

std::string escape_html(std::string_view text) {
  std::string safe;
  safe.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        safe += "&amp;";
        break;
      case '<':
        safe += "&lt;";
        break;
      case '>':
        safe += "&gt;";
        break;
      case '"':
        safe += "&quot;";
        break;
      case '\'':
        safe += "&#39;";
        break;
      default:
        safe += c;
    }
  }
  return safe;
}

HtmlPage::HtmlPage(std::string title) : title_(std::move(title)) {}

void HtmlPage::heading(std::string_view text) {
  body_ += "<h2>" + escape_html(text) + "</h2>\n";
}

void HtmlPage::subheading(std::string_view text) {
  body_ += "<h3>" + escape_html(text) + "</h3>\n";
}

void HtmlPage::paragraph(std::string_view text) {
  body_ += "<p>" + escape_html(text) + "</p>\n";
}

void HtmlPage::note(std::string_view text) {
  body_ += "<p class=\"note\">" + escape_html(text) + "</p>\n";
}

void HtmlPage::facts(const std::vector<std::pair<std::string, std::string>>& pairs) {
  body_ += "<dl>\n";
  for (const auto& [label, value] : pairs)
    body_ += "<dt>" + escape_html(label) + "</dt><dd>" + escape_html(value) + "</dd>\n";
  body_ += "</dl>\n";
}

void HtmlPage::table(const std::vector<std::string>& header,
                     const std::vector<std::vector<std::string>>& rows) {
  body_ += "<table>\n<tr>";
  for (const auto& name : header) body_ += "<th>" + escape_html(name) + "</th>";
  body_ += "</tr>\n";
  for (const auto& row : rows) {
    body_ += "<tr>";
    for (const auto& cell : row)
      body_ +=
          (reads_as_number(cell) ? "<td class=\"number\">" : "<td>") + escape_html(cell) + "</td>";
    body_ += "</tr>\n";
  }
  body_ += "</table>\n";
}

void HtmlPage::preformatted(std::string_view text) {
  body_ += "<pre>" + escape_html(text) + "</pre>\n";
}

void HtmlPage::figure(const Figure& figure) {
  body_ += figure_html(figure);
}

void HtmlPage::gallery(const std::vector<Figure>& figures) {
  body_ += "<div class=\"gallery\">\n";
  for (const auto& figure : figures) body_ += figure_html(figure);
  body_ += "</div>\n";
}

std::string HtmlPage::html() const {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta "
         "name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
         escape_html(title_) + "</title>\n<style>" + std::string(style) + "</style>\n</head>\n" +
         "<body>\n<h1>" + escape_html(title_) + "</h1>\n" + body_ + "</body>\n</html>\n";
}

}  // namespace spreadsim::report
