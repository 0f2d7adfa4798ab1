#pragma once
// A one-page, self-contained HTML summary of a study: its identifiers, a 3D picture, the
// ventricular function numbers and the volume curve, and the measurements of a workspace. Images
// are embedded as base64 PNG data: URIs, so the file travels alone; the print style fits one A4
// page.
#include <string>
#include <utility>
#include <vector>

namespace cardio {

struct StudyReport {
  using Rows = std::vector<std::pair<std::string, std::string>>;

  std::string title = "cardio4d study report";
  std::string generated;  // when, e.g. "2026-12-15 22:10 UTC"
  Rows study;             // identifiers, geometry, phases
  std::string viewPng;    // PNG file bytes of the 3D view
  std::string viewCaption;
  Rows function;             // EDV, ESV, SV, EF, threshold, seed...
  std::string functionNote;  // why there are no function numbers (when `function` is empty)
  std::vector<std::string> phaseHeader;             // columns of the per-phase table
  std::vector<std::vector<std::string>> phaseRows;  // one row per phase
  std::string curvePng;                             // PNG file bytes of the volume curve
  // The workspace's measurements: where they come from (or why there are none), then a table.
  std::string measurementNote;
  std::vector<std::string> measurementHeader;
  std::vector<std::vector<std::string>> measurementRows;

  // The page, text escaped for HTML.
  std::string html() const;
  // Throws std::runtime_error naming `path` when it cannot be written.
  void write(const std::string& path) const;
};

}  // namespace cardio
