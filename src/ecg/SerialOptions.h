#pragma once
// What `serial:DEVICE[,key=value...]` asks for (docs/ECG-SOURCES.md):
//   format=openbci (default) | text | trigger
//   baud=N         default 115200 (OpenBCI's rate; text boards are told to use it too)
//   channel=1..8   openbci: which ADS1299 channel carries the ECG lead (default 1)
//   gain=G         openbci: the channel's programmed gain (default 24)
//   scale=MV       text: millivolts per ADC count (default 3.3 V / 4096 / 1100, an AD8232
//                  board's gain of 1100 on a 12-bit 3.3 V ADC)
//   offset=C       text: the ADC count of 0 mV (default 2048, mid-scale)
//   adcmax=C       text: values beyond +-adcmax are garbage (default 4095)
//   line=dcd|cts   trigger: the modem status line carrying the R-wave pulse (default dcd)
#include <string>

namespace cardio {

enum class SerialFormat { OpenBci, Text, Trigger };

struct SerialOptions {
  std::string device;
  int baud = 115200;
  SerialFormat format = SerialFormat::OpenBci;
  int channel = 1;
  double gain = 24;
  double scaleMv = 3300.0 / 4096 / 1100;
  double offsetCounts = 2048;
  double adcMax = 4095;
  std::string line = "dcd";

  // `args` is what follows "serial:". Throws std::invalid_argument naming `what` and the key.
  static SerialOptions parse(const std::string& args, const std::string& what);
};

}  // namespace cardio
