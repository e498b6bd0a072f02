#pragma once

#include <string>
#include <vector>

namespace rayset::cli {

// A self-contained HTML page (no scripts, no downloads) of sections with text, image grids,
// tables and videos; paths are relative to the page's folder. The demo writes index.html with it.
class HtmlReport {
 public:
  explicit HtmlReport(std::string title);

  void Section(const std::string& heading, const std::string& text = "");
  void Paragraph(const std::string& text);
  struct Figure {
    std::string path;
    std::string caption;
  };
  // Images in rows of `columns`, each `width_px` wide on the page.
  void Images(const std::vector<Figure>& figures, int columns = 4, int width_px = 240);
  void Table(const std::vector<std::string>& header,
             const std::vector<std::vector<std::string>>& rows);
  void Video(const std::string& path, const std::string& caption);
  // Monospaced text as printed (command lines, logs, result tables).
  void Preformatted(const std::string& text);

  // Throws InputError when the file cannot be written.
  void Write(const std::string& path) const;

 private:
  std::string title_;
  std::string body_;
};

// Escapes &, <, >, " for HTML text and attributes.
std::string HtmlEscape(const std::string& text);

}  // namespace rayset::cli
