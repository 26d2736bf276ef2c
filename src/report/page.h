// HTML pages of `kubir report` and `kubir thesis`: one style, escaped text,
// tables and images, written whole or not at all.
#ifndef KUBIR_REPORT_PAGE_H_
#define KUBIR_REPORT_PAGE_H_

#include <sstream>
#include <string>
#include <vector>

namespace kubir::report {

// text with <, > and & escaped
std::string Escape(const std::string& s);

// a number printed with a printf format ("%.4g" by default)
std::string Format(double v, const char* fmt = "%.4g");

// one table cell: `html` is already escaped; `cls` a CSS class (ok, bad)
struct Cell {
  std::string html, cls = "";
};

class Page {
 public:
  // <head> with the shared style and `title`, then <h1>heading</h1>
  Page(const std::string& title, const std::string& heading);

  void Heading(int level, const std::string& text);  // <hN>, escaped
  // a paragraph of html (not escaped), with an optional class
  void Paragraph(const std::string& html, const std::string& cls = "");
  void Image(const std::string& src);
  // header cells escaped; every row as wide as the header
  void Table(const std::vector<std::string>& header,
             const std::vector<std::vector<Cell>>& rows);
  void Raw(const std::string& html);

  // the page with `footer_html` in a grey paragraph at the end; written to
  // `path` through `path`.partial (no half-written page under `path`);
  // throws kubir::Error naming the file
  void Write(const std::string& path, const std::string& footer_html,
             const std::string& who);

 private:
  std::ostringstream h_;
};

}  // namespace kubir::report

#endif  // KUBIR_REPORT_PAGE_H_
