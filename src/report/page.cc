// HTML page writer (see page.h)
#include "report/page.h"

#include <cstdio>
#include <fstream>

#include "sim/error.h"

namespace kubir::report {

std::string Escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else
      o += c;
  }
  return o;
}

std::string Format(double v, const char* fmt) {
  char b[64];
  std::snprintf(b, sizeof(b), fmt, v);
  return b;
}

Page::Page(const std::string& title, const std::string& heading) {
  h_ << "<!doctype html><html><head><meta charset='utf-8'><title>"
     << Escape(title)
     << "</title><style>"
        "body{font-family:sans-serif;max-width:1060px;margin:2em "
        "auto;color:#222}"
        "table{border-collapse:collapse;margin:1em 0}td,th{padding:3px "
        "10px;border-bottom:1px solid #ddd;text-align:right}"
        "td:first-child,th:first-child{text-align:left}.bad{color:#b00;font-"
        "weight:bold}.ok{color:#070}"
        "img{max-width:100%;border:1px solid #eee;margin:6px "
        "0}</style></head><body>";
  h_ << "<h1>" << Escape(heading) << "</h1>";
}

void Page::Heading(int level, const std::string& text) {
  h_ << "<h" << level << ">" << Escape(text) << "</h" << level << ">";
}

void Page::Paragraph(const std::string& html, const std::string& cls) {
  h_ << (cls.empty() ? "<p>" : "<p class='" + cls + "'>") << html << "</p>";
}

void Page::Image(const std::string& src) { h_ << "<img src='" << src << "'>"; }

void Page::Table(const std::vector<std::string>& header,
                 const std::vector<std::vector<Cell>>& rows) {
  h_ << "<table><tr>";
  for (const std::string& c : header) h_ << "<th>" << Escape(c) << "</th>";
  h_ << "</tr>";
  for (const std::vector<Cell>& row : rows) {
    h_ << "<tr>";
    for (const Cell& c : row) {
      h_ << (c.cls.empty() ? "<td>" : "<td class='" + c.cls + "'>") << c.html
         << "</td>";
    }
    h_ << "</tr>";
  }
  h_ << "</table>";
}

void Page::Raw(const std::string& html) { h_ << html; }

void Page::Write(const std::string& path, const std::string& footer_html,
                 const std::string& who) {
  const std::string partial = path + ".partial";
  {
    std::ofstream out(partial);
    out << h_.str() << "<p style='color:#888'>" << footer_html
        << "</p></body></html>\n";
    out.close();
    if (!out) {
      std::remove(partial.c_str());
      throw Error(who + ": cannot write '" + path + "'");
    }
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    std::remove(partial.c_str());
    throw Error(who + ": cannot write '" + path + "'");
  }
}

}  // namespace kubir::report
