#pragma once
// A pseudo-terminal pair standing in for a serial ECG device: the test writes the device's
// bytes to the master; the source under test opens the slave by path. The slave is opened once
// here and set raw (no echo, no line editing) and kept open, so bytes written before the source
// opens it arrive unchanged. Closing the master hangs up the slave, as unplugging an adapter
// does.
#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace cardio {

class PseudoTerminal {
 public:
  PseudoTerminal() {
    master_ = posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0)
      throw std::runtime_error("cannot make a pseudo-terminal");
    slavePath_ = ptsname(master_);
    slave_ = ::open(slavePath_.c_str(), O_RDWR | O_NOCTTY);
    termios tio{};
    if (slave_ < 0 || tcgetattr(slave_, &tio) != 0)
      throw std::runtime_error("cannot open " + slavePath_);
    cfmakeraw(&tio);
    tcsetattr(slave_, TCSANOW, &tio);
  }
  ~PseudoTerminal() { closeMaster(); }
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  const std::string& slavePath() const { return slavePath_; }

  void write(const std::vector<std::uint8_t>& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t put = ::write(master_, bytes.data() + done, bytes.size() - done);
      if (put <= 0) throw std::runtime_error("pty write failed");
      done += static_cast<std::size_t>(put);
    }
  }
  void write(const std::string& text) {
    write(std::vector<std::uint8_t>(text.begin(), text.end()));
  }

  // The next byte the source sent, or -1 after timeoutMs.
  int readByte(int timeoutMs) {
    pollfd p{master_, POLLIN, 0};
    unsigned char c = 0;
    if (::poll(&p, 1, timeoutMs) == 1 && ::read(master_, &c, 1) == 1) return c;
    return -1;
  }

  // Hangs up the slave side (the source sees EIO / POLLHUP).
  void closeMaster() {
    if (slave_ >= 0) ::close(slave_);
    if (master_ >= 0) ::close(master_);
    slave_ = master_ = -1;
  }

 private:
  int master_ = -1, slave_ = -1;
  std::string slavePath_;
};

}  // namespace cardio
