#include "ecg/SerialOptions.h"

#include <stdexcept>

#include "core/KeyValueList.h"

namespace cardio {

SerialOptions SerialOptions::parse(const std::string& args, const std::string& what) {
  SerialOptions o;
  const auto comma = args.find(',');
  o.device = args.substr(0, comma);
  if (o.device.empty()) throw std::invalid_argument(what + ": no device after 'serial:'");
  const KeyValueList kv(comma == std::string::npos ? "" : args.substr(comma + 1),
                        {"format", "baud", "channel", "gain", "scale", "offset", "adcmax", "line"},
                        what);
  const std::string format = kv.text("format", "openbci");
  if (format == "openbci") {
    o.format = SerialFormat::OpenBci;
  } else if (format == "text") {
    o.format = SerialFormat::Text;
  } else if (format == "trigger") {
    o.format = SerialFormat::Trigger;
  } else {
    throw std::invalid_argument(what + ": format must be openbci, text or trigger, got '" + format +
                                "'");
  }
  o.baud = kv.integer("baud", o.baud);
  if (o.baud < 50 || o.baud > 4000000)
    throw std::invalid_argument(what + ": baud must be between 50 and 4000000");
  o.channel = kv.integer("channel", o.channel);
  if (o.channel < 1 || o.channel > 8)
    throw std::invalid_argument(what + ": channel must be 1..8 (Cyton channels)");
  o.gain = kv.number("gain", o.gain);
  if (!(o.gain > 0)) throw std::invalid_argument(what + ": gain must be positive");
  o.scaleMv = kv.number("scale", o.scaleMv);
  if (o.scaleMv == 0) throw std::invalid_argument(what + ": scale must not be 0");
  o.offsetCounts = kv.number("offset", o.offsetCounts);
  o.adcMax = kv.number("adcmax", o.adcMax);
  if (!(o.adcMax > 0)) throw std::invalid_argument(what + ": adcmax must be positive");
  o.line = kv.text("line", o.line);
  if (o.line != "dcd" && o.line != "cts")
    throw std::invalid_argument(what + ": line must be dcd or cts, got '" + o.line + "'");
  return o;
}

}  // namespace cardio
