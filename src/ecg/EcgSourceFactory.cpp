#include "ecg/EcgSourceFactory.h"

#include <set>
#include <sstream>
#include <stdexcept>

#include "core/KeyValueList.h"
#include "ecg/PlaybackEcgSource.h"
#include "ecg/SerialEcgSource.h"
#include "ecg/SerialTriggerSource.h"
#include "ecg/SyntheticEcg.h"
#include "ecg/UsbEcgSource.h"

namespace cardio {
namespace {

std::string what(const std::string& spec) { return "ECG source '" + spec + "'"; }

// Splits `key=value,...` into the pairs whose key is in `keys` and the rest.
std::pair<std::string, std::string> splitKeys(const std::string& args,
                                              const std::set<std::string>& keys) {
  std::istringstream in(args);
  std::string pair, mine, rest;
  while (std::getline(in, pair, ',')) {
    std::string& to = keys.count(pair.substr(0, pair.find('='))) ? mine : rest;
    to += (to.empty() ? "" : ",") + pair;
  }
  return {mine, rest};
}

std::set<std::string> with(std::set<std::string> keys, const std::set<std::string>& more) {
  keys.insert(more.begin(), more.end());
  return keys;
}

PlaybackOptions playbackOptions(const KeyValueList& kv, const std::string& spec) {
  PlaybackOptions o;
  const std::string speed = kv.text("speed", "1");
  if (speed != "1" && speed != "max")
    throw std::invalid_argument(what(spec) + ": speed must be 1 (real time) or max, got '" + speed +
                                "'");
  o.realTime = speed == "1";
  o.faults = EcgFaultPlan::parse(kv, what(spec));
  return o;
}

}  // namespace

std::unique_ptr<EcgSource> EcgSourceFactory::create(const std::string& spec,
                                                    const EcgFileLoader& loadFile) {
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string args = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (kind == "synthetic") return synthetic(spec, args);
  if (kind == "file") return file(spec, args, loadFile);
  if (kind == "serial") return serial(spec, args);
  if (kind == "usb") return usb(spec, args);
  throw std::invalid_argument(what(spec) + ": unknown kind '" + kind +
                              "' (known: synthetic:, file:, serial:, usb:)");
}

std::unique_ptr<EcgSource> EcgSourceFactory::synthetic(const std::string& spec,
                                                       const std::string& args) {
  const std::set<std::string> sourceKeys = with({"speed"}, EcgFaultPlan::keys());
  const auto [mine, model] = splitKeys(args, sourceKeys);
  const KeyValueList kv(mine, sourceKeys, what(spec));
  PlaybackOptions playback = playbackOptions(kv, spec);
  SyntheticEcgOptions options;
  try {
    options = SyntheticEcgOptions::parse(model);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(what(spec) + ": " + e.what());
  }
  if (splitKeys(model, {"duration"}).first.empty()) options.duration = kSyntheticDurationS;
  playback.seed = options.seed;
  return std::make_unique<PlaybackEcgSource>(spec, SyntheticEcg(options).generate(),
                                             std::move(playback));
}

std::unique_ptr<EcgSource> EcgSourceFactory::file(const std::string& spec, const std::string& args,
                                                  const EcgFileLoader& loadFile) {
  const std::string path = args.substr(0, args.find(','));
  const std::string rest = path.size() < args.size() ? args.substr(path.size() + 1) : "";
  if (path.empty()) throw std::invalid_argument(what(spec) + ": no file path after 'file:'");
  if (!loadFile)
    throw std::invalid_argument(what(spec) +
                                ": file sources need a reader (use io's openEcgSource)");
  const KeyValueList kv(rest, with({"speed", "lead", "rate"}, EcgFaultPlan::keys()), what(spec));
  PlaybackOptions playback = playbackOptions(kv, spec);
  const double rate = kv.number("rate", 0);
  if (rate < 0) throw std::invalid_argument(what(spec) + ": rate must be positive");
  return std::make_unique<PlaybackEcgSource>(spec, loadFile(path, kv.text("lead", ""), rate),
                                             std::move(playback));
}

std::unique_ptr<EcgSource> EcgSourceFactory::serial(const std::string& spec,
                                                    const std::string& args) {
  SerialOptions options = SerialOptions::parse(args, what(spec));
  if (options.format == SerialFormat::Trigger)
    return std::make_unique<SerialTriggerSource>(spec, std::move(options));
  return std::make_unique<SerialEcgSource>(spec, std::move(options));
}

std::unique_ptr<EcgSource> EcgSourceFactory::usb(const std::string& spec, const std::string& args) {
  return std::make_unique<UsbEcgSource>(spec, UsbOptions::parse(args, what(spec)));
}

}  // namespace cardio
