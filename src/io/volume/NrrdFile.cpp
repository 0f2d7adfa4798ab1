#include "io/volume/NrrdFile.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/volume/GzipFile.h"
#include "io/volume/HeaderFields.h"
#include "io/volume/HeaderText.h"
#include "io/volume/RawFile.h"
#include "io/volume/VoxelType.h"
#include "io/volume/VtkImageConversion.h"
#include "io/volume/VtkImageGeometry.h"

namespace cardio {

namespace {

using Text = HeaderText;

// Key/value pairs that carry the R-R timing of a 4D file.
constexpr const char* kRrPercentKey = "cardio4d_rr_percent";
constexpr const char* kRrIntervalKey = "cardio4d_rr_interval_ms";

void parseHeaderLine(const std::string& line, HeaderFields& h, const std::string& path) {
  const auto kv = line.find(":=");
  const auto colon = line.find(": ");
  if (kv != std::string::npos && (colon == std::string::npos || kv < colon)) {
    h.keyValues[Text::trim(line.substr(0, kv))] = Text::trim(line.substr(kv + 2));
  } else if (colon != std::string::npos) {
    h.fields[Text::lower(Text::trim(line.substr(0, colon)))] = Text::trim(line.substr(colon + 2));
  } else {
    throw std::invalid_argument(path + ": malformed NRRD header line '" +
                                Text::printable(line.substr(0, 40)) + "'");
  }
}

HeaderFields readHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open");
  std::string line;
  if (!std::getline(in, line) || line.rfind("NRRD000", 0) != 0)
    throw std::invalid_argument(path + ": not a NRRD file (no NRRD000x magic)");
  HeaderFields h;
  while (std::getline(in, line)) {
    if (in.tellg() > HeaderFields::kMaxBytes)
      throw std::invalid_argument(path + ": NRRD header has no end (no blank line)");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) break;
    if (line[0] != '#') parseHeaderLine(line, h, path);
  }
  h.bytes = in.tellg() < 0 ? RawFile::size(path) : static_cast<std::uint64_t>(in.tellg());
  return h;
}

// "(a,b,c) (d,e,f) none" -> one entry per axis; "none" is an empty vector.
std::vector<std::vector<double>> vectors(const std::string& text, const std::string& path,
                                         const std::string& field) {
  std::vector<std::vector<double>> out;
  std::size_t i = 0;
  while ((i = text.find_first_not_of(" \t", i)) != std::string::npos) {
    if (text[i] == '(') {
      const auto close = text.find(')', i);
      if (close == std::string::npos)
        throw std::invalid_argument(path + ": " + field + " has an unclosed '('");
      std::string inner = text.substr(i + 1, close - i - 1);
      std::replace(inner.begin(), inner.end(), ',', ' ');
      out.push_back(Text::numbers(inner, 3, path, field));
      i = close + 1;
    } else {
      const auto end = text.find_first_of(" \t", i);
      const std::string word = text.substr(i, end == std::string::npos ? end : end - i);
      if (word != "none")
        throw std::invalid_argument(path + ": " + field + " holds '" + word + "'");
      out.emplace_back();
      i = end;
    }
  }
  return out;
}

// Sign of each axis of the NRRD "space" relative to LPS. The right-handed spaces without an
// anatomical meaning (none given, scanner-xyz, 3D-right-handed) are taken as LPS; 3D-left-handed
// is refused: read as LPS it would show the patient mirrored. Throws for other spaces.
std::array<double, 3> spaceSigns(const std::string& space, const std::string& path) {
  const std::string s = Text::lower(space);
  if (s.empty() || s == "left-posterior-superior" || s == "lps" || s == "scanner-xyz" ||
      s == "3d-right-handed")
    return {1, 1, 1};
  if (s == "3d-left-handed")
    throw std::invalid_argument(path + ": NRRD space '" + space +
                                "' is left-handed with no anatomical meaning: it cannot be "
                                "mapped to patient LPS without mirroring");
  if (s == "right-anterior-superior" || s == "ras") return {-1, -1, 1};
  if (s == "left-anterior-superior" || s == "las") return {1, -1, 1};
  throw std::invalid_argument(path + ": unsupported NRRD space '" + space + "'");
}

// Axes 0-2 must be spatial, axis 3 (if any) the phase: per-voxel components are refused.
void checkKinds(const HeaderFields& h, const std::string& path) {
  std::istringstream in(h.get("kinds"));
  std::string kind;
  for (std::size_t a = 0; in >> kind; ++a) {
    const std::string k = Text::lower(kind);
    const bool spatial = k == "domain" || k == "space" || k == "???" || k == "none";
    const bool phase = k == "list" || k == "time" || k == "domain" || k == "none" || k == "???";
    if ((a < 3 && !spatial) || (a == 3 && !phase))
      throw std::invalid_argument(path + ": axis " + std::to_string(a) + " is of kind '" + kind +
                                  "' (per-voxel components are not CT data)");
  }
}

