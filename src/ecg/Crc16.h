#pragma once
// CRC-16/CCITT-FALSE (polynomial 0x1021, initial value 0xFFFF, no reflection, no final XOR;
// check value 0x29B1 for "123456789"): the checksum of the USB ECG packet (docs/ECG-USB.md),
// chosen because small microcontrollers compute it in a few lines or in hardware.
#include <cstddef>
#include <cstdint>

namespace cardio {

std::uint16_t crc16Ccitt(const std::uint8_t* data, std::size_t n);

}  // namespace cardio
