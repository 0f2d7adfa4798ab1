#pragma once
// An ECG digitiser on a serial port (`serial:DEVICE,format=openbci|text`): OpenBCI Cyton
// packets (OpenBciDecoder) or the text line format (TextLineDecoder). Bytes are stamped when
// read() returns them; the samples of one read are back-dated one sample period apart, the
// last at the read. The port is reopened every kRetryS after it vanishes, so an adapter that is
// unplugged and plugged back (or a pty closed and made again under the same path) recovers.
// OpenBCI is sent 'b' (start streaming) on every open and 's' (stop) when stopped.
#include <atomic>

#include "ecg/ArrivalRateEstimator.h"
#include "ecg/EcgSource.h"
#include "ecg/OpenBciDecoder.h"
#include "ecg/SerialOptions.h"
#include "ecg/SerialPort.h"
#include "ecg/TextLineDecoder.h"

namespace cardio {

class SerialEcgSource : public EcgSource {
 public:
  static constexpr double kRetryS = 0.2;
  static constexpr double kReadTimeoutS = 0.05;

  SerialEcgSource(std::string name, SerialOptions options);
  ~SerialEcgSource() override;

  // The adapter's latency timer, ms, when the kernel exposes it (SerialPort::latencyTimerMs);
  // -1 otherwise. Known after the first open.
  int latencyTimerMs() const { return latencyTimerMs_.load(); }

 protected:
  void acquire() override;

 private:
  // Reads until the device vanishes or stop(); the port is open.
  void stream();
  void handle(const std::uint8_t* bytes, std::size_t n, double arrivalS);
  void deliverSamples(const std::vector<double>& millivolts, double arrivalS);

  SerialOptions options_;
  SerialPort port_;
  OpenBciDecoder openBci_;
  TextLineDecoder text_;
  ArrivalRateEstimator rate_;
  std::atomic<int> latencyTimerMs_{-1};
};

}  // namespace cardio
