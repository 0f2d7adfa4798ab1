#include "io/VolumeFile.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkMetaImageReader.h>
#include <vtkNIFTIImageHeader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkShortArray.h>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "io/NrrdWriter.h"
#include "io/VtkImageConversion.h"

namespace cardio {

namespace {

namespace fs = std::filesystem;

// NIfTI world space is RAS, ours (DICOM, ITK, NRRD "left-posterior-superior") is LPS.
constexpr double kRasToLps[3] = {-1.0, -1.0, 1.0};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

// Header text quoted in a message, binary garbage shown as '?'.
std::string printable(std::string s) {
  for (char& c : s)
    if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
  return s;
}

std::string exact(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::string shortest(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

bool littleEndianHost() {
  const std::uint16_t probe = 1;
  return *reinterpret_cast<const unsigned char*>(&probe) == 1;
}

void requireFile(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw std::invalid_argument(path + ": no such file");
  if (!fs::is_regular_file(path, ec)) throw std::invalid_argument(path + ": not a regular file");
}

std::uint64_t fileSize(const std::string& path) { return fs::file_size(path); }

void requireBytes(const std::string& path, std::uint64_t available, std::uint64_t needed,
                  const std::string& layout) {
  if (available < needed)
    throw std::invalid_argument(path + ": truncated voxel data: the header describes " + layout +
                                " = " + std::to_string(needed) + " bytes, the file holds " +
                                std::to_string(available));
}

// Numbers of a header field, e.g. "0.957 0.957 1.5"; throws naming the file and the field.
std::vector<double> numbers(const std::string& text, const std::string& path,
                            const std::string& field) {
  std::istringstream in(text);
  std::vector<double> out;
  std::string token;
  while (in >> token) {
    try {
      std::size_t used = 0;
      const double d = std::stod(token, &used);
      if (used == token.size() && std::isfinite(d)) {
        out.push_back(d);
        continue;
      }
    } catch (const std::exception&) {
    }
    throw std::invalid_argument(path + ": " + field + " holds '" + token + "', not a number");
  }
  return out;
}

std::vector<double> numbers(const std::string& text, std::size_t count, const std::string& path,
                            const std::string& field) {
  std::vector<double> out = numbers(text, path, field);
  if (out.size() != count)
    throw std::invalid_argument(path + ": " + field + " needs " + std::to_string(count) +
                                " numbers, got '" + text + "'");
  return out;
}

// Dimensions as a header states them, refused (with the values) unless positive integers.
std::vector<int> dimensions(const std::string& text, std::size_t count, const std::string& path,
                            const std::string& field) {
  const std::vector<double> values = numbers(text, count, path, field);
  std::vector<int> out;
  for (double v : values) {
    if (v < 1 || v > 65536 || v != std::floor(v))
      throw std::invalid_argument(path + ": impossible dimensions " + field + " '" + text + "'");
    out.push_back(static_cast<int>(v));
  }
  return out;
}

std::string layoutText(const std::vector<int>& sizes, const std::string& type) {
  std::string s;
  for (int n : sizes) s += (s.empty() ? "" : "x") + std::to_string(n);
  return s + " " + type;
}

struct VoxelType {
  int vtkType;
  std::size_t bytes;
};

bool orthonormal(const Mat3& m) {
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double dot = 0;
      for (int r = 0; r < 3; ++r) dot += m[r][a] * m[r][b];
      if (std::abs(dot - (a == b ? 1.0 : 0.0)) > 1e-4) return false;
    }
  return true;
}

double determinant(const Mat3& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

void setImageGeometry(vtkImageData* image, const VolumeGeometry& g) {
  image->SetDimensions(g.dimensions[0], g.dimensions[1], g.dimensions[2]);
  image->SetSpacing(g.spacing.data());
  image->SetOrigin(g.origin.data());
  double m[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[3 * r + c] = g.direction[r][c];
  image->SetDirectionMatrix(m);
}

bool equallySpaced(const std::vector<double>& percent) {
  const double n = static_cast<double>(percent.size());
  for (std::size_t k = 0; k < percent.size(); ++k)
    if (std::abs(percent[k] - 100.0 * k / n) > 1e-9) return false;
  return true;
}

// VTK reports errors through vtkErrorMacro, which prints them and carries on; an ErrorEvent
// observer collects them instead, so that they become one exception naming the file.
class VtkErrorLog {
 public:
  VtkErrorLog() {
    callback_->SetCallback(&VtkErrorLog::record);
    callback_->SetClientData(this);
  }
  ~VtkErrorLog() {
    for (auto& [object, tag] : watched_) object->RemoveObserver(tag);
  }
  VtkErrorLog(const VtkErrorLog&) = delete;
  VtkErrorLog& operator=(const VtkErrorLog&) = delete;

  void watch(vtkObject* object) {
    watched_.emplace_back(object, object->AddObserver(vtkCommand::ErrorEvent, callback_));
  }
  void throwIfAny(const std::string& path) const {
    if (!messages_.empty()) throw std::invalid_argument(path + ": " + messages_);
  }

 private:
  // "ERROR: In <source>, line <n>\n<class> (<address>): <message>" -> "<message>". The
  // executive's "Algorithm ... returned failure" only repeats that a reader failed: dropped.
  static void record(vtkObject*, unsigned long, void* self, void* text) {
    auto* log = static_cast<VtkErrorLog*>(self);
    std::string message = text ? static_cast<const char*>(text) : "VTK error";
    const auto newline = message.find('\n');
    const auto colon = message.find("): ", newline == std::string::npos ? 0 : newline);
    if (colon != std::string::npos) message = message.substr(colon + 3);
    message = trim(message.substr(0, message.find('\n')));
    if (message.rfind("Algorithm ", 0) == 0 &&
        message.find("returned failure") != std::string::npos)
      message = log->messages_.empty() ? "VTK could not read the file" : "";
    if (!message.empty()) log->messages_ += (log->messages_.empty() ? "" : "; ") + message;
  }

  vtkNew<vtkCallbackCommand> callback_;
  std::vector<std::pair<vtkObject*, unsigned long>> watched_;
  std::string messages_;
};

// Inflates the gzip or zlib stream stored in `path` from byte `offset`, up to `limit` bytes,
// appending them to `out` when given (grown as data arrives, so a header that lies about the
// size cannot make us allocate it). Returns the bytes inflated; throws naming the file when the
// stream is corrupt or cut short (which VTK's NIfTI reader and MetaIO do not report).
std::uint64_t inflateStream(const std::string& path, std::uint64_t offset, std::uint64_t limit,
                            std::vector<char>* out = nullptr) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(offset));
  z_stream z{};
  if (inflateInit2(&z, 32 + MAX_WBITS) != Z_OK)  // 32: either a gzip or a zlib header
    throw std::runtime_error(path + ": cannot start zlib");
  std::vector<char> input(1 << 20), chunk(1 << 22);
  std::uint64_t produced = 0;
  int status = Z_OK;
  while (produced < limit) {
    if (z.avail_in == 0) {
      in.read(input.data(), static_cast<std::streamsize>(input.size()));
      z.next_in = reinterpret_cast<Bytef*>(input.data());
      z.avail_in = static_cast<uInt>(in.gcount());
      if (z.avail_in == 0) break;
    }
    z.next_out = reinterpret_cast<Bytef*>(chunk.data());
    z.avail_out = static_cast<uInt>(std::min<std::uint64_t>(chunk.size(), limit - produced));
    const uInt before = z.avail_out;
    status = inflate(&z, Z_NO_FLUSH);
    const uInt got = before - z.avail_out;
    if (out) out->insert(out->end(), chunk.data(), chunk.data() + got);
    produced += got;
    if (status == Z_STREAM_END) {
      if (z.avail_in == 0 && in.peek() == EOF) break;
      if (inflateReset(&z) != Z_OK) break;  // concatenated gzip members are one stream
      status = Z_OK;
    } else if (status != Z_OK && status != Z_BUF_ERROR) {
      inflateEnd(&z);
      throw std::invalid_argument(path + ": corrupt compressed data (" +
                                  std::string(z.msg ? z.msg : "zlib error") + ")");
    }
  }
  inflateEnd(&z);
  if (produced < limit && status != Z_STREAM_END)
    throw std::invalid_argument(path + ": compressed data ends early after " +
                                std::to_string(produced) + " bytes (truncated file)");
  return produced;
}

// ---------------------------------------------------------------------------------------------
// MetaImage. VTK 9.1's reader ignores TransformMatrix and accepts short files (MetaIO only
// prints "data not read completely"), so the header is parsed and checked here and VTK reads
// the voxels (which also covers zlib-compressed data).

struct HeaderFields {
  std::map<std::string, std::string> fields;
  std::map<std::string, std::string> keyValues;  // NRRD "key:=value"
  std::uint64_t bytes = 0;                       // where attached data starts

  bool has(const std::string& key) const { return fields.count(key) > 0; }
  std::string get(const std::string& key, const std::string& fallback = "") const {
    const auto it = fields.find(key);
    return it == fields.end() ? fallback : it->second;
  }
  // The first of several synonyms present, as MetaIO accepts Offset/Origin/Position.
  std::string first(std::initializer_list<const char*> keys) const {
    for (const char* k : keys)
      if (has(k)) return get(k);
    return "";
  }
};

constexpr std::streamoff kMaxHeaderBytes = 1 << 20;

HeaderFields readMetaImageHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open");
  HeaderFields h;
  std::string line;
  while (std::getline(in, line) && in.tellg() < kMaxHeaderBytes) {
    line = trim(line);
    if (line.empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      throw std::invalid_argument(path + ": not a MetaImage header (line '" +
                                  printable(line.substr(0, 40)) + "')");
    const std::string key = trim(line.substr(0, eq));
    h.fields[key] = trim(line.substr(eq + 1));
    if (key == "ElementDataFile") {
      h.bytes = in.tellg() < 0 ? fileSize(path) : static_cast<std::uint64_t>(in.tellg());
      return h;
    }
  }
  throw std::invalid_argument(path + ": not a MetaImage header (no ElementDataFile line)");
}

VoxelType metaImageType(const std::string& name, const std::string& path) {
  static const std::map<std::string, VoxelType> types = {
      {"MET_CHAR", {VTK_SIGNED_CHAR, 1}}, {"MET_UCHAR", {VTK_UNSIGNED_CHAR, 1}},
      {"MET_SHORT", {VTK_SHORT, 2}},      {"MET_USHORT", {VTK_UNSIGNED_SHORT, 2}},
      {"MET_INT", {VTK_INT, 4}},          {"MET_UINT", {VTK_UNSIGNED_INT, 4}},
      {"MET_FLOAT", {VTK_FLOAT, 4}},      {"MET_DOUBLE", {VTK_DOUBLE, 8}}};
  const auto it = types.find(name);
  if (it != types.end()) return it->second;
  std::string why = "not a CT voxel type";
  if (name.find("ARRAY") != std::string::npos) why = "vector voxels, not one scalar per voxel";
  if (name.find("LONG") != std::string::npos) why = "64-bit integers are not supported";
  throw std::invalid_argument(path + ": unsupported ElementType " + name + " (" + why + ")");
}

VolumeGeometry metaImageGeometry(const HeaderFields& h, const std::string& path) {
  const double n = numbers(h.get("NDims"), 1, path, "NDims")[0];
  if (n != 2 && n != 3)
    throw std::invalid_argument(
        path + ": NDims = " + h.get("NDims") +
        ": a MetaImage must be one 2D or 3D volume (store 4D as a folder, one file per phase)");
  const std::size_t nd = static_cast<std::size_t>(n);
  const std::vector<int> dims = dimensions(h.get("DimSize"), nd, path, "DimSize");
  VolumeGeometry g;
  g.dimensions = {dims[0], dims[1], nd == 3 ? dims[2] : 1};
  const std::string spacing = h.first({"ElementSpacing", "ElementSize"});
  const std::string origin = h.first({"Offset", "Origin", "Position"});
  const std::string matrix = h.first({"TransformMatrix", "Rotation", "Orientation"});
  const auto s =
      spacing.empty() ? std::vector<double>(nd, 1.0) : numbers(spacing, nd, path, "ElementSpacing");
  const auto o =
      origin.empty() ? std::vector<double>(nd, 0.0) : numbers(origin, nd, path, "Offset");
  for (std::size_t a = 0; a < nd; ++a) {
    g.spacing[a] = s[a];
    g.origin[a] = o[a];
  }
  if (!matrix.empty()) {
    // As ITK writes it: the direction of axis c is the c-th group of NDims numbers.
    const auto m = numbers(matrix, nd * nd, path, "TransformMatrix");
    for (std::size_t c = 0; c < nd; ++c)
      for (std::size_t r = 0; r < nd; ++r) g.direction[r][c] = m[c * nd + r];
  }
  g.validate(path);
  return g;
}

void checkMetaImageData(const HeaderFields& h, const VolumeGeometry& g, const VoxelType& type,
                        const std::string& path) {
  if (lower(h.get("BinaryData", "True")) != "true")
    throw std::invalid_argument(path + ": ASCII MetaImage data is not supported");
  const std::string channels = h.get("ElementNumberOfChannels", "1");
  if (numbers(channels, 1, path, "ElementNumberOfChannels")[0] != 1)
    throw std::invalid_argument(path + ": ElementNumberOfChannels = " + channels +
                                " (RGB or vector voxels, not one CT value per voxel)");
  const std::string dataFile = h.get("ElementDataFile");
  const bool local = lower(dataFile) == "local";
  if (!local && (dataFile == "LIST" || dataFile.find('%') != std::string::npos))
    return;  // slice-per-file layouts: VTK checks each file
  const fs::path dataPath = local ? fs::path(path) : fs::path(path).parent_path() / dataFile;
  if (!local && !fs::is_regular_file(dataPath))
    throw std::invalid_argument(path + ": its data file " + dataPath.string() + " is missing");
  const std::uint64_t size = fileSize(dataPath.string());
  const double skip =
      local ? static_cast<double>(h.bytes)
            : std::max(0.0, numbers(h.get("HeaderSize", "0"), 1, path, "HeaderSize")[0]);
  const std::uint64_t available = size > skip ? size - static_cast<std::uint64_t>(skip) : 0;
  const bool compressed = lower(h.get("CompressedData", "False")) == "true";
  const std::string where = local ? path : dataPath.string();
  const std::uint64_t needed = g.voxelCount() * type.bytes;
  const std::string layout =
      layoutText({g.dimensions[0], g.dimensions[1], g.dimensions[2]}, h.get("ElementType"));
  if (compressed) {
    // MetaIO prints "Uncompress failed" and hands back zeros: inflate once here to know.
    const std::uint64_t offset = static_cast<std::uint64_t>(skip);
    requireBytes(where, inflateStream(where, offset, needed), needed, layout + " (compressed)");
    return;
  }
  requireBytes(where, available, needed, layout);
}

Volume readMetaImage(const std::string& path) {
  const HeaderFields h = readMetaImageHeader(path);
  const VolumeGeometry g = metaImageGeometry(h, path);
  const VoxelType type = metaImageType(h.get("ElementType"), path);
  checkMetaImageData(h, g, type, path);
  vtkNew<vtkMetaImageReader> reader;
  VtkErrorLog log;
  log.watch(reader);
  log.watch(reader->GetExecutive());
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
  setImageGeometry(image, g);  // the header's doubles and direction, which VTK 9.1 drops
  return fromVtkImage(image, path);
}

void writeMetaImage(const Volume& volume, const std::string& path, bool detached) {
  const VolumeGeometry& g = volume.geometry();
  std::ostringstream h;
  h << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = "
    << (littleEndianHost() ? "False" : "True") << "\nCompressedData = False\nTransformMatrix =";
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) h << " " << exact(g.direction[r][c]);
  h << "\nOffset = " << exact(g.origin[0]) << " " << exact(g.origin[1]) << " " << exact(g.origin[2])
    << "\nCenterOfRotation = 0 0 0\nElementSpacing = " << exact(g.spacing[0]) << " "
    << exact(g.spacing[1]) << " " << exact(g.spacing[2]) << "\nDimSize = " << g.dimensions[0] << " "
    << g.dimensions[1] << " " << g.dimensions[2] << "\nElementType = MET_SHORT\n";
  const fs::path rawPath = fs::path(path).replace_extension(".raw");
  h << "ElementDataFile = " << (detached ? rawPath.filename().string() : "LOCAL") << "\n";
  const std::string header = h.str();
  const std::string dataPath = detached ? rawPath.string() : path;
  {
    std::ofstream out(path, std::ios::binary);
    if (!out) throw std::invalid_argument(path + ": cannot open for writing");
    out.write(header.data(), static_cast<std::streamsize>(header.size()));
    if (!out.flush()) throw std::invalid_argument(path + ": write failed");
  }
  std::ofstream out(dataPath, std::ios::binary | (detached ? std::ios::trunc : std::ios::app));
  if (!out) throw std::invalid_argument(dataPath + ": cannot open for writing");
  out.write(reinterpret_cast<const char*>(volume.data()),
            static_cast<std::streamsize>(volume.voxelCount() * sizeof(int16_t)));
  if (!out.flush()) throw std::invalid_argument(dataPath + ": write failed (disk full?)");
}

// ---------------------------------------------------------------------------------------------
// NRRD. VTK 9.1's reader drops "space directions" and takes a 4th axis for components, so this
// small parser reads the header and the raw or gzip-encoded voxels itself.

HeaderFields readNrrdHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open");
  std::string line;
  if (!std::getline(in, line) || line.rfind("NRRD000", 0) != 0)
    throw std::invalid_argument(path + ": not a NRRD file (no NRRD000x magic)");
  HeaderFields h;
  while (std::getline(in, line)) {
    if (in.tellg() > kMaxHeaderBytes)
      throw std::invalid_argument(path + ": NRRD header has no end (no blank line)");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) break;
    if (line[0] == '#') continue;
    const auto kv = line.find(":=");
    const auto colon = line.find(": ");
    if (kv != std::string::npos && (colon == std::string::npos || kv < colon)) {
      h.keyValues[trim(line.substr(0, kv))] = trim(line.substr(kv + 2));
    } else if (colon != std::string::npos) {
      h.fields[lower(trim(line.substr(0, colon)))] = trim(line.substr(colon + 2));
    } else {
      throw std::invalid_argument(path + ": malformed NRRD header line '" +
                                  printable(line.substr(0, 40)) + "'");
    }
  }
  h.bytes = in.tellg() < 0 ? fileSize(path) : static_cast<std::uint64_t>(in.tellg());
  return h;
}

