#include "io/volume/SeriesFile.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace cardio {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json readManifest(const std::string& folder, const std::string& manifest) {
  if (!fs::is_regular_file(manifest))
    throw std::invalid_argument(folder + ": no " + std::string(SeriesFile::kManifestName) +
                                " (a 4D folder holds one volume file per phase and a manifest "
                                "listing them)");
  std::ifstream in(manifest);
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw std::invalid_argument(manifest + ": not valid JSON (" + std::string(e.what()) + ")");
  }
}

struct ManifestPhase {
  std::string file;
  double rrPercent;
};

std::vector<ManifestPhase> manifestPhases(const json& m, const std::string& folder,
                                          const std::string& manifest) {
  auto bad = [&](const std::string& what) { return std::invalid_argument(manifest + ": " + what); };
  if (!m.is_object() || m.value("format", "") != "cardio4d-series")
    throw bad("not a cardio4d series manifest (\"format\" must be \"cardio4d-series\")");
  if (!m.contains("version") || m["version"] != 1)
    throw bad("unsupported manifest version (expected 1)");
  if (!m.contains("phases") || !m["phases"].is_array() || m["phases"].empty())
    throw bad("\"phases\" must be a non-empty array");
  std::vector<ManifestPhase> phases;
  for (std::size_t k = 0; k < m["phases"].size(); ++k) {
    const json& p = m["phases"][k];
    const std::string which = "phase " + std::to_string(k);
    if (!p.is_object() || !p.contains("file") || !p["file"].is_string())
      throw bad(which + " has no \"file\" string");
    if (!p.contains("rr_percent") || !p["rr_percent"].is_number())
      throw bad(which + " has no numeric \"rr_percent\"");
    const std::string file = (fs::path(folder) / p["file"].get<std::string>()).string();
    const double percent = p["rr_percent"].get<double>();
    if (!(percent >= 0 && percent < 100))
      throw bad(which + ": rr_percent " + std::to_string(percent) + " is outside [0, 100)");
    if (!phases.empty() && !(percent > phases.back().rrPercent))
      throw bad(which + ": rr_percent " + std::to_string(percent) +
                " is not above the previous phase's " + std::to_string(phases.back().rrPercent) +
                " (percentages must increase)");
    if (!fs::is_regular_file(file)) throw bad(which + " lists " + file + ", which does not exist");
    phases.push_back({file, percent});
  }
  return phases;
}

double manifestInterval(const json& m, const std::string& manifest) {
  if (!m.contains("rr_interval_ms")) return PhaseSeries().rrIntervalMs();
  const json& v = m["rr_interval_ms"];
  if (!v.is_number() || !(v.get<double>() > 0))
    throw std::invalid_argument(manifest + ": \"rr_interval_ms\" must be a positive number");
  return v.get<double>();
}

// The optional "dicom" block: the identifiers of the DICOM study the folder was imported from.
DicomUids manifestUids(const json& m, const std::string& manifest) {
  DicomUids uids;
  if (!m.contains("dicom")) return uids;
  auto bad = [&](const std::string& what) {
    return std::invalid_argument(manifest + ": \"dicom\" " + what);
  };
  const json& d = m["dicom"];
  if (!d.is_object()) throw bad("must be an object");
  auto text = [&](const char* key) {
    if (!d.contains(key)) return std::string();
    if (!d[key].is_string()) throw bad(std::string("field \"") + key + "\" must be a string");
    return d[key].get<std::string>();
  };
  uids.study = text("study_uid");
  uids.frameOfReference = text("frame_of_reference_uid");
  if (d.contains("series_uids")) {
    const json& series = d["series_uids"];
    if (!series.is_array()) throw bad("field \"series_uids\" must be a list of strings");
    for (const json& uid : series) {
      if (!uid.is_string()) throw bad("field \"series_uids\" must be a list of strings");
      uids.series.push_back(uid.get<std::string>());
    }
  }
  return uids;
}

