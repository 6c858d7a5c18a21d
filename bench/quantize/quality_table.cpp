// The quality table: mean error figures of quantizer methods over a set of images, in
// linear light, on a bilevel display and on four levels spaced evenly in sRGB codes.
//   quality_table DIR [--levels 2|4] [--methods a,b,c] [--passes N] [--warmup R] [--rounds N] [--tile N] [--kicks N] [--descents N] [--margin N] [--per-image 1] [--rounding-bias N]
// DIR holds the reference's eight test images (Debian's python3-skimage ships them in
// .../skimage/data): camera, astronaut, moon, coins, brick, grass, coffee, chelsea.
// Colour images become grey as the reference's baselines made them (halftoning.md §3:
// skimage's rgb2gray luma, 0.2125 R + 0.7154 G + 0.0721 B on the sRGB codes, stored as an
// 8-bit code, then decoded), so the figures compare with its table. This differs from
// phosphor's own colour-to-grey (luminance in linear light, load_linear_image) on the
// three colour images only; the grey ones decode the same.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "driver/error.h"
#include "host/metrics/error_metrics.h"
#include "host/quantize/dbs.h"
#include "host/quantize/level_map.h"
#include "host/quantize/quantizer.h"
#include "io/image_io.h"
#include "io/srgb.h"

using namespace phosphor;