VoxelType nrrdType(const std::string& name, const std::string& path) {
  static const std::map<std::string, VoxelType> types = {
      {"signed char", {VTK_SIGNED_CHAR, 1}},
      {"int8", {VTK_SIGNED_CHAR, 1}},
      {"int8_t", {VTK_SIGNED_CHAR, 1}},
      {"uchar", {VTK_UNSIGNED_CHAR, 1}},
      {"unsigned char", {VTK_UNSIGNED_CHAR, 1}},
      {"uint8", {VTK_UNSIGNED_CHAR, 1}},
      {"uint8_t", {VTK_UNSIGNED_CHAR, 1}},
      {"short", {VTK_SHORT, 2}},
      {"short int", {VTK_SHORT, 2}},
      {"signed short", {VTK_SHORT, 2}},
      {"signed short int", {VTK_SHORT, 2}},
      {"int16", {VTK_SHORT, 2}},
      {"int16_t", {VTK_SHORT, 2}},
      {"ushort", {VTK_UNSIGNED_SHORT, 2}},
      {"unsigned short", {VTK_UNSIGNED_SHORT, 2}},
      {"unsigned short int", {VTK_UNSIGNED_SHORT, 2}},
      {"uint16", {VTK_UNSIGNED_SHORT, 2}},
      {"uint16_t", {VTK_UNSIGNED_SHORT, 2}},
      {"int", {VTK_INT, 4}},
      {"signed int", {VTK_INT, 4}},
      {"int32", {VTK_INT, 4}},
      {"int32_t", {VTK_INT, 4}},
      {"uint", {VTK_UNSIGNED_INT, 4}},
      {"unsigned int", {VTK_UNSIGNED_INT, 4}},
      {"uint32", {VTK_UNSIGNED_INT, 4}},
      {"uint32_t", {VTK_UNSIGNED_INT, 4}},
      {"float", {VTK_FLOAT, 4}},
      {"double", {VTK_DOUBLE, 8}}};
  const auto it = types.find(lower(name));
  if (it != types.end()) return it->second;
  const bool wide = name.find("64") != std::string::npos || name.find("long") != std::string::npos;
  throw std::invalid_argument(path + ": unsupported NRRD type '" + name + "'" +
                              (wide ? " (64-bit integers are not supported)" : ""));
}

