#include "io/dicom/DicomSeriesWriter.h"

#include <vtkDICOMDictionary.h>
#include <vtkDICOMMetaData.h>
#include <vtkDICOMTagPath.h>
#include <vtkDICOMUIDGenerator.h>
#include <vtkDICOMValue.h>
#include <vtkDICOMWriter.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <stdexcept>

#include "core/PaddingHu.h"
#include "io/VtkErrorLog.h"
#include "io/dicom/vtkCardiacCTGenerator.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;
using Vendor = DicomExportOptions::Vendor;

std::string newUid(vtkDICOMTag tag) { return vtkDICOMUIDGenerator::GetDefault()->GenerateUID(tag); }

std::string percentText(double percent) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", percent);
  return text;
}

// Where the stored pixel values sit: HU = stored + intercept (slope 1). Unsigned pixels take
// intercept -1024 as Siemens writes them, lower when the data reaches below -1024, so that the
// export is lossless. Padding (kPaddingHu) is written as PixelPaddingValue, a stored value no
// real voxel takes: -32768 signed (real HU are -32767 and up, intercepts 0 or below), 65535
// unsigned (real HU reach 32767 - intercept at most).
struct PixelCoding {
  bool isSigned = true;
  double baseIntercept = 0.0;
  std::optional<int> paddingStored;
};

PixelCoding pixelCoding(const PhaseSeries& series, Vendor vendor) {
  int lowest = 0;
  bool padded = false;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Volume& v = series.phase(k).volume;
    for (const int16_t* hu = v.data(); hu != v.data() + v.voxelCount(); ++hu)
      if (isPadding(*hu))
        padded = true;
      else
        lowest = std::min<int>(lowest, *hu);
  }
  PixelCoding coding;
  if (vendor == Vendor::Siemens) coding = {false, std::min(-1024.0, static_cast<double>(lowest))};
  if (padded) coding.paddingStored = coding.isSigned ? -32768 : 65535;
  return coding;
}

// Per-slice intercepts step down by 8 HU over four slices (stored values rise to match).
double sliceIntercept(const PixelCoding& coding, bool perSlice, int slice) {
  return coding.baseIntercept - (perSlice ? 8.0 * (slice % 4) : 0.0);
}

struct SeriesIds {
  std::string study, frameOfReference;
  std::vector<std::string> series;  // one per phase, or one
};

struct SliceFile {
  std::string path;
  int instanceNumber;
};

class Writer {
 public:
  Writer(const PhaseSeries& series, const std::string& folder, const DicomExportOptions& o)
      : series_(series),
        folder_(folder),
        o_(o),
        coding_(pixelCoding(series, o.vendor)),
        random_(o.seed) {
    ids_.study = newUid(DC::StudyInstanceUID);
    ids_.frameOfReference = newUid(DC::FrameOfReferenceUID);
    const std::size_t seriesCount =
        o.layout == DicomExportOptions::Layout::Single ? 1 : series.size();
    for (std::size_t s = 0; s < seriesCount; ++s)
      ids_.series.push_back(newUid(DC::SeriesInstanceUID));
  }

  std::vector<std::string> run() {
    const int slices = series_.geometry().dimensions[2];
    const std::vector<int> instances = instanceNumbers(slices);
    std::vector<std::string> written;
    for (std::size_t k = 0; k < series_.size(); ++k)
      for (int z = 0; z < slices; ++z) {
        const bool single = o_.layout == DicomExportOptions::Layout::Single;
        const int instance = instances[single ? k * slices + z : z];
        const std::string path = filePath(k, instance);
        writeSlice(k, z, instance, path);
        written.push_back(path);
      }
    return written;
  }

 private:
  // Instance numbers per series: 1..n in stacking order, reversed for feet-first, shuffled for GE.
  std::vector<int> instanceNumbers(int slices) {
    const bool single = o_.layout == DicomExportOptions::Layout::Single;
    const int perSeries = single ? slices * static_cast<int>(series_.size()) : slices;
    std::vector<int> numbers(perSeries);
    for (int n = 0; n < perSeries; ++n) {
      const int z = n % slices, phase = n / slices;
      numbers[n] = phase * slices + (o_.feetFirst ? slices - z : z + 1);
    }
    if (o_.vendor == Vendor::Ge) std::shuffle(numbers.begin(), numbers.end(), random_);
    return numbers;
  }

