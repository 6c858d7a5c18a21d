#include "driver/limits.h"

#include "driver/error.h"

namespace phosphor {

void check_frame_size(int width, int height, int channels, const std::string& what) {
  if (width < 1 || height < 1 || width > kMaxFrameWidth || height > kMaxFrameHeight) {
    throw Error(ErrorCode::kLimit,
                what + ": size " + std::to_string(width) + "x" + std::to_string(height) +
                    " is outside the supported range 1x1 to " + std::to_string(kMaxFrameWidth) +
                    "x" + std::to_string(kMaxFrameHeight) + "; use a smaller size");
  }
  if (channels < 1 || channels > kMaxChannels) {
    throw Error(ErrorCode::kLimit, what + ": " + std::to_string(channels) +
                                       " channels; a frame has 1 to " +
                                       std::to_string(kMaxChannels));
  }
}

}  // namespace phosphor
