// `cardio4d ecg-sources [--json] [--probe SPEC [--seconds S]]`: the serial ports and USB devices
// an ECG source could open, or what one source delivers in a few seconds.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "ArgParser.h"
#include "Command.h"
#include "ecg/SerialPort.h"
#include "ecg/UsbEcgSource.h"
#include "io/ecg/OpenEcgSource.h"

namespace cardio {
namespace {

const char* const kUsage =
    "usage: cardio4d ecg-sources [--json] [--probe SPEC [--seconds S]]\n\n"
    "Lists the serial ports libserialport finds (with the USB-serial latency timer where the\n"
    "kernel exposes it) and the USB devices libusb sees (vendor-class ones can speak\n"
    "docs/ECG-USB.md), each as the --ecg spec that opens it.\n"
    "  --json         one JSON object per line: {\"kind\": \"serial\"|\"usb\", \"spec\", ...},\n"
    "                 or {\"kind\": \"usb\", \"error\"} when libusb cannot enumerate\n"
    "  --probe SPEC   instead, run the source SPEC (docs/ECG-SOURCES.md) for --seconds (default\n"
    "                 2, at most 60; less if it finishes) and print its state, rate, counts,\n"
    "                 delay, signal range and last error\n";

std::string hexId(std::uint16_t vendor, std::uint16_t product) {
  char id[10];
  std::snprintf(id, sizeof id, "%04x:%04x", vendor, product);
  return id;
}

nlohmann::json probe(const std::string& spec, double seconds) {
  std::unique_ptr<EcgSource> source = openEcgSource(spec);
  source->start();
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  double lo = INFINITY, hi = -INFINITY;
  const auto drain = [&] {
    EcgReading r;
    while (source->queue().pop(r)) {
      if (r.kind != EcgReading::Kind::Sample) continue;
      lo = std::min(lo, r.millivolts);
      hi = std::max(hi, r.millivolts);
    }
  };
  while (std::chrono::steady_clock::now() < until && source->state() != EcgSourceState::Finished &&
         source->state() != EcgSourceState::Failed) {
    drain();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  source->stop();
  drain();
  const EcgSourceStats stats = source->stats();
  const auto numberOrNull = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
  };
  return {{"spec", spec},
          {"state", toString(source->state())},
          {"rate_hz", source->sampleRateHz()},
          {"samples", stats.samples},
          {"triggers", stats.triggers},
          {"lost", stats.lost},
          {"bad_bytes", stats.badBytes},
          {"overflowed", stats.overflowed},
          {"reconnects", stats.reconnects},
          {"delay_ms", numberOrNull(source->delayS() * 1000)},
          {"min_mv", numberOrNull(lo)},
          {"max_mv", numberOrNull(hi)},
          {"error", source->lastError()}};
}

void printProbe(const nlohmann::json& j, bool json) {
  if (json) {
    std::cout << j.dump() << "\n";
    return;
  }
  for (const auto& [key, value] : j.items()) std::cout << key << "  " << value << "\n";
}

int runEcgSources(const std::vector<std::string>& argv) {
  const ArgParser args(argv, {"probe", "seconds"}, {"json"});
  if (args.helpRequested()) {
    std::cout << kUsage;
    return 0;
  }
  if (!args.positionals().empty()) throw UsageError(std::string("no INPUT expected\n") + kUsage);
  const bool json = args.has("json");
  if (const auto spec = args.value("probe")) {
    const double seconds = args.number("seconds", 2);
    if (!(seconds > 0 && seconds <= 60))
      throw UsageError("--seconds must be above 0 and at most 60");
    printProbe(probe(*spec, seconds), json);
    return 0;
  }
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
