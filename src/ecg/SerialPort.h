#pragma once
// A serial device opened raw, 8N1, no flow control. Through libserialport where it knows the
// device (UARTs and USB-serial adapters it finds in sysfs); libserialport cannot look up
// pseudo-terminals, so those (and anything else it refuses) are opened with termios directly.
// Reads wait with poll() on the descriptor either way, so a vanished device (EOF, EIO,
// POLLHUP: an unplugged adapter, a closed pty master) is told apart from silence.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

struct sp_port;

namespace cardio {

class SerialPort {
 public:
  SerialPort() = default;
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Throws std::runtime_error with the reason (no such device, permission, bad baud).
  void open(const std::string& path, int baud);
  void close();
  bool isOpen() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  // "libserialport" or "termios".
  const char* backend() const { return port_ ? "libserialport" : "termios"; }

  // Up to n bytes within timeoutS: the count, 0 on timeout, -1 when the device is gone
  // (goneReason() says why).
  long read(std::uint8_t* buffer, std::size_t n, double timeoutS);
  // Writes all of `text`; false when the device is gone.
  bool write(const std::string& text);
  const std::string& goneReason() const { return goneReason_; }

  // The FTDI-style latency timer of a USB-serial adapter in ms, read from
  // /sys/bus/usb-serial/devices/<tty>/latency_timer; -1 where the kernel exposes none.
  static int latencyTimerMs(const std::string& path);
  // Serial ports libserialport enumerates, with its description of each.
  struct Info {
    std::string path, description;
  };
  static std::vector<Info> list();

 private:
  void openWithTermios(const std::string& path, int baud);

  sp_port* port_ = nullptr;
  int fd_ = -1;
  std::string goneReason_;
};

}  // namespace cardio
