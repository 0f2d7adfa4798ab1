#include "ecg/SerialEcgSource.h"

#include <array>
#include <stdexcept>

namespace cardio {

SerialEcgSource::SerialEcgSource(std::string name, SerialOptions options)
    : EcgSource(std::move(name), 1 << 14),
      options_(std::move(options)),
      openBci_(options_.gain),
      text_(options_.adcMax) {
  if (options_.format == SerialFormat::Trigger)
    throw std::invalid_argument(this->name() + ": the trigger format is SerialTriggerSource's");
  if (options_.format == SerialFormat::OpenBci) setSampleRate(OpenBciDecoder::kSampleRateHz);
}

SerialEcgSource::~SerialEcgSource() { stop(); }

void SerialEcgSource::acquire() {
  while (!stopRequested()) {
    try {
      port_.open(options_.device, options_.baud);
    } catch (const std::runtime_error& e) {
      report(EcgSourceState::Disconnected, std::string(e.what()) + "; retrying");
      pause(kRetryS);
      continue;
    }
    latencyTimerMs_ = SerialPort::latencyTimerMs(options_.device);
    opened(nowS());
    openBci_.reset();
    text_.reset();
    rate_.reset();
    stream();
    if (options_.format == SerialFormat::OpenBci && port_.isOpen()) port_.write("s");
    port_.close();
    pause(kRetryS);  // a device that just vanished is not back yet
  }
}

void SerialEcgSource::stream() {
  if (options_.format == SerialFormat::OpenBci && !port_.write("b")) {
    report(EcgSourceState::Disconnected, options_.device + " went away: " + port_.goneReason());
    return;
  }
  std::array<std::uint8_t, 4096> buffer{};
  while (!stopRequested()) {
    const long got = port_.read(buffer.data(), buffer.size(), kReadTimeoutS);
    const double arrival = nowS();
    if (got < 0) {
      report(EcgSourceState::Disconnected, options_.device + " went away: " + port_.goneReason());
      port_.close();
      return;
    }
    if (got > 0) handle(buffer.data(), static_cast<std::size_t>(got), arrival);
    checkStall(nowS());
  }
}

void SerialEcgSource::handle(const std::uint8_t* bytes, std::size_t n, double arrivalS) {
  std::vector<double> millivolts;
  if (options_.format == SerialFormat::OpenBci) {
    const std::uint64_t bad = openBci_.badBytes(), lost = openBci_.lostSamples();
    std::vector<OpenBciDecoder::Sample> samples;
    openBci_.decode(bytes, n, samples);
    countBadBytes(openBci_.badBytes() - bad);
    countLost(openBci_.lostSamples() - lost);
    for (const auto& s : samples) millivolts.push_back(s.millivolts[options_.channel - 1]);
    deliverSamples(millivolts, arrivalS);
    return;
  }
  const std::uint64_t bad = text_.badBytes();
  std::vector<TextLineDecoder::Item> items;
  text_.decode(bytes, n, items);
  countBadBytes(text_.badBytes() - bad);
  for (const auto& item : items) {
    if (item.leadOff) {
      // Deliver what came before the '!' first, so order is kept.
      deliverSamples(millivolts, arrivalS);
      millivolts.clear();
      rate_.reset();
      if (state() != EcgSourceState::Disconnected)
        report(EcgSourceState::Disconnected, "leads off ('!' from the device)");
      continue;
    }
    millivolts.push_back((item.value - options_.offsetCounts) * options_.scaleMv);
  }
  for (std::size_t i = 0; i < millivolts.size(); ++i) rate_.add(arrivalS);
  if (rate_.rateHz() > 0) setSampleRate(rate_.rateHz());
  deliverSamples(millivolts, arrivalS);
}

void SerialEcgSource::deliverSamples(const std::vector<double>& millivolts, double arrivalS) {
  const double rate = sampleRateHz();
  const double period = rate > 0 ? 1.0 / rate : 0.0;
  for (std::size_t i = 0; i < millivolts.size(); ++i) {
    const double stamp = arrivalS - (millivolts.size() - 1 - i) * period;
    deliver({EcgReading::Kind::Sample, stamp, millivolts[i]}, nowS());
    noteDelay(nowS() - stamp);
  }
}

}  // namespace cardio
