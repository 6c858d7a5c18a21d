// Documented bounds checked before any allocation that an input controls.
#pragma once

#include <cstddef>
#include <string>

namespace phosphor {

inline constexpr int kMaxFrameWidth = 16384;
inline constexpr int kMaxFrameHeight = 16384;
inline constexpr int kMaxChannels = 4;
inline constexpr int kMinLevels = 2;
inline constexpr int kMaxLevels = 256;
// A device's framebuffer: its pitch and its whole size (a 16384-wide 32-bit row is 64 KiB).
inline constexpr int kMaxPitchBytes = 1 << 20;
inline constexpr size_t kMaxFramebufferBytes = size_t{256} << 20;

// Throws Error(kLimit) naming `what` if the size is outside 1..max.
void check_frame_size(int width, int height, int channels, const std::string& what);

}  // namespace phosphor
