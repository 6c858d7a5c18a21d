#include "host/quantize/quantizer.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "driver/error.h"
#include "host/quantize/blue_noise.h"
#include "host/quantize/cells.h"
#include "host/quantize/dbs.h"
#include "host/quantize/error_diffusion.h"
#include "host/quantize/ordered.h"
#include "host/quantize/random_dither.h"
#include "host/quantize/variable_diffusion.h"

namespace phosphor::quantize {

namespace {

void add_ordered(std::vector<Method>& all, const std::string& name, const std::string& description,
                 DitherMatrix matrix) {
  auto shared = std::make_shared<const DitherMatrix>(std::move(matrix));
  all.push_back(Method{name, description,
                       [shared](const Frame<float>& f, const LevelTable& l, const Options&) {
                         return ordered_dither(f, l, *shared);
                       },
                       "ordered"});
}

void add_cells(std::vector<Method>& all) {
  const char* order_words[] = {"dispersed nested", "clustered nested", "random equivalent"};
  const char* suffix[] = {"", "-clustered", "-random"};
  for (int o = 0; o < 3; ++o) {
    for (int n = 2; n <= 8; ++n) {
      if (o == 1 && n == 2) continue;  // a 2×2 cell has no distinct clustered order
      CellOptions c;
      c.n = n;
      c.order = static_cast<CellOrder>(o);
      Method m{"cell" + std::to_string(n) + suffix[o],
               std::to_string(n) + "x" + std::to_string(n) + " halftone cells, " + order_words[o] +
                   " patterns, n^2(L-1)+1 intensities, each block shows its mean",
               [c](const Frame<float>& f, const LevelTable& l, const Options& opt) {
                 CellOptions with_seed = c;
                 with_seed.seed = opt.seed;
                 return halftone_cells(f, l, with_seed);
               },
               "cell"};
      m.seeded = o == 2;
      all.push_back(std::move(m));
    }
  }
  for (int n = 2; n <= 8; ++n) {
    CellOptions c;
    c.n = n;
    c.mode = CellMode::kExpand;
    Method m{"cell" + std::to_string(n) + "-expand",
             "each scene pixel becomes a " + std::to_string(n) + "x" + std::to_string(n) +
                 " dispersed nested cell (scene at 1/" + std::to_string(n) + " device resolution)",
             [c](const Frame<float>& f, const LevelTable& l, const Options&) { return halftone_cells(f, l, c); },
             "cell"};
    m.expand = n;
    all.push_back(std::move(m));
  }
}

void add_diffusion(std::vector<Method>& all) {
  struct Entry {
    const char* name;
    DiffusionKernel kernel;
    const char* words;
  };
  const Entry entries[] = {
      {"fs", DiffusionKernel::kFloydSteinberg, "Floyd-Steinberg error diffusion"},
      {"jjn", DiffusionKernel::kJarvisJudiceNinke, "Jarvis-Judice-Ninke error diffusion"},
      {"stucki", DiffusionKernel::kStucki, "Stucki error diffusion"},
      {"burkes", DiffusionKernel::kBurkes, "Burkes error diffusion"},
      {"sierra3", DiffusionKernel::kSierra3, "Sierra (three-row) error diffusion"},
      {"sierra2", DiffusionKernel::kSierra2, "Sierra two-row error diffusion"},
      {"sierra-lite", DiffusionKernel::kSierraLite, "Sierra Lite (2-4A) error diffusion"},
      {"atkinson", DiffusionKernel::kAtkinson, "Atkinson error diffusion (diffuses 3/4 of the error)"},
  };
  for (const Entry& e : entries) {
    for (Scan scan : {Scan::kRaster, Scan::kSerpentine}) {
      const bool serpentine = scan == Scan::kSerpentine;
      DiffusionOptions d;
      d.kernel = e.kernel;
      d.scan = scan;
      Method m{std::string(e.name) + (serpentine ? "-serpentine" : ""),
               std::string(e.words) + (serpentine ? ", serpentine scan" : ", raster scan, wavefront threads") +
                   ", linear light, fixed point",
               [d](const Frame<float>& f, const LevelTable& l, const Options& opt) {
                 DiffusionOptions with_threads = d;
                 with_threads.threads = opt.threads;
                 return error_diffusion(f, l, with_threads);
               },
               "error-diffusion"};
      m.threaded = !serpentine;
      all.push_back(std::move(m));
    }
  }
}

std::vector<Method> make_methods() {
  std::vector<Method> all;
  all.push_back(Method{"threshold", "nearest level in linear light (fixed threshold at each midpoint)",
                       [](const Frame<float>& f, const LevelTable& l, const Options&) {
                         return threshold_quantize(f, l);
                       },
                       "threshold"});
  Method random{"random", "random dither: uniform noise of one level step, seeded, counter-based",
                [](const Frame<float>& f, const LevelTable& l, const Options& o) {
                  return random_dither(f, l, o.seed);
                },
                "random"};
  random.seeded = true;
  all.push_back(std::move(random));
  add_ordered(all, "ordered2", "ordered dither with the seed's 2x2 matrix D = [[3,1],[0,2]]", seed_matrix_2x2());
  for (int n : {4, 8, 16, 32, 64}) {
    add_ordered(all, "bayer" + std::to_string(n),
                "ordered dither, recursive Bayer " + std::to_string(n) + "x" + std::to_string(n) +
                    " (built on the seed's D)",
                bayer_matrix(n));
  }
  for (int n : {4, 6, 8}) {
    add_ordered(all, "clustered" + std::to_string(n),
                "ordered dither, " + std::to_string(n) + "x" + std::to_string(n) + " clustered-dot screen",
                clustered_dot_matrix(n));
  }
  all.push_back(Method{"bluenoise",
                       "ordered dither with a 64x64 void-and-cluster blue-noise mask generated here, its energy filter the eye's at S = 3000",
                       [](const Frame<float>& f, const LevelTable& l, const Options&) {
                         return ordered_dither(f, l, blue_noise_64());
                       },
                       "ordered"});
  add_cells(all);
  add_diffusion(all);
  all.push_back(Method{"ostromoukhov", "Ostromoukhov variable-coefficient error diffusion (SIGGRAPH 2001), serpentine",
                       [](const Frame<float>& f, const LevelTable& l, const Options& o) {
                         return variable_diffusion(f, l, VariableDiffusion::kOstromoukhov, o.seed);
                       },
                       "variable-diffusion"});
  Method zhoufang{"zhoufang",
                  "Zhou-Fang threshold-modulated variable-coefficient error diffusion (SIGGRAPH 2003), serpentine, seeded",
                  [](const Frame<float>& f, const LevelTable& l, const Options& o) {
                    return variable_diffusion(f, l, VariableDiffusion::kZhouFang, o.seed);
                  },
                  "variable-diffusion"};
  zhoufang.seeded = true;
  all.push_back(std::move(zhoufang));
  Method dbs{"dbs",
             "direct binary search, Nasanen HVS at S = 3000, toggle + swap, from the blue-noise screen, "
             "then rounds of perturb-and-re-descend (quality reference; dbs_passes, dbs_rounds, time budget)",
             [](const Frame<float>& f, const LevelTable& l, const Options& o) {
               DbsOptions d;
               d.max_passes = o.dbs_passes;
               d.budget_ms = o.dbs_budget_ms;
               d.perturbation.rounds = o.dbs_rounds;
               return direct_binary_search(f, l, d);
             },
             "dbs"};
  dbs.knob = "dbs_passes";
  all.push_back(std::move(dbs));
  return all;
}

}  // namespace

const std::vector<Method>& methods() {
  static const std::vector<Method> all = make_methods();
  return all;
}

const Method& find_method(const std::string& name) {
  for (const auto& m : methods()) {
    if (m.name == name) return m;
  }
  std::string known;
  for (const auto& m : methods()) known += (known.empty() ? "" : ", ") + m.name;
  throw Error(ErrorCode::kNotFound, "unknown method '" + name + "'; known methods: " + known +
                                        " (see 'phosphor list methods')");
}

InputStats check_input(const Frame<float>& linear, const LevelTable& levels) {
  if (linear.channels() != 1) {
    throw Error(ErrorCode::kInvalidInput, "quantizer input has " + std::to_string(linear.channels()) +
                                              " channels; convert to one intensity channel first");
  }
  InputStats stats;
  const float lo = static_cast<float>(levels.min_intensity());
  const float hi = static_cast<float>(levels.max_intensity());
  for (int y = 0; y < linear.height(); ++y) {
    const float* row = linear.row(y);
    for (int x = 0; x < linear.width(); ++x) {
      const float v = row[x];
      if (!std::isfinite(v)) {
        throw Error(ErrorCode::kInvalidInput,
                    "intensity at pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                        ") is NaN or infinite; fix the scene or image that produced it");
      }
      stats.below_min += v < lo;
      stats.above_max += v > hi;
    }
  }
  return stats;
}

LevelFrame quantize_channels(const Method& method, const Frame<float>& linear, const LevelTable& levels,
                             const Options& options, InputStats* stats) {
  return quantize_channels(method, linear, std::vector<LevelTable>(std::max(linear.channels(), 1), levels),
                           options, stats);
}

LevelFrame quantize_channels(const Method& method, const Frame<float>& linear,
                             const std::vector<LevelTable>& tables, const Options& options,
                             InputStats* stats) {
  const int channels = linear.channels();
  if (channels < 1) throw Error(ErrorCode::kInvalidInput, "quantizer input has no channels");
  if (tables.size() != static_cast<size_t>(channels)) {
    throw Error(ErrorCode::kInvalidInput, "quantizer input has " + std::to_string(channels) + " channels but " +
                                              std::to_string(tables.size()) + " level tables were given");
  }
  const int n = method.expand;
  LevelFrame out;
  for (int c = 0; c < channels; ++c) {
    Frame<float> plane(linear.width(), linear.height(), 1);
    for (int y = 0; y < linear.height(); ++y) {
      for (int x = 0; x < linear.width(); ++x) plane.at(x, y) = linear.at(x, y, c);
    }
    const LevelTable& levels = tables[c];
    const InputStats s = check_input(plane, levels);
    if (stats) {
      stats->below_min += s.below_min;
      stats->above_max += s.above_max;
    }
    Options per_channel = options;
    if (method.seeded) per_channel.seed = options.seed + 0x9e3779b97f4a7c15ULL * static_cast<uint64_t>(c);
    const LevelFrame q = method.run(plane, levels, per_channel);
    if (c == 0) out = LevelFrame(linear.width() * n, linear.height() * n, channels);
    for (int y = 0; y < q.height(); ++y) {
      for (int x = 0; x < q.width(); ++x) out.at(x, y, c) = q.at(x, y);
    }
  }
  return out;
}

}  // namespace phosphor::quantize
