// `cardio4d ecg-sources [--json]`: the serial ports and USB devices an ECG source could open.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "ArgParser.h"
#include "Command.h"
#include "ecg/SerialPort.h"
#include "ecg/UsbEcgSource.h"

namespace cardio {
namespace {

const char* const kUsage =
    "usage: cardio4d ecg-sources [--json]\n\n"
    "Lists the serial ports libserialport finds (with the USB-serial latency timer where the\n"
    "kernel exposes it) and the USB devices libusb sees (vendor-class ones can speak\n"
    "docs/ECG-USB.md), each as the --ecg spec that opens it.\n"
    "  --json  one JSON object per line: {\"kind\": \"serial\"|\"usb\", \"spec\", ...}, or\n"
    "          {\"kind\": \"usb\", \"error\"} when libusb cannot enumerate\n";

std::string hexId(std::uint16_t vendor, std::uint16_t product) {
  char id[10];
  std::snprintf(id, sizeof id, "%04x:%04x", vendor, product);
  return id;
}

int runEcgSources(const std::vector<std::string>& argv) {
  const ArgParser args(argv, {}, {"json"});
  if (args.helpRequested()) {
    std::cout << kUsage;
    return 0;
  }
  if (!args.positionals().empty()) throw UsageError(std::string("no INPUT expected\n") + kUsage);
  const bool json = args.has("json");
  for (const SerialPort::Info& port : SerialPort::list()) {
    const int latency = SerialPort::latencyTimerMs(port.path);
    if (json) {
      nlohmann::json j = {{"kind", "serial"},
                          {"spec", "serial:" + port.path},
                          {"path", port.path},
                          {"description", port.description}};
      j["latency_timer_ms"] = latency >= 0 ? nlohmann::json(latency) : nlohmann::json();
      std::cout << j.dump() << "\n";
    } else {
      std::cout << "serial:" << port.path << "  " << port.description
                << (latency >= 0 ? "  latency timer " + std::to_string(latency) + " ms" : "")
                << "\n";
    }
  }
  try {
    for (const UsbEcgSource::DeviceInfo& d : UsbEcgSource::enumerate()) {
      const std::string spec = "usb:" + hexId(d.vendorId, d.productId);
      if (json) {
        std::cout << nlohmann::json({{"kind", "usb"},
                                     {"spec", spec},
                                     {"bus", d.bus},
                                     {"address", d.address},
                                     {"vendor_class", d.vendorClass}})
                         .dump()
                  << "\n";
      } else {
        std::cout << spec << "  bus " << d.bus << " address " << d.address
                  << (d.vendorClass ? "  vendor-class interface" : "") << "\n";
      }
    }
  } catch (const std::runtime_error& e) {
    if (json)
      std::cout << nlohmann::json({{"kind", "usb"}, {"error", e.what()}}).dump() << "\n";
    else
      std::cout << "usb: " << e.what() << "\n";
  }
  return 0;
}

}  // namespace

CARDIO4D_COMMAND("ecg-sources", "serial ports and USB devices an ECG source can open",
                 runEcgSources);

}  // namespace cardio
