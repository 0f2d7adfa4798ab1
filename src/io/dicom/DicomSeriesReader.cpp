#include "io/dicom/DicomSeriesReader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "io/dicom/DicomCandidates.h"
#include "io/dicom/DicomFolderScan.h"
#include "io/dicom/DicomPhaseKey.h"
#include "io/dicom/DicomPixelReader.h"
#include "io/dicom/DicomSameStack.h"
#include "io/dicom/DicomStackGeometry.h"

namespace cardio {
namespace {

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

// The planes of the series asked for; refuses a UID that none carries, listing those found.
std::vector<const DicomSlice*> selectSeries(const DicomScan& scan,
                                            const std::vector<std::string>& uids,
                                            const std::string& path) {
  std::vector<const DicomSlice*> out;
  for (const DicomSlice& s : scan.slices)
    if (uids.empty() || std::find(uids.begin(), uids.end(), s.seriesUid) != uids.end())
      out.push_back(&s);
  for (const std::string& uid : uids)
    if (std::none_of(out.begin(), out.end(),
                     [&](const DicomSlice* s) { return s->seriesUid == uid; })) {
      std::map<std::string, std::string> found;
      for (const DicomSlice& s : scan.slices) found.emplace(s.seriesUid, s.seriesDescription);
      std::string list;
      for (const auto& [u, description] : found)
        list += (list.empty() ? "" : ", ") + u + " \"" + description + "\"";
      throw std::invalid_argument(path + ": no series " + uid + " among the images found (" + list +
                                  ")");
    }
  return out;
}

// One series in two candidates: its planes disagree in orientation, spacing or matrix, which no
// scanner's 4D export does (localizers and other reconstructions come as their own series).
void refuseSplitSeries(const DicomCandidateChoice& choice) {
  const DicomCandidate& chosen = choice.candidates.front();
  for (std::size_t c = 1; c < choice.candidates.size(); ++c)
    for (const DicomSlice* s : choice.candidates[c].series)
      for (const DicomSlice* own : chosen.series)
        if (own->seriesUid == s->seriesUid)
          throw std::invalid_argument("series " + s->seriesUid + " is not one stack: " +
                                      DicomSameStack::planeDifference(*own, *s) +
                                      " differs between " + own->name() + " and " + s->name());
}

DicomCandidateReport reportOf(const DicomCandidate& c) {
  DicomCandidateReport r;
  for (const DicomSlice* s : c.series) {
    r.seriesUids.push_back(s->seriesUid);
    r.seriesDescriptions.push_back(s->seriesDescription);
  }
  r.phases = c.phases;
  r.images = c.slices.size();
  r.key = c.key;
  r.columns = c.slices.front()->columns;
  r.rows = c.slices.front()->rows;
  return r;
}

std::vector<const DicomSlice*> chooseCandidate(const DicomScan& scan, const DicomImportOptions& o,
                                               const std::string& path, DicomImport& out) {
  const DicomCandidateChoice choice = DicomCandidates::find(selectSeries(scan, o.seriesUids, path));
  out.stacksFound = choice.stacks;
  out.candidateReason = choice.reason;
  for (const DicomCandidate& c : choice.candidates) out.candidates.push_back(reportOf(c));
  refuseSplitSeries(choice);
  for (std::size_t k = 1; k < choice.candidates.size(); ++k) {
    const DicomCandidateReport& c = out.candidates[k];
    std::string series = c.seriesUids.front() + " \"" + c.seriesDescriptions.front() + "\"";
    if (c.seriesUids.size() > 1)
      series += " and " + std::to_string(c.seriesUids.size() - 1) + " other series";
    out.warnings.push_back("also found, not loaded: " + std::to_string(c.images) +
                           " image(s) of series " + series + " (" + std::to_string(c.columns) +
                           "x" + std::to_string(c.rows) + ", " + std::to_string(c.phases) +
                           " phase(s))");
  }
  return choice.candidates.front().slices;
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
    const std::string differs =
        DicomSameStack::gridDifference(stacks[0].geometry, stacks[k].geometry);
    if (!differs.empty())
      throw std::invalid_argument("phases differ: " + percentName(first) + " and " +
                                  percentName(it->first) + " have different " + differs);
    // One grid within the tolerance: every phase takes the first one's exactly.
    stacks[k].geometry = stacks[0].geometry;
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
  DicomFrameCache frames(stacks);
  auto it = phases.begin();
  for (std::size_t k = 0; k < stacks.size(); ++k, ++it) {
    if (!stacks[k].warning.empty()) out.warnings.push_back(stacks[k].warning);
    if (progress) progress("pixels", k, stacks.size());
    DicomPixels pixels = DicomPixelReader::read(stacks[k], frames);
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
  out.multiFrameDecodes = frames.decodes();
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
  const std::vector<const DicomSlice*> chosen = chooseCandidate(scan, options, path, out);
  checkPixels(chosen);
  const DicomPhaseAssignment assignment = DicomPhaseKey::assign(chosen);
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