// Spacing and direction from "space directions": axis c is direction column c times spacing c.
void setSpaceDirections(const HeaderFields& h, std::size_t nd, const std::array<double, 3>& sign,
                        VolumeGeometry& g, const std::string& path) {
  const auto axes = vectors(h.get("space directions"), path, "space directions");
  if (axes.size() != nd)
    throw std::invalid_argument(path + ": space directions lists " + std::to_string(axes.size()) +
                                " axes for dimension " + std::to_string(nd));
  for (std::size_t a = 0; a < nd; ++a)
    if (axes[a].empty() != (a == 3))
      throw std::invalid_argument(path + ": axis " + std::to_string(a) +
                                  (a == 3 ? " (phase) must have space direction 'none'"
                                          : " has no space direction (per-voxel components?)"));
  for (int c = 0; c < 3; ++c) {
    const double length = std::hypot(axes[c][0], axes[c][1], axes[c][2]);
    g.spacing[c] = length;
    for (int r = 0; r < 3; ++r) g.direction[r][c] = length > 0 ? sign[r] * axes[c][r] / length : 0;
  }
}

VolumeGeometry geometry(const HeaderFields& h, const std::vector<int>& sizes,
                        const std::string& path) {
  if (h.has("kinds")) checkKinds(h, path);
  VolumeGeometry g;
  for (int a = 0; a < 3; ++a) g.dimensions[a] = sizes[a];
  const std::array<double, 3> sign = spaceSigns(h.get("space"), path);
  if (h.has("space directions")) {
    setSpaceDirections(h, sizes.size(), sign, g, path);
  } else if (h.has("spacings")) {
    std::istringstream in(h.get("spacings"));
    std::string token;
    for (int a = 0; a < 3 && in >> token; ++a) g.spacing[a] = Text::number(token, path, "spacings");
  }
  if (h.has("space origin")) {
    const auto origin = vectors(h.get("space origin"), path, "space origin");
    if (origin.size() != 1 || origin[0].empty())
      throw std::invalid_argument(path + ": space origin must be one (x,y,z) vector");
    for (int r = 0; r < 3; ++r) g.origin[r] = sign[r] * origin[0][r];
  }
  g.validate(path);
  return g;
}

CardiacTiming timing(const HeaderFields& h, std::size_t phases, const std::string& path) {
  CardiacTiming t;
  const auto percent = h.keyValues.find(kRrPercentKey);
  if (percent != h.keyValues.end())
    t.rrPercent = Text::numbers(percent->second, phases, path, kRrPercentKey);
  const auto interval = h.keyValues.find(kRrIntervalKey);
  if (interval != h.keyValues.end())
    t.rrIntervalMs = Text::number(interval->second, path, kRrIntervalKey);
  return t;
}

void swapBytes(std::vector<char>& data, std::size_t width) {
  for (std::size_t i = 0; i + width <= data.size(); i += width)
    std::reverse(data.begin() + i, data.begin() + i + width);
}

// "byte skip: -1" means the voxels are the file's last bytes.
std::vector<char> readRaw(const std::string& dataPath, std::uint64_t offset, double byteSkip,
                          std::uint64_t needed, const std::string& layout) {
  const std::uint64_t size = RawFile::size(dataPath);
  offset = byteSkip < 0 ? (size >= needed ? size - needed : 0)
                        : offset + static_cast<std::uint64_t>(byteSkip);
  RawFile::requireBytes(dataPath, size > offset ? size - offset : 0, needed, layout);
  std::vector<char> data(needed);
  std::ifstream in(dataPath, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(offset));
  in.read(data.data(), static_cast<std::streamsize>(needed));
  if (static_cast<std::uint64_t>(in.gcount()) != needed)
    throw std::invalid_argument(dataPath + ": read failed");
  return data;
}

// The `needed` voxel bytes, attached or in the detached "data file", raw or gzip-encoded.
std::vector<char> readData(const HeaderFields& h, std::uint64_t needed, const std::string& layout,
                           const std::string& path) {
  std::string dataPath = path;
  std::uint64_t offset = h.bytes;
  const std::string detached = h.has("data file") ? h.get("data file") : h.get("datafile");
  if (!detached.empty()) {
    if (detached.find(' ') != std::string::npos || detached.rfind("LIST", 0) == 0)
      throw std::invalid_argument(path + ": multi-file NRRD data is not supported");
    dataPath = RawFile::dataFile(path, detached);
    offset = 0;
  }
  if (Text::number(h.get("line skip", "0"), path, "line skip") != 0)
    throw std::invalid_argument(path + ": 'line skip' is not supported");
  const double byteSkip = Text::number(h.get("byte skip", "0"), path, "byte skip");
  const std::string encoding = Text::lower(h.get("encoding"));
  if (encoding == "raw") return readRaw(dataPath, offset, byteSkip, needed, layout);
  if (encoding == "gzip" || encoding == "gz") {
    std::vector<char> data;
    RawFile::requireBytes(dataPath, GzipFile::inflate(dataPath, offset, needed, &data), needed,
                          layout);
    return data;
  }
  throw std::invalid_argument(path + ": NRRD encoding '" + h.get("encoding") +
                              "' is not supported (use raw or gzip)");
}