// "(a,b,c) (d,e,f) none" -> one entry per axis; "none" is an empty vector.
std::vector<std::vector<double>> nrrdVectors(const std::string& text, const std::string& path,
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
      out.push_back(numbers(inner, 3, path, field));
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

// Sign of each axis of the NRRD "space" relative to LPS; throws for spaces without a 3D meaning.
std::array<double, 3> nrrdSpaceSigns(const std::string& space, const std::string& path) {
  const std::string s = lower(space);
  if (s.empty() || s == "left-posterior-superior" || s == "lps" || s == "scanner-xyz" ||
      s == "3d-right-handed" || s == "3d-left-handed")
    return {1, 1, 1};
  if (s == "right-anterior-superior" || s == "ras") return {-1, -1, 1};
  if (s == "left-anterior-superior" || s == "las") return {1, -1, 1};
  throw std::invalid_argument(path + ": unsupported NRRD space '" + space + "'");
}

VolumeGeometry nrrdGeometry(const HeaderFields& h, const std::vector<int>& sizes,
                            const std::string& path) {
  const std::size_t nd = sizes.size();
  if (h.has("kinds")) {
    std::istringstream in(h.get("kinds"));
    std::string kind;
    for (std::size_t a = 0; in >> kind; ++a) {
      const std::string k = lower(kind);
      const bool spatial = k == "domain" || k == "space" || k == "???" || k == "none";
      const bool phase = k == "list" || k == "time" || k == "domain" || k == "none" || k == "???";
      if ((a < 3 && !spatial) || (a == 3 && !phase))
        throw std::invalid_argument(path + ": axis " + std::to_string(a) + " is of kind '" + kind +
                                    "' (per-voxel components are not CT data)");
    }
  }
  VolumeGeometry g;
  for (int a = 0; a < 3; ++a) g.dimensions[a] = sizes[a];
  const std::array<double, 3> sign = nrrdSpaceSigns(h.get("space"), path);
  if (h.has("space directions")) {
    const auto axes = nrrdVectors(h.get("space directions"), path, "space directions");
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
      for (int r = 0; r < 3; ++r)
        g.direction[r][c] = length > 0 ? sign[r] * axes[c][r] / length : 0;
    }
  } else if (h.has("spacings")) {
    std::istringstream in(h.get("spacings"));
    std::string token;
    for (int a = 0; a < 3 && in >> token; ++a)
      g.spacing[a] = numbers(token, 1, path, "spacings")[0];
  }
  if (h.has("space origin")) {
    const auto origin = nrrdVectors(h.get("space origin"), path, "space origin");
    if (origin.size() != 1 || origin[0].empty())
      throw std::invalid_argument(path + ": space origin must be one (x,y,z) vector");
    for (int r = 0; r < 3; ++r) g.origin[r] = sign[r] * origin[0][r];
  }
  g.validate(path);
  return g;
}

