#pragma once
// R-wave trigger pulses on a serial port's modem status line (`serial:DEVICE,format=trigger`,
// line=dcd|cts), the way ECG trigger monitors hand their output to other equipment. The thread
// sleeps in ioctl(TIOCMIWAIT) until the line changes (libserialport cannot wait on modem lines)
// and queues a Trigger reading on each rising edge, stamped when the ioctl returns. A port whose
// driver cannot report modem lines (a pseudo-terminal, some adapters) fails with a message
// saying so. stop() ends the wait with a signal (SIGRTMIN, handled as a no-op, no SA_RESTART).
// No stall detection: beats can be seconds apart and only a line change wakes the thread.
#include <pthread.h>

#include <atomic>

#include "ecg/EcgSource.h"
#include "ecg/SerialOptions.h"
#include "ecg/SerialPort.h"

namespace cardio {

class SerialTriggerSource : public EcgSource {
 public:
  static constexpr double kRetryS = 0.2;

  SerialTriggerSource(std::string name, SerialOptions options);
  ~SerialTriggerSource() override;

 protected:
  void acquire() override;
  void interrupt() override;

 private:
  // Waits for edges until the port vanishes or stop(); false when the port can never work.
  bool watch();
  // Changes of the line since the last call (TIOCGICOUNT), updating `count`; 0 on the first
  // call (count < 0) or where the driver keeps no counters.
  int transitionsSince(int& count) const;

  SerialOptions options_;
  SerialPort port_;
  int mask_;
  std::atomic<bool> threadKnown_{false};
  pthread_t acquisitionThread_{};
};

}  // namespace cardio
