#pragma once
// The text line format for home-made digitisers (docs/ECG-SOURCES.md): an AD8232 board on a
// microcontroller prints one ADC value per line and '!' while the leads are off; no time stamps.
// Lines end in '\n' ('\r' before it is dropped), hold at most kMaxLine characters and, after
// trimming spaces, either a decimal number within +-maxAbsValue or '!'. Empty lines are ignored;
// anything else (garbage, two lines run together by a lost newline) is discarded and counted.
// The format has no checksum: a lost digit inside a number goes unnoticed.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace cardio {

class TextLineDecoder {
 public:
  static constexpr std::size_t kMaxLine = 32;

  struct Item {
    bool leadOff;  // a '!' line
    double value;  // the ADC value, when not leadOff
  };

  explicit TextLineDecoder(double maxAbsValue) : maxAbsValue_(maxAbsValue) {}

  void decode(const std::uint8_t* bytes, std::size_t n, std::vector<Item>& out);
  // Forgets a partial line (after a reconnect).
  void reset();
  std::uint64_t badBytes() const { return badBytes_; }

 private:
  void finishLine(std::vector<Item>& out);

  double maxAbsValue_;
  std::string line_;
  bool overlong_ = false;
  std::uint64_t badBytes_ = 0;
};

}  // namespace cardio
