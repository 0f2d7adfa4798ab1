#include "io/dicom/DicomFolderScan.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDICOMDictionary.h>
#include <vtkDICOMDirectory.h>
#include <vtkDICOMItem.h>
#include <vtkDICOMMetaData.h>
#include <vtkDICOMParser.h>
#include <vtkDICOMSequence.h>
#include <vtkDICOMTagPath.h>
#include <vtkNew.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <thread>

namespace cardio {
namespace {

namespace fs = std::filesystem;

constexpr int kScanDepth = 64;
constexpr int kMaxFrames = 65536;  // what a volume axis may hold (VolumeGeometry::validate)

// Regular files under `path` (or `path` itself), with those that cannot be opened set apart.
std::vector<std::string> listFiles(const std::string& path, std::vector<std::string>& unreadable) {
  std::vector<std::string> files;
  auto visit = [&](const fs::path& p) {
    std::ifstream probe(p, std::ios::binary);
    (probe ? files : unreadable).push_back(p.string());
  };
  if (!fs::is_directory(path)) {
    visit(path);
    return files;
  }
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(
           path, fs::directory_options::skip_permission_denied, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) break;
    if (it.depth() < kScanDepth && it->is_regular_file()) visit(it->path());
  }
  return files;
}

class Header {
 public:
  Header(vtkDICOMMetaData* meta, int frame) : m_(meta), frame_(frame) {}

  // Per-frame functional groups first (vtk-dicom resolves them for the frame), then the root.
  const vtkDICOMValue& value(vtkDICOMTag tag) const { return m_->Get(0, frame_, tag); }
  bool has(vtkDICOMTag tag) const { return value(tag).IsValid(); }
  std::string text(vtkDICOMTag tag) const { return has(tag) ? value(tag).AsString() : ""; }
  double number(vtkDICOMTag tag, double fallback) const {
    return has(tag) ? value(tag).AsDouble() : fallback;
  }
  std::optional<double> optional(vtkDICOMTag tag) const {
    if (!has(tag) || value(tag).GetNumberOfValues() == 0) return std::nullopt;
    return value(tag).AsDouble();
  }
  // A tag inside a root-level sequence (a classic image carrying a functional-group macro).
  std::optional<double> optional(vtkDICOMTag sequence, vtkDICOMTag tag) const {
    if (const auto v = optional(tag)) return v;
    const vtkDICOMValue& v = m_->Get(0, vtkDICOMTagPath(sequence, 0, tag));
    if (!v.IsValid() || v.GetNumberOfValues() == 0) return std::nullopt;
    return v.AsDouble();
  }
  // A private number written as text (CS, DS, IS) or, in implicit VR files, as UN bytes.
  std::optional<double> privateNumber(vtkDICOMTag tag, const std::string& creator) const {
    const vtkDICOMTag resolved = m_->ResolvePrivateTag(tag, creator);
    if (resolved == vtkDICOMTag(0xffff, 0xffff) || !has(resolved)) return std::nullopt;
    const vtkDICOMValue& v = value(resolved);
    std::string text = v.AsString();
    if (text.empty() && v.GetVR() == vtkDICOMVR::UN && v.GetUnsignedCharData())
      text.assign(reinterpret_cast<const char*>(v.GetUnsignedCharData()), v.GetVL());
    char* end = nullptr;
    const double number = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || !std::isfinite(number)) return std::nullopt;
    return number;
  }

 private:
  vtkDICOMMetaData* m_;
  int frame_;
};

// Half a unit of the last decimal a DS value is written with: "12.3" -> 0.05, "-250" -> 0.5,
// "1.25e2" -> 0.5. The scanner rounded the position to that; the stack checks allow for it.
double writtenRounding(const std::string& ds) {
  const std::size_t e = ds.find_first_of("eE");
  const std::string mantissa = ds.substr(0, e);
  const std::size_t point = mantissa.find('.');
  int decimals = 0;
  if (point != std::string::npos)
    while (point + 1 + decimals < mantissa.size() &&
           std::isdigit(static_cast<unsigned char>(mantissa[point + 1 + decimals])))
      ++decimals;
  if (e != std::string::npos) decimals -= std::atoi(ds.c_str() + e + 1);
  return 0.5 * std::pow(10.0, -std::clamp(decimals, -6, 16));
}

