#include "io/export/StudyReport.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/Base64.h"

namespace cardio {
namespace {

std::string escape(const std::string& text) {
  std::string out;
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

const char* const kStyle = R"(
body { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; font-size: 10pt; color: #111;
       max-width: 186mm; margin: 8mm auto; }
h1 { font-size: 15pt; margin: 0 0 1mm 0; }
h2 { font-size: 11pt; margin: 3mm 0 1mm 0; border-bottom: 1px solid #999; }
.generated { color: #555; font-size: 8.5pt; margin-bottom: 2mm; }
table { border-collapse: collapse; }
td, th { padding: 0.4mm 2mm; text-align: left; vertical-align: top; }
th { font-weight: 600; color: #333; }
table.phases td, table.phases th { text-align: right; border-bottom: 1px solid #ddd; }
.row { display: flex; gap: 4mm; align-items: flex-start; }
figure { margin: 0; }
figcaption { font-size: 8.5pt; color: #555; }
img.view { width: 90mm; }
img.curve { width: 92mm; }
.note { color: #a00; }
.source { color: #555; font-size: 8.5pt; margin: 0 0 1mm 0; }
table.measurements td, table.measurements th { border-bottom: 1px solid #ddd; }
@page { size: A4; margin: 10mm; }
@media print { body { margin: 0; } h2 { break-after: avoid; } .row { break-inside: avoid; } }
)";

void rows(std::ostringstream& s, const StudyReport::Rows& rows) {
  s << "<table>\n";
  for (const auto& [name, value] : rows)
    s << "<tr><th>" << escape(name) << "</th><td>" << escape(value) << "</td></tr>\n";
  s << "</table>\n";
}

void image(std::ostringstream& s, const std::string& png, const std::string& cls,
           const std::string& caption) {
  if (png.empty()) return;
  s << "<figure><img class=\"" << cls << "\" alt=\"" << escape(caption)
    << "\" src=\"data:image/png;base64," << base64Encode(png) << "\">";
  if (!caption.empty()) s << "<figcaption>" << escape(caption) << "</figcaption>";
  s << "</figure>\n";
}

void table(std::ostringstream& s, const char* cls, const std::vector<std::string>& header,
           const std::vector<std::vector<std::string>>& body) {
  s << "<table class=\"" << cls << "\">\n<tr>";
  for (const std::string& h : header) s << "<th>" << escape(h) << "</th>";
  s << "</tr>\n";
  for (const auto& row : body) {
    s << "<tr>";
    for (const std::string& cell : row) s << "<td>" << escape(cell) << "</td>";
    s << "</tr>\n";
  }
  s << "</table>\n";
}

void measurements(std::ostringstream& s, const StudyReport& r) {
  if (r.measurementNote.empty() && r.measurementRows.empty()) return;
  s << "<h2>Measurements</h2>\n";
  if (!r.measurementNote.empty())
    s << "<p class=\"source\">" << escape(r.measurementNote) << "</p>\n";
  if (!r.measurementRows.empty()) table(s, "measurements", r.measurementHeader, r.measurementRows);
}

}  // namespace

std::string StudyReport::html() const {
  std::ostringstream s;
  s << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
    << escape(title) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n<h1>"
    << escape(title) << "</h1>\n<div class=\"generated\">" << escape(generated) << "</div>\n";
  s << "<div class=\"row\">\n<div>\n<h2>Study</h2>\n";
  rows(s, study);
  s << "</div>\n<div>\n";
  image(s, viewPng, "view", viewCaption);
  s << "</div>\n</div>\n<h2>Ventricular function</h2>\n";
  if (function.empty()) {
    s << "<p class=\"note\">" << escape(functionNote) << "</p>\n";
  } else {
    s << "<div class=\"row\">\n<div>\n";
    rows(s, function);
    s << "</div>\n<div>\n";
    image(s, curvePng, "curve", "");
    s << "</div>\n</div>\n";
    table(s, "phases", phaseHeader, phaseRows);
  }
  measurements(s, *this);
  s << "</body>\n</html>\n";
  return s.str();
}

void StudyReport::write(const std::string& path) const {
  std::ofstream out(path, std::ios::binary);
  out << html();
  out.close();
  if (!out) throw std::runtime_error("cannot write report " + path);
}

}  // namespace cardio