namespace {

Frame<float> load_reference_grey(const std::string& path) {
  const RawImage raw = read_png(path);
  const Frame<uint16_t>& codes = raw.samples;
  if (codes.channels() != 1 && codes.channels() != 3) {
    throw Error(ErrorCode::kInvalidInput, path + ": has " + std::to_string(codes.channels()) +
                                              " channels; the test images are grey or RGB without alpha");
  }
  Frame<float> out(codes.width(), codes.height(), 1);
  for (int y = 0; y < codes.height(); ++y) {
    for (int x = 0; x < codes.width(); ++x) {
      double code = codes.at(x, y, 0);
      if (codes.channels() == 3) {
        code = std::round(0.2125 * codes.at(x, y, 0) + 0.7154 * codes.at(x, y, 1) + 0.0721 * codes.at(x, y, 2));
      }
      out.at(x, y) = static_cast<float>(srgb_to_linear(code / raw.maxval));
    }
  }
  return out;
}

// The tone bias that showing only N²(L−1)+1 tones costs by itself, whatever the pattern:
// each pixel's (or each N×N block's mean) intensity rounded to the nearest of N² steps
// between its bracketing levels, in linear light. A 2×2 screen or cell gives a flat area
// one of these tones, so the image's bias is this histogram-weighted rounding error.
void print_rounding_bias(const std::vector<Frame<float>>& images, const LevelTable& table, int n) {
  const quantize::LevelMap map(table);
  const int steps = n * n;
  auto rounded = [&](double v) {
    int k;
    float f;
    map.bracket(static_cast<float>(v), k, f);
    return map.intensity(k) + std::round(f * steps) / steps * (map.intensity(k + 1) - map.intensity(k));
  };
  double pixel_sum = 0, block_sum = 0;
  std::printf("\nrounding to %d sub-steps per level interval (N = %d): tone bias\n| image | per pixel | per %dx%d block |\n|---|---|---|\n",
              steps, n, n, n);
  for (const Frame<float>& image : images) {
    double pixel = 0, block = 0;
    const int w = image.width(), h = image.height();
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const double v = std::clamp(image.at(x, y), map.min_intensity(), map.max_intensity());
        pixel += rounded(v) - v;
      }
    }
    for (int y0 = 0; y0 < h; y0 += n) {
      for (int x0 = 0; x0 < w; x0 += n) {
        double sum = 0;
        int count = 0;
        for (int y = y0; y < std::min(y0 + n, h); ++y) {
          for (int x = x0; x < std::min(x0 + n, w); ++x) {
            sum += std::clamp(image.at(x, y), map.min_intensity(), map.max_intensity());
            ++count;
          }
        }
        block += (rounded(sum / count) - sum / count) * count;
      }
    }
    const double size = static_cast<double>(w) * h;
    std::printf("| %dx%d | %+.5f | %+.5f |\n", w, h, pixel / size, block / size);
    pixel_sum += pixel / size;
    block_sum += block / size;
  }
  std::printf("| mean | %+.5f | %+.5f |\n", pixel_sum / images.size(), block_sum / images.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: quality_table IMAGE_DIR [--levels 2|4] [--methods a,b,c] [--passes N] [--warmup R] [--rounds N] [--tile N] [--kicks N] [--descents N] [--margin N] [--per-image 1] [--rounding-bias N]\n");
    return 2;
  }
  const std::string dir = argv[1];
  int levels = 2, passes = 8;
  bool per_image = false;
  int rounding_n = 0;
  double warmup = quantize::DbsOptions{}.warmup_ratio;
  quantize::DbsPerturbation perturbation;
  std::string list =
      "threshold,random,ordered2,bayer8,bluenoise,clustered8,cell2,cell4,cell4-random,fs,fs-serpentine,jjn,stucki,"
      "burkes,sierra3,sierra2,sierra-lite,atkinson,ostromoukhov,zhoufang,dbs";
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--levels") levels = std::atoi(argv[i + 1]);
    else if (flag == "--methods") list = argv[i + 1];
    else if (flag == "--passes") passes = std::atoi(argv[i + 1]);
    else if (flag == "--warmup") warmup = std::atof(argv[i + 1]);
    else if (flag == "--rounds") perturbation.rounds = std::atoi(argv[i + 1]);
    else if (flag == "--tile") perturbation.tile = std::atoi(argv[i + 1]);
    else if (flag == "--kicks") perturbation.kicks = std::atoi(argv[i + 1]);
    else if (flag == "--descents") perturbation.descents = std::atoi(argv[i + 1]);
    else if (flag == "--margin") perturbation.margin = std::atoi(argv[i + 1]);
    else if (flag == "--rounding-bias") rounding_n = std::atoi(argv[i + 1]);
    else if (flag == "--per-image") per_image = std::atoi(argv[i + 1]) != 0;
    else {
      std::fprintf(stderr, "unknown flag %s\n", flag.c_str());
      return 2;
    }
  }
  const LevelTable table = levels == 2 ? LevelTable::linear(2)
                                       : LevelTable::from_table({0.0, srgb_to_linear(85 / 255.0),
                                                                 srgb_to_linear(170 / 255.0), 1.0});
  try {
    std::vector<Frame<float>> images;
    for (const char* name : {"camera", "astronaut", "moon", "coins", "brick", "grass", "coffee", "chelsea"}) {
      images.push_back(load_reference_grey(dir + "/" + name + ".png"));
    }
    std::printf("levels %d (intensities", levels);
    for (double v : table.intensities()) std::printf(" %.4f", v);
    std::printf("), %zu images, %s\n\n", images.size(), metrics::ViewingCondition{}.describe().c_str());
    std::printf("| method | HVS-PSNR dB | G-PSNR dB | tone bias | SSIM(HVS) | ms/image |\n|---|---|---|---|---|---|\n");
    std::stringstream names(list);
    std::string name;
    while (std::getline(names, name, ',')) {
      // Not registry methods: "dbs-fs" starts DBS from Floyd-Steinberg instead of blue
      // noise (it inherits FS's fixed-point behaviour on levels closer than 2^-16);
      // "dbs-single" skips the coarse-to-fine warm-up stage. "dbs" itself runs the registry's
      // DBS with --passes, --warmup (the warm-up ratio of S) and the perturbation flags applied.
      quantize::DbsOptions dbs_options;
      dbs_options.max_passes = passes;
      dbs_options.perturbation = perturbation;
      if (name == "dbs-fs") dbs_options.start = quantize::DbsStart::kFloydSteinberg;
      dbs_options.warmup_ratio = name == "dbs-single" ? 0 : warmup;
      quantize::Method variant{name, "", [dbs_options](const Frame<float>& f, const LevelTable& l, const quantize::Options&) {
                                 return quantize::direct_binary_search(f, l, dbs_options);
                               }};
      const bool is_variant = name == "dbs" || name == "dbs-fs" || name == "dbs-single";
      const quantize::Method& m = is_variant ? variant : quantize::find_method(name);
      quantize::Options o;
      o.dbs_passes = passes;
      double hvs = 0, g = 0, bias = 0, ssim = 0, ms = 0;
      for (const Frame<float>& image : images) {
        const auto start = std::chrono::steady_clock::now();
        const LevelFrame out = m.run(image, table, o);
        ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        const Frame<float> shown = metrics::displayed_intensity(out, table);
        const auto figures = metrics::all_figures(image, shown, table);
        if (per_image) std::printf("  %s %.2f\n", name.c_str(), figures[0].value);
        hvs += figures[0].value;
        g += figures[1].value;
        bias += figures[2].value;
        ssim += figures[3].value;
      }
      const double n = static_cast<double>(images.size());
      std::printf("| %s | %.2f | %.2f | %+.5f | %.4f | %.1f |\n", name.c_str(), hvs / n, g / n, bias / n, ssim / n,
                  ms / n);
      std::fflush(stdout);
    }
    if (rounding_n > 0) print_rounding_bias(images, table, rounding_n);
  } catch (const Error& e) {
    std::fprintf(stderr, "quality_table: %s\n", e.what());
    return 1;
  }
  return 0;
}
