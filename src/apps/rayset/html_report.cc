#include "apps/rayset/html_report.h"

#include <fstream>

#include <fmt/format.h>

#include "rayset/core/error.h"
#include "rayset/core/io/atomic_file.h"

namespace rayset::cli {

std::string HtmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

HtmlReport::HtmlReport(std::string title) : title_(std::move(title)) {}

void HtmlReport::Section(const std::string& heading, const std::string& text) {
  body_ += fmt::format("<h2>{}</h2>\n", HtmlEscape(heading));
  if (!text.empty()) Paragraph(text);
}

void HtmlReport::Paragraph(const std::string& text) {
  body_ += fmt::format("<p>{}</p>\n", HtmlEscape(text));
}

void HtmlReport::Images(const std::vector<Figure>& figures, int columns, int width_px) {
  body_ += fmt::format("<div class=\"grid\" style=\"grid-template-columns: repeat({}, {}px)\">\n",
                       columns, width_px);
  for (const Figure& f : figures)
    body_ += fmt::format(
        "<figure><a href=\"{0}\"><img src=\"{0}\" width=\"{1}\" alt=\"{2}\"></a>"
        "<figcaption>{2}</figcaption></figure>\n",
        HtmlEscape(f.path), width_px, HtmlEscape(f.caption));
  body_ += "</div>\n";
}

void HtmlReport::Table(const std::vector<std::string>& header,
                       const std::vector<std::vector<std::string>>& rows) {
  body_ += "<table>\n<tr>";
  for (const std::string& h : header) body_ += "<th>" + HtmlEscape(h) + "</th>";
  body_ += "</tr>\n";
  for (const auto& row : rows) {
    body_ += "<tr>";
    for (const std::string& cell : row) body_ += "<td>" + HtmlEscape(cell) + "</td>";
    body_ += "</tr>\n";
  }
  body_ += "</table>\n";
}

void HtmlReport::Video(const std::string& path, const std::string& caption) {
  body_ += fmt::format(
      "<figure><video src=\"{0}\" controls loop muted width=\"480\"></video>"
      "<figcaption>{1} (<a href=\"{0}\">file</a>)</figcaption></figure>\n",
      HtmlEscape(path), HtmlEscape(caption));
}

void HtmlReport::Preformatted(const std::string& text) {
  body_ += "<pre>" + HtmlEscape(text) + "</pre>\n";
}

void HtmlReport::Write(const std::string& path) const {
  AtomicFile output(path);
  output.OpenStream()
      << "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>" << HtmlEscape(title_)
      << "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;}"
         ".grid{display:grid;gap:8px;}figure{margin:0;}figcaption{font-size:12px;}"
         "table{border-collapse:collapse;}td,th{border:1px solid #ccc;padding:3px 8px;"
         "text-align:right;}pre{background:#f4f4f4;padding:6px;overflow-x:auto;}</style></"
         "head>\n<body>\n<h1>"
      << HtmlEscape(title_) << "</h1>\n"
      << body_ << "</body></html>\n";
  output.Commit();
}

}  // namespace rayset::cli
