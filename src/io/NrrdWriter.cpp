#include "io/NrrdWriter.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace cardio {

namespace {

std::string exact(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::string vector3(const Vec3& v) {
  return "(" + exact(v[0]) + "," + exact(v[1]) + "," + exact(v[2]) + ")";
}

bool littleEndianHost() {
  const std::uint16_t probe = 1;
  return *reinterpret_cast<const unsigned char*>(&probe) == 1;
}

}  // namespace

std::string NrrdWriter::header(const std::vector<const Volume*>& volumes,
                               const KeyValues& keyValues) {
  if (volumes.empty()) throw std::invalid_argument("NRRD: no volume to write");
  const VolumeGeometry& g = volumes.front()->geometry();
  const bool series = volumes.size() > 1;
  std::ostringstream h;
  h << "NRRD0004\n# written by cardio4d\ntype: short\ndimension: " << (series ? 4 : 3) << "\n";
  h << "space: left-posterior-superior\nsizes: " << g.dimensions[0] << " " << g.dimensions[1] << " "
    << g.dimensions[2];
  if (series) h << " " << volumes.size();
  h << "\nspace directions:";
  for (int c = 0; c < 3; ++c) {
    Vec3 axis;
    for (int r = 0; r < 3; ++r) axis[r] = g.direction[r][c] * g.spacing[c];
    h << " " << vector3(axis);
  }
  h << (series ? " none\nkinds: domain domain domain list\n" : "\nkinds: domain domain domain\n");
  h << "endian: " << (littleEndianHost() ? "little" : "big") << "\nencoding: raw\n";
  h << "space origin: " << vector3(g.origin) << "\n";
  for (const auto& [key, value] : keyValues) h << key << ":=" << value << "\n";
  h << "\n";
  return h.str();
}

void NrrdWriter::write(const std::vector<const Volume*>& volumes, const KeyValues& keyValues,
                       const std::string& path) {
  const std::string text = header(volumes, keyValues);
  for (const Volume* v : volumes)
    if (!v->geometry().sameAs(volumes.front()->geometry()))
      throw std::invalid_argument(path + ": volumes of a 4D NRRD must share one geometry");
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::invalid_argument(path + ": cannot open for writing");
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  for (const Volume* v : volumes)
    out.write(reinterpret_cast<const char*>(v->data()),
              static_cast<std::streamsize>(v->voxelCount() * sizeof(int16_t)));
  if (!out.flush()) throw std::invalid_argument(path + ": write failed (disk full?)");
}

}  // namespace cardio
