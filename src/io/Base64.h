#pragma once
// RFC 4648 base64 (with '=' padding), for images embedded in HTML as data: URIs.
#include <string>

namespace cardio {

std::string base64Encode(const std::string& bytes);

}  // namespace cardio
