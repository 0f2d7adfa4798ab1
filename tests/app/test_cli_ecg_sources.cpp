// `cardio4d ecg-sources` as a user runs it: the serial ports and USB devices it lists are the
// ones libserialport and libusb report, each with a spec the sources accept.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include "ecg/SerialPort.h"
#include "ecg/SyntheticEcg.h"
#include "ecg/UsbEcgSource.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

struct CliRun {
  int status;
  std::string out, err;
};

CliRun run(const std::string& arguments, const TempDir& dir) {
  const std::string out = dir.file("out.txt"), err = dir.file("err.txt");
  const int raw = std::system(
      ("'" + std::string(CARDIO4D_BINARY) + "' " + arguments + " > '" + out + "' 2> '" + err + "'")
          .c_str());
  const auto slurp = [](const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

TEST(CliEcgSources, ListsWhatLibserialportAndLibusbSee) {
  TempDir dir;
  const CliRun listed = run("ecg-sources --json", dir);
  ASSERT_EQ(listed.status, 0) << listed.err;
  std::set<std::string> serial, usb;
  bool usbError = false;
  std::istringstream lines(listed.out);
  for (std::string line; std::getline(lines, line);) {
    const nlohmann::json j = nlohmann::json::parse(line);
    if (j.at("kind") == "serial") {
      serial.insert(j.at("path").get<std::string>());
      EXPECT_EQ(j.at("spec"), "serial:" + j.at("path").get<std::string>());
    } else {
      ASSERT_EQ(j.at("kind"), "usb") << line;
      if (j.contains("error"))
        usbError = true;
      else
        usb.insert(j.at("spec").get<std::string>());
    }
  }
  std::set<std::string> expectedSerial;
  for (const auto& p : SerialPort::list()) expectedSerial.insert(p.path);
  EXPECT_EQ(serial, expectedSerial);
  try {
    std::set<std::string> expectedUsb;
    for (const auto& d : UsbEcgSource::enumerate()) {
      char id[16];
      std::snprintf(id, sizeof id, "usb:%04x:%04x", d.vendorId, d.productId);
      expectedUsb.insert(id);
    }
    EXPECT_FALSE(usbError);
    EXPECT_EQ(usb, expectedUsb);
  } catch (const std::runtime_error&) {
    EXPECT_TRUE(usbError);
  }

  const CliRun bad = run("ecg-sources /dev/ttyUSB0", dir);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("no INPUT expected"), std::string::npos) << bad.err;
}

// A probe plays the source and reports what came: here every sample of a 0.4 s synthetic signal,
// its range matching the generator's.
TEST(CliEcgSources, ProbeReportsWhatASourceDelivered) {
  TempDir dir;
  const std::string model = "hr=75,duration=0.4,seed=6";
  const CliRun probed = run("ecg-sources --probe synthetic:" + model + " --json", dir);
  ASSERT_EQ(probed.status, 0) << probed.err;
  const nlohmann::json j = nlohmann::json::parse(probed.out);
  EXPECT_EQ(j.at("state"), "finished");
  EXPECT_EQ(j.at("samples"), 200);
  EXPECT_EQ(j.at("rate_hz"), 500.0);
  const EcgSignal truth = SyntheticEcg(SyntheticEcgOptions::parse(model)).generate();
  const auto [lo, hi] = std::minmax_element(truth.millivolts.begin(), truth.millivolts.end());
  EXPECT_DOUBLE_EQ(j.at("min_mv").get<double>(), *lo);
  EXPECT_DOUBLE_EQ(j.at("max_mv").get<double>(), *hi);
  EXPECT_GE(j.at("delay_ms").get<double>(), 0.0);
  // As fast as possible the source finishes at once; what it queued is still counted.
  const CliRun fast = run("ecg-sources --probe synthetic:" + model + ",speed=max --json", dir);
  ASSERT_EQ(fast.status, 0) << fast.err;
  const nlohmann::json f = nlohmann::json::parse(fast.out);
  EXPECT_EQ(f.at("samples"), 200);
  EXPECT_DOUBLE_EQ(f.at("max_mv").get<double>(), *hi);
  EXPECT_TRUE(f.at("delay_ms").is_null());

  const CliRun missing =
      run("ecg-sources --probe serial:/dev/ttyCardioNone,format=text --seconds 0.3 --json", dir);
  ASSERT_EQ(missing.status, 0) << missing.err;
  const nlohmann::json m = nlohmann::json::parse(missing.out);
  EXPECT_EQ(m.at("state"), "disconnected");
  EXPECT_NE(m.at("error").get<std::string>().find("cannot open /dev/ttyCardioNone"),
            std::string::npos)
      << missing.out;

  const CliRun bad = run("ecg-sources --probe synthetic:hr=900", dir);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("'synthetic:hr=900'"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace cardio
