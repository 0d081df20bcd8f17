#pragma once
// The Embree device. embree_device.cpp is the only translation unit that
// includes <embree3/rtcore.h>; the rest of Phosphor sees this opaque handle.
// (The Embree scene joins it with the renderer core.)

#include <memory>
#include <string>

namespace phosphor {

class EmbreeDevice {
 public:
  // Throws std::runtime_error with Embree's message if the device fails.
  EmbreeDevice();
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  void* handle() const { return device_; }  // an RTCDevice

 private:
  void* device_ = nullptr;
};

// Embree's version, queried from the library at run time.
std::string embreeVersion();

// Embree wants flush-to-zero and denormals-are-zero in every thread that
// traces rays; call once per worker thread.
void enableFlushToZero();

}  // namespace phosphor