CardiacTiming nrrdTiming(const HeaderFields& h, std::size_t phases, const std::string& path) {
  CardiacTiming t;
  const auto percent = h.keyValues.find("cardio4d_rr_percent");
  if (percent != h.keyValues.end()) {
    t.rrPercent = numbers(percent->second, phases, path, "cardio4d_rr_percent");
  }
  const auto interval = h.keyValues.find("cardio4d_rr_interval_ms");
  if (interval != h.keyValues.end())
    t.rrIntervalMs = numbers(interval->second, 1, path, "cardio4d_rr_interval_ms")[0];
  return t;
}

void swapBytes(std::vector<char>& data, std::size_t width) {
  for (std::size_t i = 0; i + width <= data.size(); i += width)
    std::reverse(data.begin() + i, data.begin() + i + width);
}

std::vector<char> readNrrdData(const HeaderFields& h, std::uint64_t needed,
                               const std::string& layout, const std::string& path) {
  std::string dataPath = path;
  std::uint64_t offset = h.bytes;
  const std::string detached = h.has("data file") ? h.get("data file") : h.get("datafile");
  if (!detached.empty()) {
    if (detached.find(' ') != std::string::npos || detached.rfind("LIST", 0) == 0)
      throw std::invalid_argument(path + ": multi-file NRRD data is not supported");
    const fs::path p = fs::path(detached).is_absolute() ? fs::path(detached)
                                                        : fs::path(path).parent_path() / detached;
    dataPath = p.string();
    if (!fs::is_regular_file(p))
      throw std::invalid_argument(path + ": its data file " + dataPath + " is missing");
    offset = 0;
  }
  if (numbers(h.get("line skip", "0"), 1, path, "line skip")[0] != 0)
    throw std::invalid_argument(path + ": 'line skip' is not supported");
  const double byteSkip = numbers(h.get("byte skip", "0"), 1, path, "byte skip")[0];
  const std::string encoding = lower(h.get("encoding"));
  const std::uint64_t size = fileSize(dataPath);
  std::vector<char> data;
  if (encoding == "raw") {
    offset = byteSkip < 0 ? (size >= needed ? size - needed : 0)
                          : offset + static_cast<std::uint64_t>(byteSkip);
    requireBytes(dataPath, size > offset ? size - offset : 0, needed, layout);
    data.resize(needed);
    std::ifstream in(dataPath, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(offset));
    in.read(data.data(), static_cast<std::streamsize>(needed));
    if (static_cast<std::uint64_t>(in.gcount()) != needed)
      throw std::invalid_argument(dataPath + ": read failed");
  } else if (encoding == "gzip" || encoding == "gz") {
    requireBytes(dataPath, inflateStream(dataPath, offset, needed, &data), needed, layout);
  } else {
    throw std::invalid_argument(path + ": NRRD encoding '" + h.get("encoding") +
                                "' is not supported (use raw or gzip)");
  }
  return data;
}