  std::string filePath(std::size_t phase, int instance) {
    fs::path dir = folder_;
    if (o_.layout == DicomExportOptions::Layout::PerPhase) {
      char name[32];
      std::snprintf(name, sizeof name, "series_%02zu", phase);
      dir /= name;
    }
    fs::create_directories(dir);
    char name[40];
    if (o_.vendor == Vendor::Ge)
      std::snprintf(name, sizeof name, "%016llx",
                    static_cast<unsigned long long>(random_()) << 32 | random_());
    else
      std::snprintf(name, sizeof name, "IM%05d.dcm", instance);
    return (dir / name).string();
  }

  void setPhaseTags(vtkDICOMMetaData* m, std::size_t phase) const {
    const double percent = series_.phase(phase).rrPercent;
    const double rr = series_.rrIntervalMs();
    const int count = static_cast<int>(series_.size());
    if (o_.phaseTags & DicomExportOptions::kNominalPercentage)
      m->Set(DC::NominalPercentageOfCardiacPhase, percent);
    if (o_.phaseTags & DicomExportOptions::kTriggerTime) {
      m->Set(DC::TriggerTime, percent / 100.0 * rr);
      m->Set(DC::CardiacNumberOfImages, count);
    }
    if (o_.phaseTags & DicomExportOptions::kScanOptions)
      m->Set(DC::ScanOptions, "TP" + percentText(percent) + "PC");
    if (o_.phaseTags & DicomExportOptions::kTemporalPosition) {
      m->Set(DC::TemporalPositionIdentifier, static_cast<int>(phase) + 1);
      m->Set(DC::NumberOfTemporalPositions, count);
    }
    if (o_.phaseTags & DicomExportOptions::kTriggerDelay) {
      m->Set(vtkDICOMTagPath(DC::CardiacSynchronizationSequence, 0,
                             DC::NominalCardiacTriggerDelayTime),
             percent / 100.0 * rr);
      m->Set(vtkDICOMTagPath(DC::CardiacSynchronizationSequence, 0, DC::RRIntervalTimeNominal), rr);
    }
    m->Set(DC::NominalInterval, static_cast<int>(std::lround(rr)));
    m->Set(DC::HeartRate, static_cast<int>(std::lround(60000.0 / rr)));
  }

  std::string seriesDescription(std::size_t phase) const {
    if (o_.layout == DicomExportOptions::Layout::Single)
      return "Cardiac " + std::to_string(series_.size()) + " phases";
    return "Cardiac " + percentText(series_.phase(phase).rrPercent) + "%";
  }

  vtkNew<vtkDICOMMetaData> fixedAttributes(std::size_t phase, int instance) const {
    vtkNew<vtkDICOMMetaData> m;
    const bool single = o_.layout == DicomExportOptions::Layout::Single;
    m->Set(DC::PatientName, std::string("Phantom^Cardiac"));
    m->Set(DC::PatientID, std::string("CARDIO4D"));
    m->Set(DC::StudyInstanceUID, ids_.study);
    m->Set(DC::StudyDescription, std::string("cardio4d 4D cardiac CT"));
    m->Set(DC::StudyID, std::string("1"));
    m->Set(DC::FrameOfReferenceUID, ids_.frameOfReference);
    m->Set(DC::SeriesInstanceUID, ids_.series[single ? 0 : phase]);
    m->Set(DC::SeriesNumber, static_cast<int>(single ? 1 : phase + 1));
    m->Set(DC::SeriesDescription, seriesDescription(phase));
    m->Set(DC::InstanceNumber, instance);
    m->Set(DC::Manufacturer, std::string(o_.vendor == Vendor::Siemens ? "SIEMENS"
                                         : o_.vendor == Vendor::Ge    ? "GE MEDICAL SYSTEMS"
                                                                      : "cardio4d"));
    m->Set(DC::ConvolutionKernel, std::string(o_.vendor == Vendor::Siemens ? "B26f" : "STANDARD"));
    m->Set(DC::PatientPosition, std::string(o_.feetFirst ? "FFS" : "HFS"));
    m->Set(DC::ImageType, std::string("ORIGINAL\\PRIMARY\\AXIAL"));
    if (o_.gantryTiltDegrees != 0) m->Set(DC::GantryDetectorTilt, o_.gantryTiltDegrees);
    if (coding_.paddingStored)
      m->Set(DC::PixelPaddingValue,
             vtkDICOMValue(coding_.isSigned ? vtkDICOMVR::SS : vtkDICOMVR::US,
                           *coding_.paddingStored));
    setPhaseTags(m, phase);
    return m;
  }

