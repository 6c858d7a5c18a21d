#include "fuzz/targets.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "driver/error.h"
#include "host/shade/renderer.h"
#include "host/shade/scene_json.h"
#include "io/image_io.h"

namespace phosphor::fuzz {

namespace {

// The image readers take a path (they are the edge where files enter), so an input is
// written to a per-process file in /dev/shm (memory) and read back by path.
std::string write_input(const uint8_t* data, size_t size, const char* extension) {
  static const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path = dir + "/phosphor-fuzz-" + std::to_string(getpid()) + "." + extension;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("fuzz: cannot write the scratch file " + path);
  const bool ok = size == 0 || std::fwrite(data, 1, size, f) == size;
  std::fclose(f);
  if (!ok) throw std::runtime_error("fuzz: cannot write the scratch file " + path);
  return path;
}

bool linear_light_ok(const Frame<float>& f) {
  for (float v : f.samples()) {
    if (!std::isfinite(v) || v < 0.0f) return false;
  }
  return true;
}

// The format's own reader, then load_linear_image (decode to linear light, colour to grey,
// alpha composited) both as sRGB and as linear codes.
template <typename Reader>
bool image_input(const uint8_t* data, size_t size, const char* extension, Reader read) {
  const std::string path = write_input(data, size, extension);
  try {
    read(path);
  } catch (const Error&) {
  }
  for (bool linear : {false, true}) {
    try {
      const Frame<float> f = load_linear_image(path, linear, true);
      if (f.channels() != 1 || !linear_light_ok(f)) return false;
    } catch (const Error&) {
    }
  }
  return true;
}

}  // namespace

bool scene_json_input(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  shade::Scene scene;
  try {
    scene = shade::parse_scene(text, "fuzz.json");
  } catch (const Error&) {
    return true;
  }
  // Every scene the parser accepts must shade to finite, non-negative intensities (or be
  // refused by the renderer with a clear error).
  try {
    return linear_light_ok(shade::render(scene, 12, 9));
  } catch (const Error&) {
    return true;
  }
}

bool pfm_input(const uint8_t* data, size_t size) {
  return image_input(data, size, "pfm", [](const std::string& p) { read_pfm(p); });
}
bool pnm_input(const uint8_t* data, size_t size) {
  return image_input(data, size, "pgm", [](const std::string& p) { read_pnm(p); });
}
bool png_input(const uint8_t* data, size_t size) {
  return image_input(data, size, "png", [](const std::string& p) { read_png(p); });
}

const std::vector<Target>& targets() {
  static const std::vector<Target> all = {
      {"scene_json", scene_json_input},
      {"pfm", pfm_input},
      {"pnm", pnm_input},
      {"png", png_input},
  };
  return all;
}

}  // namespace phosphor::fuzz