VolumeStack readNrrd(const std::string& path) {
  const HeaderFields h = readNrrdHeader(path);
  for (const char* field : {"type", "dimension", "sizes", "encoding"})
    if (!h.has(field)) throw std::invalid_argument(path + ": NRRD header lacks '" + field + "'");
  const double nd = numbers(h.get("dimension"), 1, path, "dimension")[0];
  if (nd != 3 && nd != 4)
    throw std::invalid_argument(path + ": NRRD dimension " + h.get("dimension") +
                                ": expected 3 (a volume) or 4 (volumes over the cardiac cycle)");
  const std::vector<int> sizes =
      dimensions(h.get("sizes"), static_cast<std::size_t>(nd), path, "sizes");
  const VoxelType type = nrrdType(h.get("type"), path);
  const VolumeGeometry g = nrrdGeometry(h, sizes, path);
  const std::size_t phases = nd == 4 ? static_cast<std::size_t>(sizes[3]) : 1;
  std::vector<char> data =
      readNrrdData(h, g.voxelCount() * phases * type.bytes, layoutText(sizes, h.get("type")), path);
  const std::string endian = lower(h.get("endian", littleEndianHost() ? "little" : "big"));
  if (type.bytes > 1 && (endian == "little") != littleEndianHost()) swapBytes(data, type.bytes);

  VolumeStack stack;
  stack.timing = nrrdTiming(h, phases, path);
  const std::size_t volumeBytes = g.voxelCount() * type.bytes;
  for (std::size_t k = 0; k < phases; ++k) {
    auto image = vtkSmartPointer<vtkImageData>::New();
    setImageGeometry(image, g);
    auto scalars = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(type.vtkType));
    scalars->SetVoidArray(data.data() + k * volumeBytes, static_cast<vtkIdType>(g.voxelCount()), 1);
    image->GetPointData()->SetScalars(scalars);
    stack.volumes.push_back(
        fromVtkImage(image, phases > 1 ? path + " (phase " + std::to_string(k) + ")" : path));
  }
  return stack;
}