void readPlane(const Header& h, DicomSlice& s) {
  const vtkDICOMValue& position = h.value(DC::ImagePositionPatient);
  const vtkDICOMValue& orientation = h.value(DC::ImageOrientationPatient);
  s.hasPlane = position.GetNumberOfValues() == 3 && orientation.GetNumberOfValues() == 6;
  if (s.hasPlane)
    for (int i = 0; i < 3; ++i) {
      s.position[i] = position.GetDouble(i);
      s.positionRounding[i] = writtenRounding(position.GetString(i));
      s.rowDirection[i] = orientation.GetDouble(i);
      s.columnDirection[i] = orientation.GetDouble(3 + i);
    }
  const vtkDICOMValue& spacing = h.value(DC::PixelSpacing);
  if (spacing.GetNumberOfValues() == 2) {
    s.rowSpacing = spacing.GetDouble(0);
    s.columnSpacing = spacing.GetDouble(1);
  }
}

// A padding value as the decoder hands stored pixels back: masked to BitsStored and, for signed
// pixels, sign-extended. Scanners write it as US or SS whatever the pixels are (GE: US 63536 on
// signed images, which is -2000).
long storedPixelValue(long long written, const DicomSlice& s) {
  const int bits = std::clamp(s.bitsStored, 1, 32);
  const long long span = 1LL << bits;
  long long v = written & (span - 1);
  if (s.pixelRepresentation == 1 && v >= span / 2) v -= span;
  return static_cast<long>(v);
}

void readPadding(const Header& h, DicomSlice& s) {
  const vtkDICOMValue& value = h.value(DC::PixelPaddingValue);
  if (!value.IsValid() || value.GetNumberOfValues() == 0) return;
  const long low = storedPixelValue(value.AsInt64(), s);
  const vtkDICOMValue& limit = h.value(DC::PixelPaddingRangeLimit);
  const long high =
      limit.IsValid() && limit.GetNumberOfValues() ? storedPixelValue(limit.AsInt64(), s) : low;
  s.padding = std::make_pair(std::min(low, high), std::max(low, high));
}

void readPhaseTags(const Header& h, DicomSlice& s) {
  s.nominalPercent = h.optional(DC::NominalPercentageOfCardiacPhase);
  s.triggerDelayMs =
      h.optional(DC::CardiacSynchronizationSequence, DC::NominalCardiacTriggerDelayTime);
  s.rrIntervalMs = h.optional(DC::CardiacSynchronizationSequence, DC::RRIntervalTimeNominal);
  s.scanOptions = h.text(DC::ScanOptions);
  s.gePercent = h.privateNumber(vtkDICOMTag(0x0045, 0x0033), "GEMS_HELIOS_01");
  s.triggerTimeMs = h.optional(DC::TriggerTime);
  s.cardiacNumberOfImages = static_cast<int>(h.number(DC::CardiacNumberOfImages, 0));
  if (const auto t = h.optional(DC::TemporalPositionIdentifier))
    s.temporalPosition = static_cast<int>(*t);
  s.nominalIntervalMs = h.optional(DC::NominalInterval);
  s.heartRateBpm = h.optional(DC::HeartRate);
}

