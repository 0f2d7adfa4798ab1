#include "io/dicom/DicomSecondaryCapture.h"

#include <vtkDICOMDictionary.h>
#include <vtkDICOMMetaData.h>
#include <vtkDICOMSCGenerator.h>
#include <vtkDICOMWriter.h>
#include <vtkImageData.h>
#include <vtkNew.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "io/dicom/DicomFolderScan.h"
#include "io/VtkErrorLog.h"

namespace cardio {
namespace {

void setIfAny(vtkDICOMMetaData* m, vtkDICOMTag tag, const std::string& value) {
  if (!value.empty()) m->Set(tag, value);
}

unsigned char byteOf(float v) {
  return static_cast<unsigned char>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

}  // namespace

DicomSlice DicomSecondaryCapture::studyOf(const std::string& dicomPath) {
  const DicomScan scan = DicomFolderScan::scan(dicomPath);
  if (scan.slices.empty())
    throw std::invalid_argument(dicomPath + ": no DICOM image to take the study from");
  return scan.slices.front();
}

void DicomSecondaryCapture::write(const RgbaImage& image, const std::string& path,
                                  const DicomSlice& study, const std::string& description) {
  if (image.empty()) throw std::invalid_argument(path + ": empty image");
  vtkNew<vtkImageData> rgb;
  rgb->SetDimensions(image.width(), image.height(), 1);
  rgb->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(rgb->GetScalarPointer());
  for (int row = 0; row < image.height(); ++row)  // file row 0 is the top
    for (int x = 0; x < image.width(); ++x) {
      const float* p = image.pixel(x, image.height() - 1 - row);
      unsigned char* o = out + 3 * (static_cast<std::size_t>(row) * image.width() + x);
      for (int c = 0; c < 3; ++c) o[c] = byteOf(p[c]);
    }
  vtkNew<vtkDICOMMetaData> meta;
  setIfAny(meta, DC::StudyInstanceUID, study.studyUid);
  setIfAny(meta, DC::PatientName, study.patientName);
  setIfAny(meta, DC::PatientID, study.patientId);
  setIfAny(meta, DC::StudyID, study.studyId);
  setIfAny(meta, DC::StudyDate, study.studyDate);
  setIfAny(meta, DC::StudyTime, study.studyTime);
  setIfAny(meta, DC::StudyDescription, study.studyDescription);
  setIfAny(meta, DC::AccessionNumber, study.accession);
  meta->Set(DC::SeriesDescription, description);
  meta->Set(DC::Modality, std::string("OT"));
  vtkNew<vtkDICOMSCGenerator> generator;
  vtkNew<vtkDICOMWriter> writer;
  VtkErrorLog errors;
  errors.watch(writer);
  writer->SetInputData(rgb);
  writer->SetGenerator(generator);
  writer->SetMetaData(meta);
  writer->SetFileName(path.c_str());
  writer->SetMemoryRowOrderToFileNative();
  writer->SetSeriesDescription(description.c_str());
  writer->Write();
  errors.throwIfAny(path);
}

}  // namespace cardio