void writeNrrd(const std::vector<const Volume*>& volumes, const CardiacTiming& timing,
               const std::string& path) {
  NrrdWriter::KeyValues keyValues;
  if (volumes.size() > 1 && !timing.rrPercent.empty()) {
    std::string list;
    for (double p : timing.rrPercent) list += (list.empty() ? "" : " ") + exact(p);
    keyValues.emplace_back("cardio4d_rr_percent", list);
  }
  if (volumes.size() > 1 && timing.rrIntervalMs)
    keyValues.emplace_back("cardio4d_rr_interval_ms", exact(*timing.rrIntervalMs));
  NrrdWriter::write(volumes, keyValues, path);
}

// ---------------------------------------------------------------------------------------------
// NIfTI-1 through VTK. VTK hands back the voxels in an order whose (I,J,K) is right-handed
// (reversing the slices when the file's qfac is -1) and a qform/sform matrix from VTK data
// coordinates to RAS. We undo the slice reversal, so a Volume always holds the file's voxel
// order, and convert the matrix to LPS direction and origin.

VoxelType niftiType(int code, const std::string& path) {
  switch (code) {
    case 2:
      return {VTK_UNSIGNED_CHAR, 1};
    case 4:
      return {VTK_SHORT, 2};
    case 8:
      return {VTK_INT, 4};
    case 16:
      return {VTK_FLOAT, 4};
    case 64:
      return {VTK_DOUBLE, 8};
    case 256:
      return {VTK_SIGNED_CHAR, 1};
    case 512:
      return {VTK_UNSIGNED_SHORT, 2};
    case 768:
      return {VTK_UNSIGNED_INT, 4};
  }
  std::string what = "datatype " + std::to_string(code);
  if (code == 32 || code == 1792 || code == 2048) what += " (complex)";
  if (code == 128 || code == 2304) what += " (RGB)";
  if (code == 1024 || code == 1280) what += " (64-bit integer)";
  throw std::invalid_argument(path + ": unsupported NIfTI " + what);
}

std::size_t niftiPhases(vtkNIFTIImageHeader* header, const std::string& path) {
  const vtkTypeInt64 nd = header->GetDim(0);
  if (nd < 2 || nd > 7)
    throw std::invalid_argument(path + ": impossible NIfTI dimension count " + std::to_string(nd));
  for (int a = 1; a <= nd; ++a)
    if (header->GetDim(a) < 1 || (a <= 3 && header->GetDim(a) > 65536))
      throw std::invalid_argument(path + ": impossible NIfTI dimensions (dim[" + std::to_string(a) +
                                  "] = " + std::to_string(header->GetDim(a)) + ")");
  for (int a = 5; a <= nd; ++a)
    if (header->GetDim(a) != 1)
      throw std::invalid_argument(path + ": NIfTI dim[" + std::to_string(a) +
                                  "] > 1 (vector voxels are not CT data)");
  return nd >= 4 ? static_cast<std::size_t>(header->GetDim(4)) : 1;
}

void checkNiftiSize(vtkNIFTIImageHeader* header, std::size_t phases, const VoxelType& type,
                    const std::string& path) {
  std::uint64_t voxels = phases;
  std::vector<int> sizes;
  for (int a = 1; a <= 3; ++a) {
    voxels *= static_cast<std::uint64_t>(header->GetDim(a) > 0 ? header->GetDim(a) : 1);
    sizes.push_back(static_cast<int>(header->GetDim(a)));
  }
  if (phases > 1) sizes.push_back(static_cast<int>(phases));
  const std::uint64_t offset =
      static_cast<std::uint64_t>(std::max<vtkTypeInt64>(0, header->GetVoxOffset()));
  const std::uint64_t needed = voxels * type.bytes;
  const std::string layout = layoutText(sizes, "datatype " + std::to_string(header->GetDataType()));
  const bool gz = endsWith(lower(path), ".gz");
  const std::uint64_t size = gz ? inflateStream(path, 0, offset + needed) : fileSize(path);
  requireBytes(path, size > offset ? size - offset : 0, needed, layout);
}

// The sform when it is a rotation (pixdim factored out), else the qform, else none.
vtkMatrix4x4* niftiOrientation(vtkNIFTIImageReader* reader) {
  if (vtkMatrix4x4* s = reader->GetSFormMatrix()) {
    Mat3 m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[r][c] = s->GetElement(r, c);
    if (orthonormal(m)) return s;
  }
  return reader->GetQFormMatrix();
}

