#include "ecg/UsbOptions.h"

#include <cctype>
#include <cstdio>
#include <stdexcept>

#include "core/KeyValueList.h"

namespace cardio {
namespace {

bool parseHexId(const std::string& text, std::uint16_t& id) {
  if (text.empty() || text.size() > 4) return false;
  for (const char c : text)
    if (!std::isxdigit(static_cast<unsigned char>(c))) return false;
  id = static_cast<std::uint16_t>(std::stoul(text, nullptr, 16));
  return true;
}

}  // namespace

std::string UsbOptions::id() const {
  char text[10];
  std::snprintf(text, sizeof text, "%04x:%04x", vendorId, productId);
  return text;
}

UsbOptions UsbOptions::parse(const std::string& args, const std::string& what) {
  const auto comma = args.find(',');
  const std::string ids = args.substr(0, comma);
  const auto colon = ids.find(':');
  UsbOptions o;
  if (colon == std::string::npos || !parseHexId(ids.substr(0, colon), o.vendorId) ||
      !parseHexId(ids.substr(colon + 1), o.productId))
    throw std::invalid_argument(what +
                                ": expected usb:VID:PID with hexadecimal ids (e.g. "
                                "usb:1d50:6019), got '" +
                                ids + "'");
  const KeyValueList kv(comma == std::string::npos ? "" : args.substr(comma + 1), {"timeout"},
                        what);
  o.timeoutMs = kv.integer("timeout", o.timeoutMs);
  if (o.timeoutMs < 1 || o.timeoutMs > 10000)
    throw std::invalid_argument(what + ": timeout must be 1..10000 ms");
  return o;
}

}  // namespace cardio
