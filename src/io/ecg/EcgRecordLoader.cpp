#include "io/ecg/EcgRecordLoader.h"

#include <stdexcept>

#include "ecg/SyntheticEcg.h"
#include "io/ecg/EcgFile.h"

namespace cardio {

EcgSignal loadEcgRecord(const std::string& source) {
  const auto starts = [&](const std::string& prefix) { return source.rfind(prefix, 0) == 0; };
  if (starts("synthetic:")) return SyntheticEcg(SyntheticEcgOptions::parse(source)).generate();
  if (starts("file:")) {
    const std::string path = source.substr(5);
    if (path.empty()) throw std::invalid_argument("ECG source 'file:' names no file");
    EcgSignal signal = readEcgFile(path);
    signal.validate();
    return signal;
  }
  if (starts("serial:") || starts("usb:"))
    throw std::invalid_argument("ECG source '" + source +
                                "' is a live source, not a record that can be read whole");
  throw std::invalid_argument("unknown ECG source '" + source +
                              "' (expected synthetic:key=value,... or file:PATH)");
}

}  // namespace cardio