std::string phaseFileName(std::size_t k, std::size_t count, VolumeFormat format) {
  const int width = count > 100 ? static_cast<int>(std::to_string(count - 1).size()) : 2;
  char name[32];
  std::snprintf(name, sizeof name, "phase_%0*zu.", width, k);
  return name + VolumeFile::extension(format);
}

}  // namespace

PhaseSeries SeriesFile::read(const std::string& path, NanPolicy nan) {
  return fs::is_directory(path) ? readFolder(path, nan) : readFile(path, nan);
}

PhaseSeries SeriesFile::readFolder(const std::string& folder, NanPolicy nan) {
  const std::string manifest = (fs::path(folder) / kManifestName).string();
  const json m = readManifest(folder, manifest);
  const std::vector<ManifestPhase> phases = manifestPhases(m, folder, manifest);
  PhaseSeries series(manifestInterval(m, manifest));
  for (const ManifestPhase& p : phases)
    series.add(VolumeFile::readVolume(p.file, nan), p.rrPercent, p.file);
  series.setDicomUids(manifestUids(m, manifest));
  return series;
}

PhaseSeries SeriesFile::readFile(const std::string& path, NanPolicy nan) {
  VolumeStack stack = VolumeFile::read(path, nan);
  const std::size_t n = stack.volumes.size();
  if (stack.timing.rrIntervalMs && !(*stack.timing.rrIntervalMs > 0))
    throw std::invalid_argument(path + ": stored R-R interval must be positive");
  PhaseSeries series(stack.timing.rrIntervalMs.value_or(PhaseSeries().rrIntervalMs()));
  for (std::size_t k = 0; k < n; ++k) {
    const double percent =
        stack.timing.rrPercent.empty() ? 100.0 * k / n : stack.timing.rrPercent[k];
    series.add(std::move(stack.volumes[k]), percent,
               n > 1 ? path + " (phase " + std::to_string(k) + ")" : path);
  }
  return series;
}

std::vector<std::string> SeriesFile::writeFolder(const PhaseSeries& series,
                                                 const std::string& folder,
                                                 VolumeFormat phaseFormat) {
  if (series.empty()) throw std::invalid_argument(folder + ": no phase to write");
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (!fs::is_directory(folder))
    throw std::invalid_argument(folder + ": cannot create folder" +
                                (ec ? " (" + ec.message() + ")" : std::string()));
  json manifest = {{"format", "cardio4d-series"},
                   {"version", 1},
                   {"rr_interval_ms", series.rrIntervalMs()},
                   {"phases", json::array()}};
  const DicomUids& uids = series.dicomUids();
  if (!uids.empty())
    manifest["dicom"] = {{"study_uid", uids.study},
                         {"series_uids", uids.series},
                         {"frame_of_reference_uid", uids.frameOfReference}};
  std::vector<std::string> written;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const std::string name = phaseFileName(k, series.size(), phaseFormat);
    const std::string path = (fs::path(folder) / name).string();
    VolumeFile::write(series.phase(k).volume, path);
    manifest["phases"].push_back({{"file", name}, {"rr_percent", series.phase(k).rrPercent}});
    written.push_back(path);
  }
  const std::string manifestPath = (fs::path(folder) / kManifestName).string();
  std::ofstream out(manifestPath);
  out << manifest.dump(2) << "\n";
  if (!out.flush()) throw std::invalid_argument(manifestPath + ": cannot write");
  written.push_back(manifestPath);
  return written;
}

void SeriesFile::writeFile(const PhaseSeries& series, const std::string& path) {
  std::vector<const Volume*> volumes;
  CardiacTiming timing;
  timing.rrIntervalMs = series.rrIntervalMs();
  for (std::size_t k = 0; k < series.size(); ++k) {
    volumes.push_back(&series.phase(k).volume);
    timing.rrPercent.push_back(series.phase(k).rrPercent);
  }
  VolumeFile::write(volumes, timing, path);
}

}  // namespace cardio