DicomSlice readSlice(vtkDICOMMetaData* meta, const std::string& file, int frame, int frames) {
  const Header h(meta, frame);
  DicomSlice s;
  s.file = file;
  s.frame = frame;
  s.frames = frames;
  s.studyUid = h.text(DC::StudyInstanceUID);
  s.seriesUid = h.text(DC::SeriesInstanceUID);
  s.frameOfReferenceUid = h.text(DC::FrameOfReferenceUID);
  s.sopClassUid = h.text(DC::SOPClassUID);
  s.transferSyntaxUid = h.text(DC::TransferSyntaxUID);
  s.seriesDescription = h.text(DC::SeriesDescription);
  s.kernel = h.text(DC::ConvolutionKernel);
  s.patientName = h.text(DC::PatientName);
  s.patientId = h.text(DC::PatientID);
  s.studyId = h.text(DC::StudyID);
  s.studyDate = h.text(DC::StudyDate);
  s.studyTime = h.text(DC::StudyTime);
  s.studyDescription = h.text(DC::StudyDescription);
  s.accession = h.text(DC::AccessionNumber);
  s.seriesNumber = static_cast<int>(h.number(DC::SeriesNumber, 0));
  s.instanceNumber = static_cast<int>(h.number(DC::InstanceNumber, 0));
  s.sliceThickness = h.number(DC::SliceThickness, 0.0);
  s.rows = static_cast<int>(h.number(DC::Rows, 0));
  s.columns = static_cast<int>(h.number(DC::Columns, 0));
  readPlane(h, s);
  s.rescaleSlope = h.number(DC::RescaleSlope, 1.0);
  s.rescaleIntercept = h.number(DC::RescaleIntercept, 0.0);
  s.samplesPerPixel = static_cast<int>(h.number(DC::SamplesPerPixel, 1));
  s.bitsAllocated = static_cast<int>(h.number(DC::BitsAllocated, 16));
  s.bitsStored = static_cast<int>(h.number(DC::BitsStored, s.bitsAllocated));
  s.pixelRepresentation = static_cast<int>(h.number(DC::PixelRepresentation, 0));
  readPadding(h, s);
  readPhaseTags(h, s);
  return s;
}

// Native (uncompressed) pixel data must end within the file; encapsulated data is checked on
// decode.
// Grayscale native data must also hold Rows x Columns x frames pixels (colour data may be
// subsampled, YBR_FULL_422): a damaged Rows or Columns would otherwise make the decoder read
// past the element.
bool pixelDataTruncated(vtkDICOMParser* parser, const DicomSlice& s) {
  const unsigned int vl = parser->GetPixelDataVL();
  if (vl == 0xffffffffu) return false;
  if (parser->GetFileOffset() + static_cast<vtkTypeInt64>(vl) > parser->GetFileSize()) return true;
  const double image = static_cast<double>(s.rows) * s.columns * s.frames * (s.bitsAllocated / 8.0);
  return s.samplesPerPixel == 1 && vl < image;
}

struct ParsedFile {
  std::vector<DicomSlice> slices;  // empty: DICOM without an image
  std::string error;
};

// The parser's last error message, taken instead of printed.
void keepMessage(vtkObject*, unsigned long, void* message, void* text) {
  std::string m = text ? static_cast<const char*>(text) : "";
  const auto colon = m.find("): ");
  if (colon != std::string::npos) m = m.substr(colon + 3);
  while (!m.empty() && (m.back() == '\n' || m.back() == ' ')) m.pop_back();
  *static_cast<std::string*>(message) = m;
}

ParsedFile parseFile(const std::string& file) {
  vtkNew<vtkDICOMMetaData> meta;
  vtkNew<vtkDICOMParser> parser;
  std::string message;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetCallback(keepMessage);
  onError->SetClientData(&message);
  parser->AddObserver(vtkCommand::ErrorEvent, onError);
  parser->SetMetaData(meta);
  parser->SetFileName(file.c_str());
  parser->Update();
  ParsedFile out;
  const bool truncatedPixels = message.find("PixelData") != std::string::npos;
  if (parser->GetErrorCode() != 0 && !truncatedPixels) {
    out.error = file + ": DICOM header cannot be parsed (" +
                (message.empty() ? std::string("truncated or not valid DICOM") : message) + ")";
    return out;
  }
  if (!meta->Has(DC::Rows) || !meta->Has(DC::Columns)) {
    // Reports, plans and DICOMDIRs name their SOP class; a header that names none is damaged.
    if (!meta->Has(DC::SOPClassUID) && !meta->Has(DC::MediaStorageSOPClassUID))
      out.error = file +
                  ": DICOM header cannot be read (no SOP class, no image attributes: "
                  "damaged?)";
    return out;
  }
  const int frames = std::max(1, static_cast<int>(meta->Get(DC::NumberOfFrames).AsInt()));
  if (frames > kMaxFrames) {
    out.error = file + ": NumberOfFrames " + std::to_string(frames) + " is not plausible";
    return out;
  }
  for (int f = 0; f < frames; ++f) {
    DicomSlice s = readSlice(meta, file, f, frames);
    s.hasPixelData = parser->GetPixelDataFound() || truncatedPixels;
    s.pixelDataTruncated = truncatedPixels || (s.hasPixelData && pixelDataTruncated(parser, s));
    out.slices.push_back(std::move(s));
  }
  return out;
}

