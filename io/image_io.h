// Image files at the edge of the system: PFM (linear float), netpbm PGM/PPM (8/16-bit),
// PNG (8/16-bit, via libpng). Readers bound every size before allocating and name the
// file and the problem when an input is bad.
#pragma once

#include <cstdint>
#include <string>

#include "driver/frame.h"

namespace phosphor {

// PFM: 'Pf' (1 channel) or 'PF' (3 channels), little-endian, rows bottom-up on disk.
void write_pfm(const std::string& path, const Frame<float>& frame);
Frame<float> read_pfm(const std::string& path);

// Binary netpbm with the given maxval (1..65535); samples must be <= maxval: PGM (P5) for
// one channel, PPM (P6) for three.
void write_pnm(const std::string& path, const Frame<uint16_t>& frame, int maxval);
void write_pnm(const std::string& path, const Frame<uint8_t>& frame, int maxval);
// write_pnm for a frame that must have one channel (a PGM file).
void write_pgm(const std::string& path, const Frame<uint16_t>& frame, int maxval);
void write_pgm(const std::string& path, const Frame<uint8_t>& frame, int maxval);

struct RawImage {
  Frame<uint16_t> samples;  // 1 (grey) or 3 (RGB) channels
  int maxval = 255;         // 255 for 8-bit, 65535 for 16-bit files, or the PNM maxval
};

// Binary netpbm: P5 (grey) and P6 (colour).
RawImage read_pnm(const std::string& path);

// PNG, 8-bit samples, 1 (grey) or 3 (RGB) channels; sRGB-encoded by the caller.
void write_png(const std::string& path, const Frame<uint8_t>& frame);
// PNG of any bit depth and colour type, expanded to 8/16-bit grey or RGB. An alpha
// channel is kept as its own sample (channels 2 or 4) for load_linear_image to composite.
RawImage read_png(const std::string& path);

// Any supported image as linear intensity: PFM is linear already; PNG/PNM are decoded
// from sRGB unless `linear_input` says their codes are linear. Colour becomes luminance
// (Rec. 709 weights in linear light) when `want_grey`. Alpha is composited over black
// in linear light: what an unlit screen shows behind a transparent pixel.
Frame<float> load_linear_image(const std::string& path, bool linear_input, bool want_grey);

}  // namespace phosphor
