#include "ecg/UsbEcgSource.h"

#include <libusb.h>

#include <chrono>
#include <memory>
#include <stdexcept>

namespace cardio {
namespace {

constexpr std::uint8_t kVendorClass = 0xFF;

std::string usbError(int code) { return libusb_error_name(code); }

int LIBUSB_CALL deviceChanged(libusb_context*, libusb_device*, libusb_hotplug_event, void* flag) {
  static_cast<std::atomic<bool>*>(flag)->store(true);
  return 0;  // stay registered
}

// The context for one use; libusb_init fails where there is no USB file system to enumerate.
class UsbContext {
 public:
  UsbContext() {
    const int result = libusb_init(&context_);
    if (result != 0)
      throw std::runtime_error("libusb cannot enumerate USB devices here (" + usbError(result) +
                               "; is /dev/bus/usb present?)");
  }
  ~UsbContext() { libusb_exit(context_); }
  UsbContext(const UsbContext&) = delete;
  UsbContext& operator=(const UsbContext&) = delete;
  libusb_context* get() const { return context_; }

 private:
  libusb_context* context_ = nullptr;
};

bool hasVendorInterface(libusb_device* device) {
  libusb_config_descriptor* config = nullptr;
  if (libusb_get_active_config_descriptor(device, &config) != 0) return false;
  bool found = false;
  for (int i = 0; i < config->bNumInterfaces && !found; ++i)
    for (int a = 0; a < config->interface[i].num_altsetting; ++a)
      found |= config->interface[i].altsetting[a].bInterfaceClass == kVendorClass;
  libusb_free_config_descriptor(config);
  return found;
}

}  // namespace

std::vector<UsbEcgSource::DeviceInfo> UsbEcgSource::enumerate() {
  const UsbContext context;
  libusb_device** list = nullptr;
  const ssize_t count = libusb_get_device_list(context.get(), &list);
  if (count < 0) throw std::runtime_error("libusb_get_device_list: " + usbError(count));
  std::vector<DeviceInfo> out;
  for (ssize_t i = 0; i < count; ++i) {
    libusb_device_descriptor d{};
    if (libusb_get_device_descriptor(list[i], &d) != 0) continue;
    out.push_back({d.idVendor, d.idProduct, libusb_get_bus_number(list[i]),
                   libusb_get_device_address(list[i]), hasVendorInterface(list[i])});
  }
  libusb_free_device_list(list, 1);
  return out;
}

UsbEcgSource::UsbEcgSource(std::string name, UsbOptions options)
    : EcgSource(std::move(name), 1 << 14), options_(options) {}

UsbEcgSource::~UsbEcgSource() { stop(); }

void UsbEcgSource::acquire() {
  std::unique_ptr<UsbContext> context;
  try {
    context = std::make_unique<UsbContext>();
  } catch (const std::runtime_error& e) {
    report(EcgSourceState::Failed, "no device " + options_.id() + ": " + e.what());
    return;
  }
  libusb_hotplug_callback_handle callback = 0;
  const bool hotplug = libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG) &&
                       libusb_hotplug_register_callback(
                           context->get(),
                           static_cast<libusb_hotplug_event>(LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED |
                                                             LIBUSB_HOTPLUG_EVENT_DEVICE_LEFT),
                           LIBUSB_HOTPLUG_NO_FLAGS, options_.vendorId, options_.productId,
                           LIBUSB_HOTPLUG_MATCH_ANY, deviceChanged, &deviceEvent_, &callback) == 0;
  while (!stopRequested()) {
    Endpoint endpoint;
    libusb_device_handle* device = open(context->get(), endpoint);
    if (!device) {
      waitForDevice(context->get(), hotplug);
      continue;
    }
    decoder_.reset();
    opened(nowS());
    stream(device, endpoint);
    libusb_release_interface(device, endpoint.interface);
    libusb_close(device);
  }
  if (hotplug) libusb_hotplug_deregister_callback(context->get(), callback);
}

void UsbEcgSource::waitForDevice(libusb_context* context, bool hotplug) {
  if (!hotplug) {
    pause(kRetryS);
    return;
  }
  // Hotplug callbacks run inside libusb's event handling; wake on one, on stop, or after
  // kRetryS to enumerate again anyway.
  deviceEvent_ = false;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(kRetryS);
  while (!deviceEvent_ && !stopRequested() && std::chrono::steady_clock::now() < until) {
    timeval tv{0, 50000};
    libusb_handle_events_timeout_completed(context, &tv, nullptr);
  }
}