// Parses the headers on every core: a 6000-file study is I/O and parsing, no shared state.
std::vector<ParsedFile> parseAll(const std::vector<std::string>& files,
                                 const DicomProgress& progress) {
  std::vector<ParsedFile> parsed(files.size());
  std::atomic<std::size_t> next{0};
  auto work = [&](bool reports) {
    for (std::size_t i; (i = next++) < files.size();) {
      parsed[i] = parseFile(files[i]);
      if (reports && progress && i % 64 == 0) progress("headers", i, files.size());
    }
  };
  const unsigned workers = std::max(1u, std::min(std::thread::hardware_concurrency(), 8u));
  std::vector<std::thread> threads;
  for (unsigned t = 1; t < workers; ++t) threads.emplace_back(work, false);
  work(true);
  for (std::thread& t : threads) t.join();
  if (progress) progress("headers", files.size(), files.size());
  return parsed;
}

std::vector<std::string> dicomFiles(const std::string& path) {
  vtkNew<vtkDICOMDirectory> directory;
  if (fs::is_directory(path)) {
    directory->SetDirectoryName(path.c_str());
  } else {
    vtkNew<vtkStringArray> names;
    names->InsertNextValue(path);
    directory->SetInputFileNames(names);
  }
  // Files it cannot parse are reported by refuseDamaged() with the parser's reason instead.
  vtkNew<vtkCallbackCommand> quiet;
  directory->AddObserver(vtkCommand::ErrorEvent, quiet);
  directory->SetScanDepth(kScanDepth);
  directory->IgnoreDicomdirOn();
  directory->RequirePixelDataOff();
  directory->Update();
  std::vector<std::string> files;
  for (int s = 0; s < directory->GetNumberOfSeries(); ++s) {
    vtkStringArray* names = directory->GetFileNamesForSeries(s);
    for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i) files.push_back(names->GetValue(i));
  }
  return files;
}

// The 128-byte preamble and "DICM" of a Part 10 file.
bool claimsDicom(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[4] = {};
  return in.seekg(128) && in.read(magic, 4) && std::string(magic, 4) == "DICM";
}

// A file that says it is DICOM but that vtkDICOMDirectory passed over is damaged: refused with
// the parser's reason rather than counted as foreign.
void refuseDamaged(const std::vector<std::string>& all, const std::vector<std::string>& dicom) {
  const std::set<std::string> accepted(dicom.begin(), dicom.end());
  for (const std::string& f : all)
    if (!accepted.count(f) && claimsDicom(f)) {
      const ParsedFile parsed = parseFile(f);
      throw std::invalid_argument(!parsed.error.empty()
                                      ? parsed.error
                                      : f + ": has a DICOM preamble but its header cannot be read");
    }
}

}  // namespace

DicomScan DicomFolderScan::scan(const std::string& path, const DicomProgress& progress) {
  DicomScan scan;
  const std::vector<std::string> all = listFiles(path, scan.unreadableFiles);
  scan.files = all.size();
  const std::vector<std::string> files = dicomFiles(path);
  refuseDamaged(all, files);
  scan.nonDicomFiles = scan.files - std::min(scan.files, files.size());
  for (ParsedFile& f : parseAll(files, progress)) {
    if (!f.error.empty()) throw std::invalid_argument(f.error);
    if (f.slices.empty()) ++scan.nonImageDicomFiles;
    for (DicomSlice& s : f.slices) scan.slices.push_back(std::move(s));
  }
  return scan;
}

}  // namespace cardio
