// Frame<T>: a plain interleaved 2-D image, the one container every room passes around.
// Frame<float> holds linear intensity; other sample types hold encoded or stored values.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "driver/error.h"
#include "driver/limits.h"

namespace phosphor {

template <typename T>
class Frame {
 public:
  Frame() = default;
  // Checks the size against kMaxFrameWidth/Height before allocating.
  Frame(int width, int height, int channels = 1, T fill = T{})
      : width_(width), height_(height), channels_(channels) {
    check_frame_size(width, height, channels, "frame");
    data_.assign(static_cast<size_t>(width) * height * channels, fill);
  }

  int width() const { return width_; }
  int height() const { return height_; }
  int channels() const { return channels_; }
  size_t pixel_count() const { return static_cast<size_t>(width_) * height_; }
  bool empty() const { return data_.empty(); }

  T& at(int x, int y, int c = 0) { return data_[index(x, y, c)]; }
  const T& at(int x, int y, int c = 0) const { return data_[index(x, y, c)]; }
  T* row(int y) { return data_.data() + static_cast<size_t>(y) * width_ * channels_; }
  const T* row(int y) const { return data_.data() + static_cast<size_t>(y) * width_ * channels_; }

  std::vector<T>& samples() { return data_; }
  const std::vector<T>& samples() const { return data_; }

  bool operator==(const Frame&) const = default;

 private:
  size_t index(int x, int y, int c) const {
    return (static_cast<size_t>(y) * width_ + x) * channels_ + c;
  }

  int width_ = 0;
  int height_ = 0;
  int channels_ = 0;
  std::vector<T> data_;
};

}  // namespace phosphor
