#pragma once
// A live ECG source: an acquisition thread of its own delivers time-stamped samples and trigger
// events into a lock-free queue (DESIGN.md, "ECG gating"). Every source states what it is doing
// (running, stalled, disconnected, ...) and names itself in its errors, so the gating can fall
// back to free-running cine and say why. Subclasses implement acquire(), the thread's body, and
// call stop() in their own destructor (the thread runs their code).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ecg/EcgReading.h"
#include "ecg/SampleQueue.h"

namespace cardio {

enum class EcgSourceState {
  Idle,          // not started
  Running,       // readings arrive
  Stalled,       // open, but nothing arrived for stallAfterS()
  Disconnected,  // the device or the leads are gone; the source retries until stopped
  Finished,      // a recording or generated signal has played to its end
  Failed,        // cannot go on (lastError() says why); only stop() is left
};
const char* toString(EcgSourceState state);

struct EcgSourceStats {
  std::uint64_t samples = 0;     // sample readings queued
  std::uint64_t triggers = 0;    // trigger readings queued
  std::uint64_t overflowed = 0;  // readings dropped because the consumer fell behind
  std::uint64_t lost = 0;        // samples the device numbered but that never arrived
  std::uint64_t badBytes = 0;    // bytes or packets discarded as garbage or corrupt
  std::uint64_t reconnects = 0;  // times readings resumed after a disconnect
};

class EcgSource {
 public:
  // The acquisition clock: std::chrono::steady_clock in seconds.
  static double nowS();

  EcgSource(std::string name, std::size_t queueCapacity);
  virtual ~EcgSource();
  EcgSource(const EcgSource&) = delete;
  EcgSource& operator=(const EcgSource&) = delete;

  // Starts the acquisition thread (once; std::logic_error naming the source otherwise).
  void start();
  // Ends and joins the thread; the queue keeps what was delivered. Safe to call twice.
  void stop();

  const std::string& name() const { return name_; }
  SampleQueue<EcgReading>& queue() { return queue_; }
  // Samples per second; 0 while unknown (a text source measures it from arrivals).
  double sampleRateHz() const { return sampleRateHz_.load(); }
  EcgSourceState state() const { return state_.load(); }
  // The latest error or fault, prefixed with the source's name; empty when none happened.
  std::string lastError() const;
  // Delay from a reading's acquisition time stamp to its arrival in the queue, s: the mean of
  // the first 256 readings, then a running mean of about the last 256; NaN when the source
  // cannot measure it (simulated time).
  double delayS() const;
  EcgSourceStats stats() const;
  // True R-peak times on the acquisition clock, for sources that know them (synthetic, annotated
  // records); empty otherwise or before start().
  virtual std::vector<double> trueRTimesS() const { return {}; }

 protected:
  virtual void acquire() = 0;
  // Called by stop() until acquire() has returned, for a source blocked in a call that only a
  // signal ends (SerialTriggerSource).
  virtual void interrupt() {}
  // Nothing arrived for this long means stalled: 25 sample periods, at least 0.25 s.
  double stallAfterS() const;
  bool stopRequested() const { return stopRequested_.load(); }
  // Sleeps up to `seconds`, waking at once when stop() is called.
  void pause(double seconds);

  void setSampleRate(double hz) { sampleRateHz_.store(hz); }
  void setState(EcgSourceState state);
  // Sets the state and records `message` (prefixed with the name) as lastError().
  void report(EcgSourceState state, const std::string& message);
  // Queues a reading stamped on the source's clock at `nowS`; a full queue drops it and counts
  // an overflow. Sample stamps never decrease: one earlier than the last is raised to it (a
  // back-dated burst overlapping the one before). Marks the source running again (counting a
  // reconnect after a disconnect).
  void deliver(EcgReading reading, double nowS);
  // As deliver(), but waits for room instead of dropping (sources running faster than real
  // time); false when stopped while waiting.
  bool deliverWaiting(EcgReading reading, double nowS);
  // Marks the source stalled when it is running (or has just opened its device, see opened())
  // and nothing was delivered for stallAfterS() before `nowS`.
  void checkStall(double nowS);
  // The device is open at `nowS`: stall detection counts from here, and a source that was
  // disconnected is stalled (back, but silent) until readings arrive.
  void opened(double nowS);
  void noteDelay(double seconds);
  void countLost(std::uint64_t n) { lost_ += n; }
  void countBadBytes(std::uint64_t n) { badBytes_ += n; }

 private:
  void markArrival(double nowS);
  void keepOrder(EcgReading& reading);

  const std::string name_;
  SampleQueue<EcgReading> queue_;
  std::thread thread_;
  std::atomic<bool> stopRequested_{false};
  std::atomic<bool> finished_{false};
  std::mutex pauseMutex_;
  std::condition_variable pauseWake_;

  std::atomic<EcgSourceState> state_{EcgSourceState::Idle};
  std::atomic<double> sampleRateHz_{0};
  std::atomic<double> lastArrivalS_{0};
  double lastSampleS_ = -1e300;            // acquisition thread only
  bool disconnectedSinceRunning_ = false;  // acquisition thread only
  std::atomic<double> delayS_{0};
  std::atomic<std::uint64_t> delayCount_{0};
  std::atomic<std::uint64_t> samples_{0}, triggers_{0}, overflowed_{0}, lost_{0}, badBytes_{0},
      reconnects_{0};
  mutable std::mutex errorMutex_;
  std::string lastError_;
};

}  // namespace cardio
