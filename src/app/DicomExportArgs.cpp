#include "DicomExportArgs.h"

namespace cardio {

const char* const kDicomExportUsage =
    "  --vendor V          generic (every standard phase tag, signed pixels), siemens (one\n"
    "                      series per phase, ScanOptions TP<pct>PC only, unsigned pixels with\n"
    "                      intercept -1024) or ge (one series, 0020,9241, shuffled instance\n"
    "                      numbers, random file names); default generic\n"
    "  --layout L          per-phase (one series per phase) or single (one series); default\n"
    "                      the vendor's\n"
    "  --phase-tags LIST   override the phase tags: percent,trigger,scan-options,temporal,\n"
    "                      trigger-delay\n"
    "  --per-slice-intercept  RescaleIntercept changing from slice to slice\n"
    "  --feet-first        PatientPosition FFS, instance numbers from the last slice\n"
    "  --gantry-tilt DEG   slices shifted as a tilted gantry writes them (GantryDetectorTilt)\n"
    "  --shuffle-seed N    seed of the GE style's shuffles and names (default 1)\n";

const std::set<std::string>& dicomExportValued() {
  static const std::set<std::string> v{"vendor", "layout", "phase-tags", "shuffle-seed",
                                       "gantry-tilt"};
  return v;
}

const std::set<std::string>& dicomExportFlags() {
  static const std::set<std::string> f{"per-slice-intercept", "feet-first"};
  return f;
}

DicomExportOptions dicomExportOptions(const ArgParser& args) {
  DicomExportOptions o = DicomExportOptions::forVendor(
      DicomExportOptions::parseVendor(args.value("vendor", "generic")));
  if (const auto layout = args.value("layout")) o.layout = DicomExportOptions::parseLayout(*layout);
  if (const auto tags = args.value("phase-tags"))
    o.phaseTags = DicomExportOptions::parsePhaseTags(*tags);
  o.perSliceIntercept = args.has("per-slice-intercept");
  o.feetFirst = args.has("feet-first");
  o.seed = static_cast<std::uint32_t>(args.integer("shuffle-seed", 1));
  o.gantryTiltDegrees = args.number("gantry-tilt", 0.0);
  o.validate();
  return o;
}

}  // namespace cardio
