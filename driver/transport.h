// Transport: the one small interface every frame sink implements (in-process simulator,
// libusb GUD host, hidapi). Backends live in their own folders behind it.
#pragma once

#include <string>

#include "driver/display_spec.h"
#include "driver/error.h"
#include "driver/level_frame.h"

namespace phosphor {

class Transport {
 public:
  virtual ~Transport() = default;
  // A short name for reports and errors ("sim:bilevel-640x480", "usb:1d50:614d").
  virtual std::string name() const = 0;
  // The display this transport reaches, as the device describes it.
  virtual const DisplaySpec& display() const = 0;
  // Sends the part of `frame` inside `damage` (the whole frame when damage is the full
  // rectangle). Returns Ok only when the device has the frame.
  virtual Status push(const LevelFrame& frame, const Rect& damage) = 0;
};

}  // namespace phosphor
