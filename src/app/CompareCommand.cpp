// `cardio4d compare A.exr B.exr`: RMSE, max and PSNR (0..255 scale) over the volume footprint.
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "ArgParser.h"
#include "Command.h"
#include "core/ImageError.h"
#include "io/export/ImageFile.h"

namespace cardio {

namespace {

int runCompare(const std::vector<std::string>& args) {
  const ArgParser p(args, {}, {"json"});
  if (p.helpRequested()) {
    std::cout << "usage: cardio4d compare A.exr B.exr [--json]\n"
                 "  error of B against A over the pixels where either has alpha > 1e-4\n";
    return 0;
  }
  if (p.positionals().size() != 2) throw UsageError("compare needs two images: A.exr B.exr");
  const std::string& pathA = p.positionals()[0];
  const std::string& pathB = p.positionals()[1];
  const RgbaImage a = readImage(pathA), b = readImage(pathB);
  if (!a.sameSize(b))
    throw std::invalid_argument("cannot compare " + pathA + " (" + std::to_string(a.width()) + "x" +
                                std::to_string(a.height()) + ") with " + pathB + " (" +
                                std::to_string(b.width()) + "x" + std::to_string(b.height()) +
                                "): sizes differ");
  const ImageError e = ImageError::footprint(a, b);
  if (p.has("json")) {
    // JSON has no infinity: identical images report psnr null.
    nlohmann::json j = {{"rmse", e.rmse}, {"max_err", e.maxAbs}, {"pixels", e.pixels}};
    j["psnr"] = std::isfinite(e.psnr) ? nlohmann::json(e.psnr) : nlohmann::json(nullptr);
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "rmse " << e.rmse << "  max " << e.maxAbs << "  psnr " << e.psnr << " dB  over "
              << e.pixels << " pixels\n";
  }
  return 0;
}

}  // namespace

CARDIO4D_COMMAND("compare", "error between two renderings (RMSE, max, PSNR)", runCompare);

}  // namespace cardio