libusb_device_handle* UsbEcgSource::open(libusb_context* context, Endpoint& endpoint) {
  libusb_device** list = nullptr;
  const ssize_t count = libusb_get_device_list(context, &list);
  libusb_device* match = nullptr;
  for (ssize_t i = 0; i < count && !match; ++i) {
    libusb_device_descriptor d{};
    if (libusb_get_device_descriptor(list[i], &d) == 0 && d.idVendor == options_.vendorId &&
        d.idProduct == options_.productId)
      match = libusb_ref_device(list[i]);
  }
  if (count >= 0) libusb_free_device_list(list, 1);
  if (!match) {
    report(EcgSourceState::Disconnected,
           "no device " + options_.id() + " (" + std::to_string(count < 0 ? 0 : count) +
               " USB devices present); waiting for it to be plugged in");
    return nullptr;
  }
  libusb_config_descriptor* config = nullptr;
  if (libusb_get_active_config_descriptor(match, &config) == 0) {
    for (int i = 0; i < config->bNumInterfaces && endpoint.interface < 0; ++i) {
      const libusb_interface_descriptor& alt = config->interface[i].altsetting[0];
      if (alt.bInterfaceClass != kVendorClass) continue;
      for (int e = 0; e < alt.bNumEndpoints; ++e) {
        const libusb_endpoint_descriptor& ep = alt.endpoint[e];
        const int type = ep.bmAttributes & LIBUSB_TRANSFER_TYPE_MASK;
        if ((ep.bEndpointAddress & LIBUSB_ENDPOINT_IN) &&
            (type == LIBUSB_TRANSFER_TYPE_BULK || type == LIBUSB_TRANSFER_TYPE_INTERRUPT)) {
          endpoint = {alt.bInterfaceNumber, ep.bEndpointAddress,
                      type == LIBUSB_TRANSFER_TYPE_INTERRUPT};
          break;
        }
      }
    }
    libusb_free_config_descriptor(config);
  }
  libusb_device_handle* handle = nullptr;
  int result = endpoint.interface < 0 ? LIBUSB_ERROR_NOT_FOUND : libusb_open(match, &handle);
  libusb_unref_device(match);
  if (result == 0) {
    libusb_set_auto_detach_kernel_driver(handle, 1);
    result = libusb_claim_interface(handle, endpoint.interface);
    if (result != 0) libusb_close(handle);
  }
  if (result != 0) {
    report(EcgSourceState::Disconnected,
           result == LIBUSB_ERROR_NOT_FOUND
               ? options_.id() +
                     " has no vendor-class interface with a bulk or interrupt IN "
                     "endpoint (docs/ECG-USB.md)"
               : "cannot open " + options_.id() + ": " + usbError(result));
    return nullptr;
  }
  return handle;
}

void UsbEcgSource::stream(libusb_device_handle* device, const Endpoint& endpoint) {
  std::vector<unsigned char> buffer(kTransferBytes);
  std::vector<UsbEcgPacket> packets;
  while (!stopRequested()) {
    int got = 0;
    const int result = endpoint.interrupt
                           ? libusb_interrupt_transfer(device, endpoint.address, buffer.data(),
                                                       kTransferBytes, &got, options_.timeoutMs)
                           : libusb_bulk_transfer(device, endpoint.address, buffer.data(),
                                                  kTransferBytes, &got, options_.timeoutMs);
    const double arrival = nowS();
    if (result != 0 && result != LIBUSB_ERROR_TIMEOUT) {
      report(EcgSourceState::Disconnected, options_.id() + " went away: " + usbError(result));
      return;
    }
    const std::uint64_t corrupt = decoder_.corruptBytes(), lost = decoder_.lostPackets();
    packets.clear();
    decoder_.decode(buffer.data(), static_cast<std::size_t>(got), packets);
    countBadBytes(decoder_.corruptBytes() - corrupt);
    countLost(decoder_.lostPackets() - lost);
    handle(packets, arrival);
    checkStall(nowS());
  }
}

void UsbEcgSource::handle(const std::vector<UsbEcgPacket>& packets, double arrivalS) {
  std::size_t remaining = 0;
  for (const UsbEcgPacket& p : packets) remaining += p.microvolts.size();
  for (const UsbEcgPacket& p : packets) {
    setSampleRate(p.sampleRateHz);
    const double period = 1.0 / p.sampleRateHz;
    if (p.leadsOff) {
      remaining -= p.microvolts.size();
      if (state() != EcgSourceState::Disconnected)
        report(EcgSourceState::Disconnected, "leads off (device flag)");
      continue;
    }
    for (std::size_t i = 0; i < p.microvolts.size(); ++i) {
      const double stamp = arrivalS - (--remaining) * period;
      deliver({EcgReading::Kind::Sample, stamp, p.microvolts[i] / 1000.0}, nowS());
      noteDelay(nowS() - stamp);
      if (p.trigger && i == p.triggerIndex) deliver({EcgReading::Kind::Trigger, stamp, 0}, nowS());
    }
  }
}

}  // namespace cardio
