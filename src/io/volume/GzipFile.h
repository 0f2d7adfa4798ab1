#pragma once
// Gzip (or zlib) streams inside volume files: .nii.gz, NRRD "encoding: gzip", MetaImage
// "CompressedData = True". Inflated here, with corrupt and cut-short streams reported, because
// VTK's NIfTI reader and MetaIO hand back zeros for them instead.
#include <cstdint>
#include <string>
#include <vector>

namespace cardio {

class GzipFile {
 public:
  // Inflates the stream stored in `path` from byte `offset`, up to `limit` bytes, appending them
  // to `out` when given (grown as data arrives, so a header that lies about the size cannot make
  // us allocate it). Returns the bytes inflated (fewer than `limit` when the stream is complete
  // but short); throws std::invalid_argument naming the file when it is corrupt or cut off.
  static std::uint64_t inflate(const std::string& path, std::uint64_t offset, std::uint64_t limit,
                               std::vector<char>* out = nullptr);
};

}  // namespace cardio