VolumeGeometry niftiGeometry(vtkNIFTIImageReader* reader, vtkImageData* image) {
  VolumeGeometry g;
  int dims[3];
  double spacing[3], origin[3];
  image->GetDimensions(dims);
  image->GetSpacing(spacing);
  image->GetOrigin(origin);
  for (int a = 0; a < 3; ++a) {
    g.dimensions[a] = dims[a];
    g.spacing[a] = std::abs(spacing[a]);
    g.origin[a] = origin[a];
  }
  if (vtkMatrix4x4* m = niftiOrientation(reader)) {
    // world_RAS = M (origin_vtk + spacing * ijk) + t; LPS flips x and y.
    for (int r = 0; r < 3; ++r) {
      double o = m->GetElement(r, 3);
      for (int c = 0; c < 3; ++c) {
        o += m->GetElement(r, c) * origin[c];
        g.direction[r][c] = kRasToLps[r] * m->GetElement(r, c);
      }
      g.origin[r] = kRasToLps[r] * o;
    }
  }
  if (reader->GetQFac() < 0) {
    // VTK slice K is file slice n-1-K: move the origin to file slice 0 and flip the k axis.
    for (int r = 0; r < 3; ++r) {
      g.origin[r] += g.direction[r][2] * g.spacing[2] * (g.dimensions[2] - 1);
      g.direction[r][2] = -g.direction[r][2];
    }
  }
  return g;
}

void reverseSlices(Volume& volume) {
  const auto& d = volume.dimensions();
  const std::size_t slice = static_cast<std::size_t>(d[0]) * d[1];
  int16_t* v = volume.data();
  for (int lo = 0, hi = d[2] - 1; lo < hi; ++lo, --hi)
    std::swap_ranges(v + lo * slice, v + (lo + 1) * slice, v + hi * slice);
}

// Our R-R timing in the 80-character description: "cardio4d rr_interval_ms=X [rr_percent=a,b]".
CardiacTiming niftiTiming(vtkNIFTIImageHeader* header, std::size_t phases,
                          const std::string& path) {
  CardiacTiming t;
  std::istringstream in(header->GetDescrip() ? header->GetDescrip() : "");
  std::string word;
  if (!(in >> word) || word != "cardio4d") return t;
  while (in >> word) {
    const auto eq = word.find('=');
    const std::string key = word.substr(0, eq),
                      value = eq == std::string::npos ? "" : word.substr(eq + 1);
    if (key == "rr_interval_ms") t.rrIntervalMs = numbers(value, 1, path, "rr_interval_ms")[0];
    if (key == "rr_percent") {
      std::string list = value;
      std::replace(list.begin(), list.end(), ',', ' ');
      t.rrPercent = numbers(list, phases, path, "rr_percent");
    }
  }
  return t;
}

VolumeStack readNifti(const std::string& path) {
  vtkNew<vtkNIFTIImageReader> reader;
  VtkErrorLog log;
  log.watch(reader);
  log.watch(reader->GetExecutive());
  reader->SetFileName(path.c_str());
  reader->TimeAsVectorOn();
  reader->UpdateInformation();
  log.throwIfAny(path);
  vtkNIFTIImageHeader* header = reader->GetNIFTIHeader();
  const std::size_t phases = niftiPhases(header, path);
  const VoxelType type = niftiType(header->GetDataType(), path);
  checkNiftiSize(header, phases, type, path);
  reader->Update();
  log.throwIfAny(path);
  vtkImageData* image = reader->GetOutput();
  const int components = image->GetNumberOfScalarComponents();
  if (static_cast<std::size_t>(components) != phases)
    throw std::invalid_argument(path + ": VTK read " + std::to_string(components) +
                                " values per voxel for " + std::to_string(phases) + " phases");
  const VolumeGeometry g = niftiGeometry(reader, image);
  setImageGeometry(image, g);
  VoxelRescale rescale;
  if (std::isfinite(header->GetSclSlope()) && header->GetSclSlope() != 0)
    rescale = {header->GetSclSlope(), header->GetSclInter()};

  VolumeStack stack;
  stack.timing = niftiTiming(header, phases, path);
  for (std::size_t k = 0; k < phases; ++k) {
    const std::string source = phases > 1 ? path + " (phase " + std::to_string(k) + ")" : path;
    stack.volumes.push_back(fromVtkImageComponent(image, static_cast<int>(k), source, rescale));
    if (reader->GetQFac() < 0) reverseSlices(stack.volumes.back());
  }
  return stack;
}

std::string niftiDescription(std::size_t phases, const CardiacTiming& timing,
                             const std::string& path) {
  if (phases < 2) return "cardio4d";
  std::string d = "cardio4d";
  if (timing.rrIntervalMs) d += " rr_interval_ms=" + shortest(*timing.rrIntervalMs);
  if (!timing.rrPercent.empty() && !equallySpaced(timing.rrPercent)) {
    std::string list;
    for (double p : timing.rrPercent) list += (list.empty() ? "" : ",") + shortest(p);
    d += " rr_percent=" + list;
  }
  if (d.size() > 79)
    throw std::invalid_argument(path + ": NIfTI's 80-character description cannot hold " +
                                std::to_string(phases) +
                                " unequally spaced R-R positions; save as .nrrd or a folder");
  return d;
}

