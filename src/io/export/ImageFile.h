#pragma once
// Rendered frames on disk. OpenEXR (.exr) keeps the linear float RGBA (+ Z when the image has
// depth) exactly, 32-bit FLOAT channels, so error measurement sees no rounding; PNG (.png) is an
// 8-bit RGB picture for people (values clamped to [0, 1], no gamma: what VTK puts on screen).
// The format follows the extension; errors name the file (std::invalid_argument for a bad
// extension or content, std::runtime_error for I/O failures).
#include <string>

#include "core/raycast/RgbaImage.h"

namespace cardio {

void writeImage(const RgbaImage& image, const std::string& path);
// .exr (any channel type; missing A reads as 1) or .png (8 or 16 bit, grey or colour).
RgbaImage readImage(const std::string& path);

}  // namespace cardio
