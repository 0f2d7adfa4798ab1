#include "io/volume/GzipFile.h"

#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace cardio {

std::uint64_t GzipFile::inflate(const std::string& path, std::uint64_t offset, std::uint64_t limit,
                                std::vector<char>* out) {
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
    status = ::inflate(&z, Z_NO_FLUSH);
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

}  // namespace cardio
