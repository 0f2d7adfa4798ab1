#include "ecg/SerialPort.h"

#include <fcntl.h>
#include <libserialport.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace cardio {
namespace {

speed_t termiosSpeed(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 500000:
      return B500000;
    case 921600:
      return B921600;
    case 1000000:
      return B1000000;
    case 2000000:
      return B2000000;
    default:
      return B0;
  }
}

std::string errnoText(const std::string& what) { return what + ": " + std::strerror(errno); }

}  // namespace

SerialPort::~SerialPort() { close(); }

void SerialPort::open(const std::string& path, int baud) {
  close();
  goneReason_.clear();
  sp_port* port = nullptr;
  if (sp_get_port_by_name(path.c_str(), &port) == SP_OK &&
      sp_open(port, SP_MODE_READ_WRITE) == SP_OK) {
    const bool configured = sp_set_baudrate(port, baud) == SP_OK && sp_set_bits(port, 8) == SP_OK &&
                            sp_set_parity(port, SP_PARITY_NONE) == SP_OK &&
                            sp_set_stopbits(port, 1) == SP_OK &&
                            sp_set_flowcontrol(port, SP_FLOWCONTROL_NONE) == SP_OK;
    if (!configured) {
      const std::string reason = sp_last_error_message();
      sp_close(port);
      sp_free_port(port);
      throw std::runtime_error("cannot set " + std::to_string(baud) + " baud 8N1 on " + path +
                               ": " + reason);
    }
    port_ = port;
    sp_get_port_handle(port_, &fd_);
    return;
  }
  if (port) sp_free_port(port);
  openWithTermios(path, baud);
}

void SerialPort::openWithTermios(const std::string& path, int baud) {
  const speed_t speed = termiosSpeed(baud);
  if (speed == B0) throw std::runtime_error("unsupported baud rate " + std::to_string(baud));
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(errnoText("cannot open " + path));
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) {
    const std::string reason = errnoText(path + " is not a terminal");
    ::close(fd);
    throw std::runtime_error(reason);
  }
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CRTSCTS | CSTOPB);
  cfsetispeed(&tio, speed);
  cfsetospeed(&tio, speed);
  if (tcsetattr(fd, TCSANOW, &tio) != 0) {
    const std::string reason = errnoText("cannot configure " + path);
    ::close(fd);
    throw std::runtime_error(reason);
  }
  fd_ = fd;
}

void SerialPort::close() {
  if (port_) {
    sp_close(port_);
    sp_free_port(port_);
    port_ = nullptr;
  } else if (fd_ >= 0) {
    ::close(fd_);
  }
  fd_ = -1;
}

long SerialPort::read(std::uint8_t* buffer, std::size_t n, double timeoutS) {
  pollfd p{fd_, POLLIN, 0};
  const int ready = ::poll(&p, 1, static_cast<int>(std::ceil(timeoutS * 1000)));
  if (ready < 0) {
    if (errno == EINTR) return 0;
    goneReason_ = errnoText("poll");
    return -1;
  }
  if (ready == 0) return 0;
  const ssize_t got = ::read(fd_, buffer, n);
  if (got > 0) return got;
  if (got < 0 && (errno == EAGAIN || errno == EINTR)) return 0;
  goneReason_ = got == 0 ? "end of file (hung up)" : errnoText("read");
  return -1;
}

bool SerialPort::write(const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t put = ::write(fd_, text.data() + done, text.size() - done);
    if (put < 0 && errno == EAGAIN) {
      pollfd p{fd_, POLLOUT, 0};
      ::poll(&p, 1, 100);
      continue;
    }
    if (put <= 0) {
      goneReason_ = errnoText("write");
      return false;
    }
    done += static_cast<std::size_t>(put);
  }
  return true;
}

int SerialPort::latencyTimerMs(const std::string& path) {
  std::error_code error;
  const std::filesystem::path device = std::filesystem::canonical(path, error);
  if (error) return -1;
  std::ifstream in("/sys/bus/usb-serial/devices/" + device.filename().string() + "/latency_timer");
  int ms = -1;
  return in >> ms ? ms : -1;
}

std::vector<SerialPort::Info> SerialPort::list() {
  std::vector<Info> out;
  sp_port** ports = nullptr;
  if (sp_list_ports(&ports) != SP_OK) return out;
  for (int i = 0; ports[i]; ++i) {
    const char* description = sp_get_port_description(ports[i]);
    out.push_back({sp_get_port_name(ports[i]), description ? description : ""});
  }
  sp_free_port_list(ports);
  return out;
}

}  // namespace cardio