void writeNifti(const std::vector<const Volume*>& volumes, const CardiacTiming& timing,
                const std::string& path) {
  const VolumeGeometry& g = volumes.front()->geometry();
  const std::size_t n = volumes.size(), voxels = g.voxelCount();
  // VTK data coordinates are spacing * ijk (origin 0, no direction); the matrices carry the rest.
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(g.dimensions[0], g.dimensions[1], g.dimensions[2]);
  image->SetSpacing(g.spacing.data());
  auto scalars = vtkSmartPointer<vtkShortArray>::New();
  scalars->SetNumberOfComponents(static_cast<int>(n));
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(voxels));
  short* out = scalars->GetPointer(0);
  for (std::size_t k = 0; k < n; ++k) {
    const int16_t* in = volumes[k]->data();
    for (std::size_t v = 0; v < voxels; ++v) out[v * n + k] = in[v];
  }
  image->GetPointData()->SetScalars(scalars);

  vtkNew<vtkMatrix4x4> toRas;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) toRas->SetElement(r, c, kRasToLps[r] * g.direction[r][c]);
    toRas->SetElement(r, 3, kRasToLps[r] * g.origin[r]);
  }
  vtkNew<vtkNIFTIImageWriter> writer;
  VtkErrorLog log;
  log.watch(writer);
  log.watch(writer->GetExecutive());
  // The sform keeps any orthonormal direction; the qform (a quaternion) only a proper rotation,
  // so a mirrored direction is written as sform only (VTK then sets qfac = -1 itself).
  writer->SetSFormMatrix(toRas);
  if (determinant(g.direction) > 0) writer->SetQFormMatrix(toRas);
  if (n > 1) {
    writer->SetTimeDimension(static_cast<int>(n));
    writer->SetTimeSpacing(timing.rrIntervalMs ? *timing.rrIntervalMs / n : 1.0);
  }
  writer->SetDescription(niftiDescription(n, timing, path).c_str());
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  log.throwIfAny(path);
  if (writer->GetErrorCode() != 0 || !fs::is_regular_file(path))
    throw std::invalid_argument(path + ": cannot write NIfTI file");
}

}  // namespace

VolumeFormat VolumeFile::formatOf(const std::string& path) {
  const std::string p = lower(path);
  if (endsWith(p, ".mha")) return VolumeFormat::MetaImage;
  if (endsWith(p, ".mhd")) return VolumeFormat::MetaImageDetached;
  if (endsWith(p, ".nrrd")) return VolumeFormat::Nrrd;
  if (endsWith(p, ".nii")) return VolumeFormat::Nifti;
  if (endsWith(p, ".nii.gz")) return VolumeFormat::NiftiGz;
  throw std::invalid_argument(
      path + ": unknown volume format (expected .mha, .mhd, .nrrd, .nii, .nii.gz)");
}

bool VolumeFile::hasVolumeExtension(const std::string& path) {
  try {
    formatOf(path);
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

std::string VolumeFile::extension(VolumeFormat format) {
  switch (format) {
    case VolumeFormat::MetaImage:
      return "mha";
    case VolumeFormat::MetaImageDetached:
      return "mhd";
    case VolumeFormat::Nrrd:
      return "nrrd";
    case VolumeFormat::Nifti:
      return "nii";
    case VolumeFormat::NiftiGz:
      return "nii.gz";
  }
  return "";
}

VolumeFormat VolumeFile::parseFormat(const std::string& extension) {
  std::string e = lower(extension);
  if (!e.empty() && e[0] == '.') e.erase(0, 1);
  for (VolumeFormat f : {VolumeFormat::MetaImage, VolumeFormat::MetaImageDetached,
                         VolumeFormat::Nrrd, VolumeFormat::Nifti, VolumeFormat::NiftiGz})
    if (VolumeFile::extension(f) == e) return f;
  throw std::invalid_argument("unknown volume format '" + extension +
                              "' (expected mha, mhd, nrrd, nii or nii.gz)");
}

VolumeStack VolumeFile::read(const std::string& path) {
  const VolumeFormat format = formatOf(path);
  requireFile(path);
  VolumeStack stack;
  switch (format) {
    case VolumeFormat::MetaImage:
    case VolumeFormat::MetaImageDetached:
      stack.volumes.push_back(readMetaImage(path));
      break;
    case VolumeFormat::Nrrd:
      stack = readNrrd(path);
      break;
    case VolumeFormat::Nifti:
    case VolumeFormat::NiftiGz:
      stack = readNifti(path);
      break;
  }
  return stack;
}

Volume VolumeFile::readVolume(const std::string& path) {
  VolumeStack stack = read(path);
  if (stack.volumes.size() != 1)
    throw std::invalid_argument(path + ": holds " + std::to_string(stack.volumes.size()) +
                                " phases, expected one 3D volume");
  return std::move(stack.volumes.front());
}

void VolumeFile::write(const std::vector<const Volume*>& volumes, const CardiacTiming& timing,
                       const std::string& path) {
  const VolumeFormat format = formatOf(path);
  if (volumes.empty()) throw std::invalid_argument(path + ": no volume to write");
  for (std::size_t k = 1; k < volumes.size(); ++k)
    if (!volumes[k]->geometry().sameAs(volumes.front()->geometry()))
      throw std::invalid_argument(path + ": phase " + std::to_string(k) +
                                  " has another geometry than phase 0");
  if (!timing.rrPercent.empty() && timing.rrPercent.size() != volumes.size())
    throw std::invalid_argument(path + ": " + std::to_string(timing.rrPercent.size()) +
                                " R-R positions for " + std::to_string(volumes.size()) +
                                " volumes");
  if (volumes.size() > 1 && !holdsSeries(format))
    throw std::invalid_argument(path + ": a MetaImage holds one 3D volume; write " +
                                std::to_string(volumes.size()) +
                                " phases as a folder or a .nrrd / .nii file");
  switch (format) {
    case VolumeFormat::MetaImage:
    case VolumeFormat::MetaImageDetached:
      writeMetaImage(*volumes.front(), path, format == VolumeFormat::MetaImageDetached);
      break;
    case VolumeFormat::Nrrd:
      writeNrrd(volumes, timing, path);
      break;
    case VolumeFormat::Nifti:
    case VolumeFormat::NiftiGz:
      writeNifti(volumes, timing, path);
      break;
  }
}

void VolumeFile::write(const Volume& volume, const std::string& path) {
  write(std::vector<const Volume*>{&volume}, CardiacTiming{}, path);
}

}  // namespace cardio
