#pragma once
// What `usb:VID:PID[,timeout=MS]` asks for: the device by its vendor and product id (four hex
// digits each, as lsusb prints them) and the transfer timeout after which an idle read returns
// to check for stop and stalls (default 100 ms).
#include <cstdint>
#include <string>

namespace cardio {

struct UsbOptions {
  std::uint16_t vendorId = 0, productId = 0;
  int timeoutMs = 100;

  // "1d50:6019"-style text.
  std::string id() const;
  // `args` is what follows "usb:". Throws std::invalid_argument naming `what`.
  static UsbOptions parse(const std::string& args, const std::string& what);
};

}  // namespace cardio
