#pragma once
// One self-contained HTML page: headings, text, tables, preformatted text and PNG figures carried
// inside the page as data URIs, so that it reads offline and travels as a single file.
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace spreadsim::report {

// Text made safe for HTML content and attribute values.
std::string escape_html(std::string_view text);

struct Figure {
  std::filesystem::path png;
  std::string caption;
};

class HtmlPage {
 public:
  explicit HtmlPage(std::string title);

  void heading(std::string_view text);     // a section
  void subheading(std::string_view text);  // within a section
  void paragraph(std::string_view text);
  void note(std::string_view text);  // what a section lacks and why, set apart
  // Label and value pairs, one per line.
  void facts(const std::vector<std::pair<std::string, std::string>>& pairs);
  // Cells that read as numbers are right-aligned.
  void table(const std::vector<std::string>& header,
             const std::vector<std::vector<std::string>>& rows);
  void preformatted(std::string_view text);
  // Throws spreadsim::Error naming the file when it cannot be read or is no PNG.
  void figure(const Figure& figure);
  // Figures side by side, wrapping to the page width.
  void gallery(const std::vector<Figure>& figures);

  std::string html() const;

 private:
  std::string title_, body_;
};

}  // namespace spreadsim::report
