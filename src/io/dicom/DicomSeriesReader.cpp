#include "io/dicom/DicomSeriesReader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "io/dicom/DicomFolderScan.h"
#include "io/dicom/DicomPhaseKey.h"
#include "io/dicom/DicomPixelReader.h"
#include "io/dicom/DicomStackGeometry.h"

namespace cardio {
namespace {

std::string rounded(double v, double step) {
  std::ostringstream s;
  s << std::llround(v / step);
  return s.str();
}

// Planes that may belong to one 4D stack share this key (the phase is not in it).
std::string stackKey(const DicomSlice& s) {
  std::ostringstream k;
  k << s.studyUid << "|" << s.frameOfReferenceUid << "|";
  for (double c : s.rowDirection) k << rounded(c, 1e-3) << ",";
  for (double c : s.columnDirection) k << rounded(c, 1e-3) << ",";
  k << "|" << rounded(s.rowSpacing, 1e-4) << "x" << rounded(s.columnSpacing, 1e-4) << "|" << s.rows
    << "x" << s.columns << "|" << s.kernel << "|" << rounded(s.sliceThickness, 1e-3);
  return k.str();
}

std::string percentName(double p) {
  std::ostringstream s;
  s << "phase " << p << " %";
  return s.str();
}

void checkPixels(const std::vector<const DicomSlice*>& slices) {
  for (const DicomSlice* s : slices) {
    if (!s->hasPixelData) throw std::invalid_argument(s->file + ": no pixel data (7FE0,0010)");
    if (s->pixelDataTruncated)
      throw std::invalid_argument(s->file +
                                  ": pixel data truncated (the file ends before the "
                                  "image does)");
  }
}

// What makes two planes' stack keys differ, for messages.
std::string keyDifference(const DicomSlice& a, const DicomSlice& b) {
  if (a.studyUid != b.studyUid) return "StudyInstanceUID";
  if (a.frameOfReferenceUid != b.frameOfReferenceUid) return "FrameOfReferenceUID";
  if (a.rows != b.rows || a.columns != b.columns) return "matrix (Rows/Columns)";
  if (a.kernel != b.kernel) return "ConvolutionKernel";
  if (std::abs(a.sliceThickness - b.sliceThickness) > 1e-3) return "SliceThickness";
  if (std::abs(a.rowSpacing - b.rowSpacing) > 1e-4 ||
      std::abs(a.columnSpacing - b.columnSpacing) > 1e-4)
    return "PixelSpacing";
  return "ImageOrientationPatient";
}

// One series split over two stacks: its planes disagree in orientation, spacing or matrix, which
// no scanner's 4D export does (localizers and other reconstructions come as their own series).
void refuseSplitSeries(const std::map<std::string, std::vector<const DicomSlice*>>& stacks,
                       const std::vector<const DicomSlice*>& chosen) {
  std::map<std::string, const DicomSlice*> chosenSeries;
  for (const DicomSlice* s : chosen) chosenSeries.emplace(s->seriesUid, s);
  for (const auto& [key, slices] : stacks) {
    if (&slices == &chosen) continue;
    for (const DicomSlice* s : slices) {
      const auto it = chosenSeries.find(s->seriesUid);
      if (it == chosenSeries.end()) continue;
      throw std::invalid_argument("series " + s->seriesUid +
                                  " is not one stack: " + keyDifference(*it->second, *s) +
                                  " differs between " + it->second->name() + " and " + s->name());
    }
  }
}

std::vector<const DicomSlice*> chooseStack(const DicomScan& scan, const DicomImportOptions& o,
                                           const std::string& path, DicomImport& out) {
  std::map<std::string, std::vector<const DicomSlice*>> stacks;
  for (const DicomSlice& s : scan.slices) stacks[stackKey(s)].push_back(&s);
  out.stacksFound = stacks.size();
  const std::vector<const DicomSlice*>* chosen = nullptr;
  for (const auto& [key, slices] : stacks) {
    const bool holdsSeries = std::any_of(slices.begin(), slices.end(), [&](const DicomSlice* s) {
      return s->seriesUid == o.seriesUid;
    });
    if (!o.seriesUid.empty() ? holdsSeries : (!chosen || slices.size() > chosen->size()))
      chosen = &slices;
  }
  if (!chosen)
    throw std::invalid_argument(path + ": no series " + o.seriesUid + " among the images found");
  refuseSplitSeries(stacks, *chosen);
  for (const auto& [key, slices] : stacks)
    if (&slices != chosen)
      out.warnings.push_back("also found, not loaded: " + std::to_string(slices.size()) +
                             " image(s) of series " + slices.front()->seriesUid + " \"" +
                             slices.front()->seriesDescription + "\" (" +
                             std::to_string(slices.front()->columns) + "x" +
                             std::to_string(slices.front()->rows) + ")");
  return *chosen;
}

// Slices per phase, keyed by R-R percent; 100 % is the next cycle's 0 %.
std::map<double, std::vector<const DicomSlice*>> splitPhases(
    const std::vector<const DicomSlice*>& slices, const DicomPhaseAssignment& a,
    std::vector<std::string>& warnings) {
  std::map<double, std::vector<const DicomSlice*>> phases;
  for (std::size_t i = 0; i < slices.size(); ++i) {
    const double p = std::round(a.slicePercent[i] * 100.0) / 100.0;
    if (!(p >= 0 && p <= 100))
      throw std::invalid_argument(slices[i]->name() + ": phase " + std::to_string(p) + " % from " +
                                  a.key + " is outside 0..100 %");
    phases[p].push_back(slices[i]);
  }
  if (phases.count(100.0)) {
    if (phases.count(0.0)) {
      warnings.push_back("phase 100 % repeats phase 0 % (closed loop): dropped");
    } else {
      warnings.push_back("phase 100 % taken as 0 % of the cycle");
      phases[0.0] = phases[100.0];
    }
    phases.erase(100.0);
  }
  return phases;
}

std::string geometryDifference(const VolumeGeometry& a, const VolumeGeometry& b) {
  if (a.dimensions != b.dimensions) return "dimensions " + a.describe() + " vs " + b.describe();
  for (int i = 0; i < 3; ++i)
    if (std::abs(a.spacing[i] - b.spacing[i]) > 1e-4)
      return "spacing " + a.describe() + " vs " + b.describe();
  std::ostringstream s;
  s << "origin (" << a.origin[0] << ", " << a.origin[1] << ", " << a.origin[2] << ") vs ("
    << b.origin[0] << ", " << b.origin[1] << ", " << b.origin[2] << ") or orientation";
  return s.str();
}

std::vector<DicomStack> buildStacks(const std::map<double, std::vector<const DicomSlice*>>& phases,
                                    const DicomPhaseAssignment& a, const DicomImportOptions& o) {
  std::vector<DicomStack> stacks;
  for (const auto& [percent, slices] : phases) {
    try {
      stacks.push_back(
          DicomStackGeometry::build(slices, percentName(percent), o.resampleGaps, o.rectifyTilt));
    } catch (const std::invalid_argument& e) {
      if (a.key != "none" || std::string(e.what()).find("duplicate slice") == std::string::npos)
        throw;
      throw std::invalid_argument(std::string(e.what()) +
                                  "; no phase tag found to tell phases apart (0020,9241, "
                                  "0020,9153, ScanOptions TP<pct>PC, TriggerTime with "
                                  "CardiacNumberOfImages, 0020,0100)");
    }
  }
  const double first = phases.begin()->first;
  auto it = phases.begin();
  for (std::size_t k = 0; k < stacks.size(); ++k, ++it) {
    if (stacks[k].geometry.dimensions[2] != stacks[0].geometry.dimensions[2])
      throw std::invalid_argument("phases differ: " + percentName(first) + " has " +
                                  std::to_string(stacks[0].geometry.dimensions[2]) + " slices, " +
                                  percentName(it->first) + " has " +
                                  std::to_string(stacks[k].geometry.dimensions[2]));
    if (!stacks[k].geometry.sameAs(stacks[0].geometry, 1e-3))
      throw std::invalid_argument("phases differ: " + percentName(first) + " and " +
                                  percentName(it->first) + " have different " +
                                  geometryDifference(stacks[0].geometry, stacks[k].geometry));
  }
  return stacks;
}

// The folder holds no image: what it holds instead.
DicomNoImageError noImage(const std::string& path, const DicomScan& scan) {
  std::ostringstream m;
  m << path << ": no DICOM image found (" << scan.files << " file(s): " << scan.nonDicomFiles
    << " not DICOM, " << scan.nonImageDicomFiles << " DICOM without an image";
  if (!scan.unreadableFiles.empty())
    m << ", " << scan.unreadableFiles.size() << " unreadable, e.g. "
      << scan.unreadableFiles.front();
  m << ")";
  return DicomNoImageError(m.str());
}

double rrIntervalOf(const DicomPhaseAssignment& a, std::size_t phases, DicomImport& out) {
  const double fallback = PhaseSeries().rrIntervalMs();
  if (!a.rrIntervalMs && phases > 1)
    out.warnings.push_back("no R-R interval in the files: " + std::to_string(fallback) +
                           " ms assumed");
  return a.rrIntervalMs.value_or(fallback);
}

// Decodes phase after phase into out.series, reporting each.
void readPhases(const std::map<double, std::vector<const DicomSlice*>>& phases,
                const std::vector<DicomStack>& stacks, const DicomProgress& progress,
                DicomImport& out) {
  auto it = phases.begin();
  for (std::size_t k = 0; k < stacks.size(); ++k, ++it) {
    if (!stacks[k].warning.empty()) out.warnings.push_back(stacks[k].warning);
    if (progress) progress("pixels", k, stacks.size());
    DicomPixels pixels = DicomPixelReader::read(stacks[k]);
    if (pixels.clampedVoxels)
      out.warnings.push_back(percentName(it->first) + ": " + std::to_string(pixels.clampedVoxels) +
                             " voxel(s) outside the int16 HU range, clamped");
    out.series.add(std::move(pixels.volume), it->first, percentName(it->first));
    DicomPhaseReport report{it->first, stacks[k].slices.size(), {}, stacks[k].slices.front()->file};
    std::set<std::string> uids;
    for (const DicomSlice* s : stacks[k].slices) uids.insert(s->seriesUid);
    report.seriesUids.assign(uids.begin(), uids.end());
    out.phases.push_back(std::move(report));
  }
  if (progress) progress("pixels", stacks.size(), stacks.size());
}

// The study's identifiers as the series keeps them (core/workspace/StudyIdentity): the series of
// the phases read (a dropped closing phase's series is not among them).
DicomUids uidsOf(const DicomImport& out) {
  std::set<std::string> series;
  for (const DicomPhaseReport& p : out.phases)
    series.insert(p.seriesUids.begin(), p.seriesUids.end());
  return {out.studyUid, {series.begin(), series.end()}, out.frameOfReferenceUid};
}

}  // namespace

DicomImport DicomSeriesReader::read(const std::string& path, const DicomImportOptions& options) {
  const DicomScan scan = DicomFolderScan::scan(path, options.progress);
  if (scan.slices.empty()) throw noImage(path, scan);
  DicomImport out;
  out.files = scan.files;
  out.nonDicomFiles = scan.nonDicomFiles;
  out.nonImageDicomFiles = scan.nonImageDicomFiles;
  out.unreadableFiles = scan.unreadableFiles.size();
  if (!scan.unreadableFiles.empty())
    out.warnings.push_back(std::to_string(scan.unreadableFiles.size()) +
                           " file(s) could not be opened, e.g. " + scan.unreadableFiles.front());
  const std::vector<const DicomSlice*> chosen = chooseStack(scan, options, path, out);
  checkPixels(chosen);
  std::vector<DicomSlice> copies;
  for (const DicomSlice* s : chosen) copies.push_back(*s);
  const DicomPhaseAssignment assignment = DicomPhaseKey::assign(copies);
  out.key = assignment.key;
  out.warnings.insert(out.warnings.end(), assignment.warnings.begin(), assignment.warnings.end());
  const auto phases = splitPhases(chosen, assignment, out.warnings);
  const std::vector<DicomStack> stacks = buildStacks(phases, assignment, options);
  out.series = PhaseSeries(rrIntervalOf(assignment, stacks.size(), out));
  out.studyUid = chosen.front()->studyUid;
  out.frameOfReferenceUid = chosen.front()->frameOfReferenceUid;
  out.transferSyntaxUid = chosen.front()->transferSyntaxUid;
  readPhases(phases, stacks, options.progress, out);
  out.series.setDicomUids(uidsOf(out));
  return out;
}

}  // namespace cardio
