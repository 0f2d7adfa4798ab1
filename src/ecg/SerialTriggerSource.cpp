#include "ecg/SerialTriggerSource.h"

#include <linux/serial.h>
#include <signal.h>
#include <sys/ioctl.h>

#include <cerrno>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace cardio {
namespace {

void ignoreSignal(int) {}

void installWakeHandler() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction action {};
    action.sa_handler = ignoreSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;  // no SA_RESTART: the blocking ioctl returns EINTR
    sigaction(SIGRTMIN, &action, nullptr);
  });
}

}  // namespace

SerialTriggerSource::SerialTriggerSource(std::string name, SerialOptions options)
    : EcgSource(std::move(name), 1 << 10),
      options_(std::move(options)),
      mask_(options_.line == "cts" ? TIOCM_CTS : TIOCM_CD) {
  if (options_.format != SerialFormat::Trigger)
    throw std::invalid_argument(this->name() + ": SerialTriggerSource reads format=trigger only");
  installWakeHandler();
}

SerialTriggerSource::~SerialTriggerSource() { stop(); }

void SerialTriggerSource::interrupt() {
  if (threadKnown_) pthread_kill(acquisitionThread_, SIGRTMIN);
}

void SerialTriggerSource::acquire() {
  acquisitionThread_ = pthread_self();
  threadKnown_ = true;
  while (!stopRequested()) {
    try {
      port_.open(options_.device, options_.baud);
    } catch (const std::runtime_error& e) {
      report(EcgSourceState::Disconnected, std::string(e.what()) + "; retrying");
      pause(kRetryS);
      continue;
    }
    const bool usable = watch();
    port_.close();
    if (!usable) return;
  }
}

int SerialTriggerSource::transitionsSince(int& count) const {
  serial_icounter_struct counters{};
  if (ioctl(port_.fd(), TIOCGICOUNT, &counters) != 0) return 0;  // not kept by every driver
  const int now = mask_ == TIOCM_CTS ? counters.cts : counters.dcd;
  const int delta = count < 0 ? 0 : now - count;
  count = now;
  return delta;
}

bool SerialTriggerSource::watch() {
  const std::string line = options_.line == "cts" ? "CTS" : "DCD";
  int bits = 0;
  if (ioctl(port_.fd(), TIOCMGET, &bits) != 0) {
    report(EcgSourceState::Failed,
           options_.device + " cannot report modem status lines (TIOCMGET: " +
               std::strerror(errno) + "); format=trigger needs a UART or USB-serial adapter " +
               "whose " + line + " input is wired to the monitor's trigger output");
    return false;
  }
  bool high = bits & mask_;
  int transitionCount = -1;
  transitionsSince(transitionCount);
  opened(nowS());
  setState(EcgSourceState::Running);
  while (!stopRequested()) {
    if (ioctl(port_.fd(), TIOCMIWAIT, mask_) != 0) {
      if (errno == EINTR) continue;
      const bool unsupported = errno == ENOTTY || errno == EINVAL;
      report(unsupported ? EcgSourceState::Failed : EcgSourceState::Disconnected,
             options_.device + ": waiting on " + line +
                 " failed (TIOCMIWAIT: " + std::strerror(errno) + ")");
      return !unsupported;
    }
    const double now = nowS();
    if (ioctl(port_.fd(), TIOCMGET, &bits) != 0) {
      report(EcgSourceState::Disconnected, options_.device + " went away: " + std::strerror(errno));
      return true;
    }
    const bool nowHigh = bits & mask_;
    // A pulse shorter than the wake-up shows only in the driver's transition counters.
    const int transitions = transitionsSince(transitionCount);
    if ((nowHigh && !high) || (!high && transitions >= 2))
      deliver({EcgReading::Kind::Trigger, now, 0.0}, now);
    high = nowHigh;
  }
  return true;
}

}  // namespace cardio
