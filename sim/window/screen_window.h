// A live window that shows emulated-screen pictures as they are made (SDL2), for
// `phosphor view`. Built only when SDL2 is found (scripts/packages/display.txt).
#pragma once

#include <memory>
#include <string>

#include "driver/frame.h"

namespace phosphor::sim {

class ScreenWindow {
 public:
  // Opens a window of the picture's size; throws Error(kUnsupported) when no video
  // device is available (no $DISPLAY / Wayland), naming the fix.
  ScreenWindow(const std::string& title, int width, int height);
  ~ScreenWindow();
  ScreenWindow(const ScreenWindow&) = delete;
  ScreenWindow& operator=(const ScreenWindow&) = delete;

  // Shows an 8-bit sRGB RGB picture of the window's size.
  void present(const Frame<uint8_t>& rgb);
  // Handles pending events; true once the user closed the window or pressed Esc or q.
  bool quit_requested();
  // The window's contents as shown (read back from the renderer), RGB.
  Frame<uint8_t> read_back();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace phosphor::sim