  // Slice z of phase k as stored values (file-native row order: row 0 first).
  vtkNew<vtkImageData> sliceImage(std::size_t phase, int z, double intercept,
                                  const std::string& path) const {
    const VolumeGeometry& g = series_.geometry();
    const int nx = g.dimensions[0], ny = g.dimensions[1];
    vtkNew<vtkImageData> image;
    image->SetDimensions(nx, ny, 1);
    image->SetSpacing(g.spacing[0], g.spacing[1], g.spacing[2]);
    image->AllocateScalars(coding_.isSigned ? VTK_SHORT : VTK_UNSIGNED_SHORT, 1);
    const int16_t* hu = series_.phase(phase).volume.data() + static_cast<std::size_t>(z) * nx * ny;
    const double lo = coding_.isSigned ? -32768.0 : 0.0;
    const double hi = coding_.isSigned ? 32767.0 : 65535.0;
    for (std::size_t n = 0; n < static_cast<std::size_t>(nx) * ny; ++n) {
      const double stored = isPadding(hu[n]) ? *coding_.paddingStored : hu[n] - intercept;
      if (stored < lo || stored > hi)
        throw std::invalid_argument(path + ": HU " + std::to_string(hu[n]) +
                                    " does not fit the pixel range with intercept " +
                                    std::to_string(intercept));
      if (coding_.isSigned)
        static_cast<int16_t*>(image->GetScalarPointer())[n] = static_cast<int16_t>(stored);
      else
        static_cast<uint16_t*>(image->GetScalarPointer())[n] = static_cast<uint16_t>(stored);
    }
    return image;
  }

  // Columns: row direction, column direction, slice normal; translation: the slice's position.
  vtkNew<vtkMatrix4x4> patientMatrix(int z) const {
    const VolumeGeometry& g = series_.geometry();
    Vec3 position = g.voxelToWorld({0.0, 0.0, static_cast<double>(z)});
    const double shift = z * g.spacing[2] * std::tan(o_.gantryTiltDegrees * kPi / 180.0);
    for (int r = 0; r < 3; ++r) position[r] += shift * g.direction[r][1];
    const Mat3& d = g.direction;
    const Vec3 normal{d[1][0] * d[2][1] - d[2][0] * d[1][1], d[2][0] * d[0][1] - d[0][0] * d[2][1],
                      d[0][0] * d[1][1] - d[1][0] * d[0][1]};
    vtkNew<vtkMatrix4x4> m;
    for (int r = 0; r < 3; ++r) {
      m->SetElement(r, 0, d[r][0]);
      m->SetElement(r, 1, d[r][1]);
      m->SetElement(r, 2, normal[r]);
      m->SetElement(r, 3, position[r]);
    }
    return m;
  }

  void writeSlice(std::size_t phase, int z, int instance, const std::string& path) const {
    const double intercept = sliceIntercept(coding_, o_.perSliceIntercept, z);
    vtkNew<vtkImageData> image = sliceImage(phase, z, intercept, path);
    vtkNew<vtkCardiacCTGenerator> generator;
    vtkNew<vtkDICOMMetaData> attributes = fixedAttributes(phase, instance);
    generator->SetFixedAttributes(attributes);
    vtkNew<vtkMatrix4x4> matrix = patientMatrix(z);
    vtkNew<vtkDICOMWriter> writer;
    VtkErrorLog errors;
    errors.watch(writer);
    writer->SetInputData(image);
    writer->SetGenerator(generator);
    writer->SetFileName(path.c_str());
    writer->SetMemoryRowOrderToFileNative();
    writer->SetPatientMatrix(matrix);
    writer->SetRescaleIntercept(intercept);
    writer->SetRescaleSlope(1.0);
    writer->Write();
    errors.throwIfAny(path);
  }

  const PhaseSeries& series_;
  std::string folder_;
  DicomExportOptions o_;
  PixelCoding coding_;
  SeriesIds ids_;
  mutable std::mt19937 random_;
};

}  // namespace

std::vector<std::string> DicomSeriesWriter::write(const PhaseSeries& series,
                                                  const std::string& folder) const {
  if (series.empty()) throw std::invalid_argument(folder + ": no phase to write");
  options_.validate();
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (!fs::is_directory(folder))
    throw std::invalid_argument(folder + ": cannot create folder" +
                                (ec ? " (" + ec.message() + ")" : std::string()));
  return Writer(series, folder, options_).run();
}

}  // namespace cardio
