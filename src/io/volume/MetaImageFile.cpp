#include "io/volume/MetaImageFile.h"

#include <vtkImageData.h>
#include <vtkMetaImageReader.h>
#include <vtkNew.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/volume/GzipFile.h"
#include "io/volume/HeaderFields.h"
#include "io/volume/HeaderText.h"
#include "io/volume/RawFile.h"
#include "io/volume/VoxelType.h"
#include "io/VtkErrorLog.h"
#include "io/volume/VtkImageConversion.h"
#include "io/volume/VtkImageGeometry.h"

namespace cardio {

namespace {

namespace fs = std::filesystem;
using Text = HeaderText;

HeaderFields readHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open");
  HeaderFields h;
  std::string line;
  while (std::getline(in, line) && in.tellg() < HeaderFields::kMaxBytes) {
    line = Text::trim(line);
    if (line.empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      throw std::invalid_argument(path + ": not a MetaImage header (line '" +
                                  Text::printable(line.substr(0, 40)) + "')");
    const std::string key = Text::trim(line.substr(0, eq));
    h.fields[key] = Text::trim(line.substr(eq + 1));
    if (key == "ElementDataFile") {
      h.bytes = in.tellg() < 0 ? RawFile::size(path) : static_cast<std::uint64_t>(in.tellg());
      return h;
    }
  }
  throw std::invalid_argument(path + ": not a MetaImage header (no ElementDataFile line)");
}

VolumeGeometry geometry(const HeaderFields& h, const std::string& path) {
  const double n = Text::number(h.get("NDims"), path, "NDims");
  if (n != 2 && n != 3)
    throw std::invalid_argument(
        path + ": NDims = " + h.get("NDims") +
        ": a MetaImage must be one 2D or 3D volume (store 4D as a folder, one file per phase)");
  const std::size_t nd = static_cast<std::size_t>(n);
  const std::vector<int> dims = Text::dimensions(h.get("DimSize"), nd, path, "DimSize");
  VolumeGeometry g;
  g.dimensions = {dims[0], dims[1], nd == 3 ? dims[2] : 1};
  const std::string spacing = h.first({"ElementSpacing", "ElementSize"});
  const std::string origin = h.first({"Offset", "Origin", "Position"});
  const std::string matrix = h.first({"TransformMatrix", "Rotation", "Orientation"});
  const auto s = spacing.empty() ? std::vector<double>(nd, 1.0)
                                 : Text::numbers(spacing, nd, path, "ElementSpacing");
  const auto o =
      origin.empty() ? std::vector<double>(nd, 0.0) : Text::numbers(origin, nd, path, "Offset");
  for (std::size_t a = 0; a < nd; ++a) {
    g.spacing[a] = s[a];
    g.origin[a] = o[a];
  }
  if (!matrix.empty()) {
    // As ITK writes it: the direction of axis c is the c-th group of NDims numbers.
    const auto m = Text::numbers(matrix, nd * nd, path, "TransformMatrix");
    for (std::size_t c = 0; c < nd; ++c)
      for (std::size_t r = 0; r < nd; ++r) g.direction[r][c] = m[c * nd + r];
  }
  g.validate(path);
  return g;
}

void requireScalarBinary(const HeaderFields& h, const std::string& path) {
  if (Text::lower(h.get("BinaryData", "True")) != "true")
    throw std::invalid_argument(path + ": ASCII MetaImage data is not supported");
  const std::string channels = h.get("ElementNumberOfChannels", "1");
  if (Text::number(channels, path, "ElementNumberOfChannels") != 1)
    throw std::invalid_argument(path + ": ElementNumberOfChannels = " + channels +
                                " (RGB or vector voxels, not one CT value per voxel)");
}

// Throws unless the data file holds the voxels the header describes.
void checkData(const HeaderFields& h, const VolumeGeometry& g, const VoxelType& type,
               const std::string& path) {
  requireScalarBinary(h, path);
  const std::string dataFile = h.get("ElementDataFile");
  const bool local = Text::lower(dataFile) == "local";
  if (!local && (dataFile == "LIST" || dataFile.find('%') != std::string::npos))
    return;  // slice-per-file layouts: VTK checks each file
  const std::string where = local ? path : RawFile::dataFile(path, dataFile);
  const double skip =
      local ? static_cast<double>(h.bytes)
            : std::max(0.0, Text::number(h.get("HeaderSize", "0"), path, "HeaderSize"));
  const std::uint64_t offset = static_cast<std::uint64_t>(skip);
  const std::uint64_t needed = g.voxelCount() * type.bytes;
  const std::string layout =
      Text::layout({g.dimensions[0], g.dimensions[1], g.dimensions[2]}, h.get("ElementType"));
  if (Text::lower(h.get("CompressedData", "False")) == "true") {
    // MetaIO prints "Uncompress failed" and hands back zeros: inflate once here to know.
    RawFile::requireBytes(where, GzipFile::inflate(where, offset, needed), needed,
                          layout + " (compressed)");
    return;
  }
  const std::uint64_t size = RawFile::size(where);
  RawFile::requireBytes(where, size > skip ? size - offset : 0, needed, layout);
}

std::string header(const VolumeGeometry& g, const std::string& dataFile) {
  std::ostringstream h;
  h << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = "
    << (VoxelType::littleEndianHost() ? "False" : "True")
    << "\nCompressedData = False\nTransformMatrix =";
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) h << " " << Text::exact(g.direction[r][c]);
  h << "\nOffset = " << Text::exact(g.origin[0]) << " " << Text::exact(g.origin[1]) << " "
    << Text::exact(g.origin[2])
    << "\nCenterOfRotation = 0 0 0\nElementSpacing = " << Text::exact(g.spacing[0]) << " "
    << Text::exact(g.spacing[1]) << " " << Text::exact(g.spacing[2])
    << "\nDimSize = " << g.dimensions[0] << " " << g.dimensions[1] << " " << g.dimensions[2]
    << "\nElementType = MET_SHORT\nElementDataFile = " << dataFile << "\n";
  return h.str();
}

}  // namespace

Volume MetaImageFile::read(const std::string& path, NanPolicy nan) {
  const HeaderFields h = readHeader(path);
  const VolumeGeometry g = geometry(h, path);
  checkData(h, g, VoxelType::metaImage(h.get("ElementType"), path), path);
  vtkNew<vtkMetaImageReader> reader;
  VtkErrorLog log;
  log.watch(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  log.throwIfAny(path);
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] != g.dimensions[0] || dims[1] != g.dimensions[1] || dims[2] != g.dimensions[2])
    throw std::invalid_argument(path + ": VTK read " + std::to_string(dims[0]) + "x" +
                                std::to_string(dims[1]) + "x" + std::to_string(dims[2]) +
                                " voxels, the header says " + g.describe());
  VtkImageGeometry::apply(image, g);  // the header's doubles and direction, which VTK 9.1 drops
  return fromVtkImage(image, path, nan);
}

void MetaImageFile::write(const Volume& volume, const std::string& path, bool detached) {
  if (!detached) {
    RawFile::write(path, header(volume.geometry(), "LOCAL"), {&volume});
    return;
  }
  const fs::path rawPath = fs::path(path).replace_extension(".raw");
  RawFile::write(path, header(volume.geometry(), rawPath.filename().string()), {});
  RawFile::write(rawPath.string(), "", {&volume});
}

}  // namespace cardio
