#pragma once
// A USB ECG digitiser (`usb:VID:PID`): a vendor-class interface (bInterfaceClass 0xFF) with a
// bulk or interrupt IN endpoint sending UsbEcgPacket v1 packets (docs/ECG-USB.md), read through
// libusb with synchronous transfers of kTransferBytes and the spec's timeout. While the device
// is absent the source is disconnected and says "no device VID:PID"; it waits for a libusb
// hotplug arrival where the platform has hotplug, else enumerates every kRetryS, and recovers
// when the device is plugged back. Samples are stamped when their transfer completes, back-dated
// one sample period apart; a trigger flag becomes a Trigger reading at its sample's stamp.
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "ecg/EcgSource.h"
#include "ecg/UsbOptions.h"
#include "ecg/UsbPacketDecoder.h"

struct libusb_context;
struct libusb_device_handle;

namespace cardio {

class UsbEcgSource : public EcgSource {
 public:
  static constexpr double kRetryS = 0.5;
  static constexpr int kTransferBytes = 512;

  struct DeviceInfo {
    std::uint16_t vendorId, productId;
    int bus, address;
    bool vendorClass;  // has an interface of class 0xFF (vendor specific)
  };
  // Every USB device libusb sees; std::runtime_error when libusb cannot enumerate here.
  static std::vector<DeviceInfo> enumerate();

  UsbEcgSource(std::string name, UsbOptions options);
  ~UsbEcgSource() override;

 protected:
  void acquire() override;

 private:
  struct Endpoint {
    int interface = -1;
    unsigned char address = 0;
    bool interrupt = false;
  };
  // Opens and claims the device; nullptr (state and error set) when absent or unusable.
  libusb_device_handle* open(libusb_context* context, Endpoint& endpoint);
  // Reads until the device goes away or stop().
  void stream(libusb_device_handle* handle, const Endpoint& endpoint);
  void handle(const std::vector<UsbEcgPacket>& packets, double arrivalS);
  void waitForDevice(libusb_context* context, bool hotplug);

  UsbOptions options_;
  UsbPacketDecoder decoder_;
  std::atomic<bool> deviceEvent_{false};
};

}  // namespace cardio
