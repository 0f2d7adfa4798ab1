#include "io/volume/SliceMetaImageFile.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/volume/HeaderText.h"
#include "io/volume/VoxelType.h"

namespace cardio {

void SliceMetaImageFile::write(const SliceImage& image, const ReslicePlane& plane,
                               double thicknessMm, const std::string& path) {
  if (image.width() != plane.width() || image.height() != plane.height())
    throw std::invalid_argument(path + ": the image is not the size of its plane");
  const Vec3 origin = plane.pixelCentre(0, 0);
  const Vec3 axes[3] = {plane.right(), plane.up(), plane.normal()};
  std::ostringstream h;
  h << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = "
    << (VoxelType::littleEndianHost() ? "False" : "True")
    << "\nCompressedData = False\nTransformMatrix =";
  for (const Vec3& axis : axes)
    for (double c : axis) h << " " << HeaderText::exact(c);
  h << "\nOffset = " << HeaderText::exact(origin[0]) << " " << HeaderText::exact(origin[1]) << " "
    << HeaderText::exact(origin[2])
    << "\nCenterOfRotation = 0 0 0\nElementSpacing = " << HeaderText::exact(plane.spacingX()) << " "
    << HeaderText::exact(plane.spacingY()) << " "
    << HeaderText::exact(thicknessMm > 0 ? thicknessMm : plane.spacingX())
    << "\nDimSize = " << image.width() << " " << image.height()
    << " 1\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n";
  std::ofstream out(path, std::ios::binary);
  const std::string header = h.str();
  out.write(header.data(), std::streamsize(header.size()));
  out.write(reinterpret_cast<const char*>(image.data()),
            std::streamsize(image.pixelCount() * sizeof(float)));
  if (!out) throw std::runtime_error(path + ": cannot write the slice");
}

}  // namespace cardio