Volume phaseVolume(char* voxels, const VolumeGeometry& g, const VoxelType& type,
                   const std::string& source, NanPolicy nan) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  VtkImageGeometry::apply(image, g);
  auto scalars = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(type.vtkType));
  scalars->SetVoidArray(voxels, static_cast<vtkIdType>(g.voxelCount()), 1);
  image->GetPointData()->SetScalars(scalars);
  return fromVtkImage(image, source, nan);
}

std::string vector3(const Vec3& v) {
  return "(" + Text::exact(v[0]) + "," + Text::exact(v[1]) + "," + Text::exact(v[2]) + ")";
}

std::string timingFields(std::size_t phases, const CardiacTiming& timing) {
  if (phases < 2) return "";
  std::string fields;
  if (!timing.rrPercent.empty()) {
    std::string list;
    for (double p : timing.rrPercent) list += (list.empty() ? "" : " ") + Text::exact(p);
    fields += std::string(kRrPercentKey) + ":=" + list + "\n";
  }
  if (timing.rrIntervalMs)
    fields += std::string(kRrIntervalKey) + ":=" + Text::exact(*timing.rrIntervalMs) + "\n";
  return fields;
}

std::string header(const VolumeGeometry& g, std::size_t phases, const CardiacTiming& timing) {
  const bool series = phases > 1;
  std::ostringstream h;
  h << "NRRD0004\n# written by cardio4d\ntype: short\ndimension: " << (series ? 4 : 3) << "\n";
  h << "space: left-posterior-superior\nsizes: " << g.dimensions[0] << " " << g.dimensions[1] << " "
    << g.dimensions[2];
  if (series) h << " " << phases;
  h << "\nspace directions:";
  for (int c = 0; c < 3; ++c) {
    Vec3 axis;
    for (int r = 0; r < 3; ++r) axis[r] = g.direction[r][c] * g.spacing[c];
    h << " " << vector3(axis);
  }
  h << (series ? " none\nkinds: domain domain domain list\n" : "\nkinds: domain domain domain\n");
  h << "endian: " << (VoxelType::littleEndianHost() ? "little" : "big") << "\nencoding: raw\n";
  h << "space origin: " << vector3(g.origin) << "\n" << timingFields(phases, timing) << "\n";
  return h.str();
}

}  // namespace

VolumeStack NrrdFile::read(const std::string& path, NanPolicy nan) {
  const HeaderFields h = readHeader(path);
  for (const char* field : {"type", "dimension", "sizes", "encoding"})
    if (!h.has(field)) throw std::invalid_argument(path + ": NRRD header lacks '" + field + "'");
  const double nd = Text::number(h.get("dimension"), path, "dimension");
  if (nd != 3 && nd != 4)
    throw std::invalid_argument(path + ": NRRD dimension " + h.get("dimension") +
                                ": expected 3 (a volume) or 4 (volumes over the cardiac cycle)");
  const std::vector<int> sizes =
      Text::dimensions(h.get("sizes"), static_cast<std::size_t>(nd), path, "sizes");
  const VoxelType type = VoxelType::nrrd(h.get("type"), path);
  const VolumeGeometry g = geometry(h, sizes, path);
  const std::size_t phases = nd == 4 ? static_cast<std::size_t>(sizes[3]) : 1;
  const std::size_t volumeBytes = g.voxelCount() * type.bytes;
  std::vector<char> data =
      readData(h, volumeBytes * phases, Text::layout(sizes, h.get("type")), path);
  const bool little = VoxelType::littleEndianHost();
  const std::string endian = Text::lower(h.get("endian", little ? "little" : "big"));
  if (type.bytes > 1 && (endian == "little") != little) swapBytes(data, type.bytes);

  VolumeStack stack;
  stack.timing = timing(h, phases, path);
  for (std::size_t k = 0; k < phases; ++k)
    stack.volumes.push_back(phaseVolume(data.data() + k * volumeBytes, g, type,
                                        VolumeStack::phaseSource(path, k, phases), nan));
  return stack;
}

void NrrdFile::write(const std::vector<const Volume*>& volumes, const CardiacTiming& timing,
                     const std::string& path) {
  RawFile::write(path, header(volumes.front()->geometry(), volumes.size(), timing), volumes);
}

}  // namespace cardio
