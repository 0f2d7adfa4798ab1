#include "io/volume/RawFile.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace cardio {

namespace fs = std::filesystem;

void RawFile::requireFile(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw std::invalid_argument(path + ": no such file");
  if (!fs::is_regular_file(path, ec)) throw std::invalid_argument(path + ": not a regular file");
}

std::uint64_t RawFile::size(const std::string& path) { return fs::file_size(path); }

void RawFile::requireBytes(const std::string& path, std::uint64_t available, std::uint64_t needed,
                           const std::string& layout) {
  if (available < needed)
    throw std::invalid_argument(path + ": truncated voxel data: the header describes " + layout +
                                " = " + std::to_string(needed) + " bytes, the file holds " +
                                std::to_string(available));
}

std::string RawFile::dataFile(const std::string& headerPath, const std::string& name) {
  // An absolute `name` replaces the folder (std::filesystem's operator/).
  const fs::path p = fs::path(headerPath).parent_path() / name;
  if (!fs::is_regular_file(p))
    throw std::invalid_argument(headerPath + ": its data file " + p.string() + " is missing");
  return p.string();
}

void RawFile::write(const std::string& path, const std::string& header,
                    const std::vector<const Volume*>& volumes) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::invalid_argument(path + ": cannot open for writing");
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  for (const Volume* v : volumes)
    out.write(reinterpret_cast<const char*>(v->data()),
              static_cast<std::streamsize>(v->voxelCount() * sizeof(int16_t)));
  if (!out.flush()) throw std::invalid_argument(path + ": write failed (disk full?)");
}

}  // namespace cardio
