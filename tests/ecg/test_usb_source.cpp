#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>

#include "ecg/EcgSourceFactory.h"
#include "ecg/UsbEcgSource.h"
#include "support/SourceWatch.h"

namespace cardio {
namespace {

using State = EcgSourceState;

// The devices the kernel lists in sysfs, as vendor:product ids.
std::multiset<std::string> sysfsDevices() {
  std::multiset<std::string> ids;
  const std::filesystem::path root = "/sys/bus/usb/devices";
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(root, error)) {
    std::ifstream vendor(entry.path() / "idVendor"), product(entry.path() / "idProduct");
    std::string v, p;
    if (vendor >> v && product >> p) ids.insert(v + ":" + p);
  }
  return ids;
}

// libusb enumerates what the kernel has: the same devices as sysfs (none in a container without
// USB), or, where libusb cannot start at all, a clear error instead of a crash.
TEST(UsbEcgSource, EnumerationAgreesWithSysfs) {
  std::vector<UsbEcgSource::DeviceInfo> devices;
  try {
    devices = UsbEcgSource::enumerate();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("libusb cannot enumerate USB devices here"),
              std::string::npos)
        << e.what();
    EXPECT_FALSE(std::filesystem::exists("/dev/bus/usb")) << e.what();
    return;
  }
  std::multiset<std::string> ids;
  for (const auto& d : devices) {
    char id[10];
    std::snprintf(id, sizeof id, "%04x:%04x", d.vendorId, d.productId);
    ids.insert(id);
    EXPECT_GT(d.address, 0);
  }
  EXPECT_EQ(ids, sysfsDevices());
}

// No device with these ids: the source says exactly that, names itself, and keeps waiting
// (disconnected) or, where libusb cannot start, gives up (failed) saying why.
TEST(UsbEcgSource, AnAbsentDeviceIsReportedByItsIds) {
  const std::string spec = "usb:1d50:ec60";
  auto source = EcgSourceFactory::create(spec + ",timeout=50");
  source->start();
  std::vector<EcgReading> out;
  std::vector<State> states;
  ASSERT_TRUE(watchSource(*source, out, states, [&] { return !source->lastError().empty(); }));
  source->stop();
  const std::string error = source->lastError();
  EXPECT_EQ(error.rfind(spec + ",timeout=50: no device 1d50:ec60", 0), 0u) << error;
  if (source->state() == State::Failed) {
    EXPECT_NE(error.find("libusb cannot enumerate USB devices here"), std::string::npos) << error;
  } else {
    EXPECT_EQ(source->state(), State::Disconnected);
    EXPECT_NE(error.find("waiting for it to be plugged in"), std::string::npos) << error;
  }
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace cardio
