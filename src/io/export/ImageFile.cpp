#include "io/export/ImageFile.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>

namespace cardio {

namespace {

enum class Kind { Exr, Png };

Kind kindOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".exr") return Kind::Exr;
  if (ext == ".png") return Kind::Png;
  throw std::invalid_argument(path + ": unknown image format '" + ext + "' (use .exr or .png)");
}

// EXR rows run top-down, ours bottom-up.
std::size_t exrRow(const RgbaImage& image, int y) { return image.height() - 1 - y; }

void writeExr(const RgbaImage& image, const std::string& path) {
  const int W = image.width(), H = image.height();
  std::vector<float> rgba(4 * image.pixelCount()), z;
  for (int y = 0; y < H; ++y)
    std::copy(image.pixel(0, y), image.pixel(0, y) + 4 * W, &rgba[4 * exrRow(image, y) * W]);
  Imf::Header header(W, H);
  const char* names[4] = {"R", "G", "B", "A"};
  for (const char* n : names) header.channels().insert(n, Imf::Channel(Imf::FLOAT));
  Imf::FrameBuffer frame;
  for (int c = 0; c < 4; ++c)
    frame.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(&rgba[c]),
                                      4 * sizeof(float), 4 * sizeof(float) * W));
  if (image.hasDepth()) {
    z.resize(image.pixelCount());
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) z[exrRow(image, y) * W + x] = image.depth(x, y);
    header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
    frame.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(z.data()), sizeof(float),
                                 sizeof(float) * W));
  }
  Imf::OutputFile file(path.c_str(), header);
  file.setFrameBuffer(frame);
  file.writePixels(H);
}

RgbaImage readExr(const std::string& path) {
  Imf::InputFile file(path.c_str());
  const auto& window = file.header().dataWindow();
  const int W = window.max.x - window.min.x + 1, H = window.max.y - window.min.y + 1;
  const auto& channels = file.header().channels();
  for (const char* n : {"R", "G", "B"})
    if (!channels.findChannel(n))
      throw std::invalid_argument(path + ": EXR has no " + std::string(n) + " channel");
  const bool depth = channels.findChannel("Z") != nullptr;
  std::vector<float> rgba(4 * static_cast<std::size_t>(W) * H), z(depth ? std::size_t(W) * H : 0);
  Imf::FrameBuffer frame;
  // Slices are addressed by data-window coordinates, so the base is shifted by its origin.
  const std::ptrdiff_t origin = static_cast<std::ptrdiff_t>(window.min.y) * W + window.min.x;
  const char* names[4] = {"R", "G", "B", "A"};
  for (int c = 0; c < 4; ++c)
    frame.insert(names[c],
                 Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(rgba.data() - 4 * origin + c),
                            4 * sizeof(float), 4 * sizeof(float) * W, 1, 1, c == 3 ? 1.0 : 0.0));
  if (depth)
    frame.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(z.data() - origin),
                                 sizeof(float), sizeof(float) * W));
  file.setFrameBuffer(frame);
  file.readPixels(window.min.y, window.max.y);
  RgbaImage image(W, H, depth);
  for (int y = 0; y < H; ++y) {
    const std::size_t row = H - 1 - y;
    std::copy(&rgba[4 * row * W], &rgba[4 * row * W] + 4 * W, image.pixel(0, y));
    if (depth)
      for (int x = 0; x < W; ++x) image.depth(x, y) = z[row * W + x];
  }
  return image;
}

void writePng(const RgbaImage& image, const std::string& path) {
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width(), image.height(), 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(data->GetScalarPointer());
  // vtkImageData rows are bottom-up like ours; the writer flips them for PNG.
  for (std::size_t p = 0; p < image.pixelCount(); ++p)
    for (int c = 0; c < 3; ++c) {
      const float v = image.rgba()[4 * p + c];
      out[3 * p + c] = static_cast<unsigned char>(
          std::lround(255.0f * std::clamp(std::isfinite(v) ? v : 0.0f, 0.0f, 1.0f)));
    }
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(data);
  writer->Write();
  if (writer->GetErrorCode() != 0) throw std::runtime_error(path + ": cannot write PNG");
}

RgbaImage readPng(const std::string& path) {
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str()))
    throw std::invalid_argument(path + ": not a readable PNG file");
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  const int comps = data->GetNumberOfScalarComponents();
  if (dims[0] < 1 || dims[1] < 1 || comps < 1 || comps > 4)
    throw std::invalid_argument(path + ": PNG has no usable pixels");
  const double peak = data->GetScalarType() == VTK_UNSIGNED_SHORT ? 65535.0 : 255.0;
  RgbaImage image(dims[0], dims[1]);
  for (int y = 0; y < dims[1]; ++y)
    for (int x = 0; x < dims[0]; ++x) {
      float* px = image.pixel(x, y);
      auto comp = [&](int c) { return float(data->GetScalarComponentAsDouble(x, y, 0, c) / peak); };
      const bool colour = comps >= 3;
      for (int c = 0; c < 3; ++c) px[c] = comp(colour ? c : 0);
      px[3] = comps == 4 || comps == 2 ? comp(comps - 1) : 1.0f;
    }
  return image;
}

}  // namespace

void writeImage(const RgbaImage& image, const std::string& path) {
  const Kind kind = kindOf(path);
  if (image.empty()) throw std::invalid_argument(path + ": refusing to write an empty image");
  try {
    if (kind == Kind::Exr)
      writeExr(image, path);
    else
      writePng(image, path);
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception& e) {
    const std::string what = e.what();
    throw std::runtime_error(what.find(path) != std::string::npos ? what : path + ": " + what);
  }
}

RgbaImage readImage(const std::string& path) {
  const Kind kind = kindOf(path);
  if (!std::filesystem::exists(path)) throw std::invalid_argument(path + ": no such file");
  try {
    return kind == Kind::Exr ? readExr(path) : readPng(path);
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception& e) {
    throw std::invalid_argument(path + ": cannot read image: " + e.what());
  }
}

}  // namespace cardio
