#include "embree_device.h"

#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <cstdio>
#include <stdexcept>
#include <string>

namespace phosphor {
namespace {

void reportError(void* /*user*/, RTCError code, const char* message) {
  // Errors raised outside a call we check (for example during commit) are
  // fatal for correctness; surface them on stderr rather than lose them.
  if (code != RTC_ERROR_NONE) std::fprintf(stderr, "phosphor: Embree error %d: %s\n", code, message);
}

}  // namespace

EmbreeDevice::EmbreeDevice() {
  RTCDevice device = rtcNewDevice(nullptr);
  if (!device) {
    RTCError code = rtcGetDeviceError(nullptr);
    throw std::runtime_error("cannot create the Embree device (error " + std::to_string(code) + ")");
  }
  rtcSetDeviceErrorFunction(device, reportError, nullptr);
  device_ = device;
}

EmbreeDevice::~EmbreeDevice() {
  if (device_) rtcReleaseDevice(static_cast<RTCDevice>(device_));
}

std::string embreeVersion() {
  EmbreeDevice device;
  auto dev = static_cast<RTCDevice>(device.handle());
  long major = rtcGetDeviceProperty(dev, RTC_DEVICE_PROPERTY_VERSION_MAJOR);
  long minor = rtcGetDeviceProperty(dev, RTC_DEVICE_PROPERTY_VERSION_MINOR);
  long patch = rtcGetDeviceProperty(dev, RTC_DEVICE_PROPERTY_VERSION_PATCH);
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

void enableFlushToZero() {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

}  // namespace phosphor
