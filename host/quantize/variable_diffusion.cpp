#include "host/quantize/variable_diffusion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "host/quantize/level_map.h"
#include "host/quantize/random_dither.h"

namespace phosphor::quantize {

namespace {

// Ostromoukhov 2001, Table 1: {right, down-left, down, sum} for tones 0..127; tones
// 128..255 mirror them (tone t uses entry 255 - t).
constexpr int kOstromoukhov[128][4] = {
    {13, 0, 5, 18}, {13, 0, 5, 18}, {21, 0, 10, 31}, {7, 0, 4, 11},
    {8, 0, 5, 13}, {47, 3, 28, 78}, {23, 3, 13, 39}, {15, 3, 8, 26},
    {22, 6, 11, 39}, {43, 15, 20, 78}, {7, 3, 3, 13}, {501, 224, 211, 936},
    {249, 116, 103, 468}, {165, 80, 67, 312}, {123, 62, 49, 234}, {489, 256, 191, 936},
    {81, 44, 31, 156}, {483, 272, 181, 936}, {60, 35, 22, 117}, {53, 32, 19, 104},
    {237, 148, 83, 468}, {471, 304, 161, 936}, {3, 2, 1, 6}, {481, 314, 185, 980},
    {354, 226, 155, 735}, {1389, 866, 685, 2940}, {227, 138, 125, 490}, {267, 158, 163, 588},
    {327, 188, 220, 735}, {61, 34, 45, 140}, {627, 338, 505, 1470}, {1227, 638, 1075, 2940},
    {20, 10, 19, 49}, {1937, 1000, 1767, 4704}, {977, 520, 855, 2352}, {657, 360, 551, 1568},
    {71, 40, 57, 168}, {2005, 1160, 1539, 4704}, {337, 200, 247, 784}, {2039, 1240, 1425, 4704},
    {257, 160, 171, 588}, {691, 440, 437, 1568}, {1045, 680, 627, 2352}, {301, 200, 171, 672},
    {177, 120, 95, 392}, {2141, 1480, 1083, 4704}, {1079, 760, 513, 2352}, {725, 520, 323, 1568},
    {137, 100, 57, 294}, {2209, 1640, 855, 4704}, {53, 40, 19, 112}, {2243, 1720, 741, 4704},
    {565, 440, 171, 1176}, {759, 600, 209, 1568}, {1147, 920, 285, 2352}, {2311, 1880, 513, 4704},
    {97, 80, 19, 196}, {335, 280, 57, 672}, {1181, 1000, 171, 2352}, {793, 680, 95, 1568},
    {599, 520, 57, 1176}, {2413, 2120, 171, 4704}, {405, 360, 19, 784}, {2447, 2200, 57, 4704},
    {11, 10, 0, 21}, {158, 151, 3, 312}, {178, 179, 7, 364}, {1030, 1091, 63, 2184},
    {248, 277, 21, 546}, {318, 375, 35, 728}, {458, 571, 63, 1092}, {878, 1159, 147, 2184},
    {5, 7, 1, 13}, {172, 181, 37, 390}, {97, 76, 22, 195}, {72, 41, 17, 130},
    {119, 47, 29, 195}, {4, 1, 1, 6}, {4, 1, 1, 6}, {4, 1, 1, 6},
    {4, 1, 1, 6}, {4, 1, 1, 6}, {4, 1, 1, 6}, {4, 1, 1, 6},
    {4, 1, 1, 6}, {4, 1, 1, 6}, {65, 18, 17, 100}, {95, 29, 26, 150},
    {185, 62, 53, 300}, {30, 11, 9, 50}, {35, 14, 11, 60}, {85, 37, 28, 150},
    {55, 26, 19, 100}, {80, 41, 29, 150}, {155, 86, 59, 300}, {5, 3, 2, 10},
    {5, 3, 2, 10}, {5, 3, 2, 10}, {5, 3, 2, 10}, {5, 3, 2, 10},
    {5, 3, 2, 10}, {5, 3, 2, 10}, {5, 3, 2, 10}, {5, 3, 2, 10},
    {5, 3, 2, 10}, {5, 3, 2, 10}, {5, 3, 2, 10}, {5, 3, 2, 10},
    {305, 176, 119, 600}, {155, 86, 59, 300}, {105, 56, 39, 200}, {80, 41, 29, 150},
    {65, 32, 23, 120}, {55, 26, 19, 100}, {335, 152, 113, 600}, {85, 37, 28, 150},
    {115, 48, 37, 200}, {35, 14, 11, 60}, {355, 136, 109, 600}, {30, 11, 9, 50},
    {365, 128, 107, 600}, {185, 62, 53, 300}, {25, 8, 7, 40}, {95, 29, 26, 150},
    {385, 112, 103, 600}, {65, 18, 17, 100}, {395, 104, 101, 600}, {4, 1, 1, 6},
};

// Zhou & Fang 2003: coefficients {right, down-left, down} at key tones (their Table 1, in
// the authors' integer form), linearly interpolated between keys after normalising.
struct Key {
  int tone;
  double right, down_left, down;
};
constexpr Key kZhouFangKeys[] = {
    {0, 13, 0, 5},                     {1, 1300249, 0, 499250},          {2, 214114, 287, 99357},
    {3, 351854, 0, 199965},            {4, 801100, 0, 490999},           {10, 704075, 297466, 303694},
    {22, 46613, 31917, 21469},         {32, 47482, 30617, 21900},        {44, 43024, 42131, 14826},
    {64, 36411, 43219, 20369},         {72, 38477, 53843, 7678},         {77, 40503, 51547, 7948},
    {85, 35865, 34108, 30026},         {95, 34117, 36899, 28983},        {102, 35132, 36059, 28807},
    {107, 16477, 18810, 14712},        {112, 33360, 37954, 28685},       {127, 35269, 36066, 28664},
};
// Threshold modulation strength at key tones (mirrored above 127), interpolated.
constexpr std::array<std::pair<int, double>, 10> kZhouFangStrength = {{
    {0, 0.00}, {44, 0.34}, {64, 0.50}, {80, 1.00}, {85, 1.00}, {95, 0.17}, {102, 0.50}, {107, 0.70}, {112, 0.79}, {127, 1.00},
}};

int mirror(int tone) {
  tone = std::clamp(tone, 0, 255);
  return tone > 127 ? 255 - tone : tone;
}

struct Tables {
  std::array<VariableWeights, 256> ostromoukhov, zhou_fang;
  std::array<float, 256> strength;
  Tables() {
    for (int t = 0; t < 256; ++t) {
      const int* o = kOstromoukhov[mirror(t)];
      ostromoukhov[t] = {static_cast<float>(o[0]) / o[3], static_cast<float>(o[1]) / o[3],
                         static_cast<float>(o[2]) / o[3]};
      const int m = mirror(t);
      size_t i = 0;
      while (i + 2 < std::size(kZhouFangKeys) && kZhouFangKeys[i + 1].tone <= m) ++i;
      const Key& a = kZhouFangKeys[i];
      const Key& b = kZhouFangKeys[std::min(i + 1, std::size(kZhouFangKeys) - 1)];
      const double s = b.tone == a.tone ? 0.0 : std::clamp(double(m - a.tone) / (b.tone - a.tone), 0.0, 1.0);
      const double sa = a.right + a.down_left + a.down, sb = b.right + b.down_left + b.down;
      auto mix = [&](double va, double vb) { return static_cast<float>((1 - s) * va / sa + s * vb / sb); };
      zhou_fang[t] = {mix(a.right, b.right), mix(a.down_left, b.down_left), mix(a.down, b.down)};
      size_t j = 0;
      while (j + 2 < kZhouFangStrength.size() && kZhouFangStrength[j + 1].first <= m) ++j;
      const auto& ka = kZhouFangStrength[j];
      const auto& kb = kZhouFangStrength[j + 1];
      const double u = std::clamp(double(m - ka.first) / (kb.first - ka.first), 0.0, 1.0);
      strength[t] = static_cast<float>((1 - u) * ka.second + u * kb.second);
    }
  }
};

const Tables& tables() {
  static const Tables t;
  return t;
}

}  // namespace

VariableWeights variable_weights(VariableDiffusion method, int tone) {
  const Tables& t = tables();
  return method == VariableDiffusion::kOstromoukhov ? t.ostromoukhov[std::clamp(tone, 0, 255)]
                                                    : t.zhou_fang[std::clamp(tone, 0, 255)];
}

float zhou_fang_strength(int tone) { return tables().strength[std::clamp(tone, 0, 255)]; }

LevelFrame variable_diffusion(const Frame<float>& linear, const LevelTable& levels, VariableDiffusion method,
                              uint64_t seed) {
  const int w = linear.width(), h = linear.height();
  LevelFrame out(w, h, 1);
  if (w == 0 || h == 0) return out;
  const LevelMap map(levels);
  const Tables& t = tables();
  const auto& weights = method == VariableDiffusion::kOstromoukhov ? t.ostromoukhov : t.zhou_fang;
  const bool modulate = method == VariableDiffusion::kZhouFang;
  const int top = levels.levels() - 1;
  // Error for the current row (index x + 1) and the next one; one pixel of margin each
  // side, folded back at the ends so no error leaves through the sides.
  std::vector<float> here(w + 2, 0.0f), below(w + 2, 0.0f);
  for (int y = 0; y < h; ++y) {
    const int dir = (y & 1) ? -1 : 1;
    const float* src = linear.row(y);
    uint8_t* dst = out.row(y);
    std::fill(below.begin(), below.end(), 0.0f);
    for (int p = 0; p < w; ++p) {
      const int x = dir > 0 ? p : w - 1 - p;
      int k;
      float f;
      map.bracket(src[x], k, f);  // the input's tone decides the weights
      const int tone = static_cast<int>(f * 255.0f + 0.5f);
      const float u = std::clamp(src[x], map.min_intensity(), map.max_intensity()) + here[x + 1];
      // The decision, within the bracket of the corrected value u.
      int level;
      if (u <= map.min_intensity()) {
        level = 0;
      } else if (u >= map.max_intensity()) {
        level = top;
      } else {
        int ku;
        float fu;
        map.bracket(u, ku, fu);
        float threshold = 0.5f;
        if (modulate) threshold += 0.5f * pixel_uniform(seed, x, y) * t.strength[tone];
        level = ku + (fu >= threshold ? 1 : 0);
      }
      dst[x] = static_cast<uint8_t>(level);
      const float e = u - map.intensity(level);
      // A tap that would leave the image gives its share to the others in proportion, so
      // the error stays next to where it arose and no edge pixel collects a pile of it.
      VariableWeights wt = weights[tone];
      const bool last_in_row = p == w - 1, first_in_row = p == 0, last_row = y == h - 1;
      if (last_in_row) wt.right = 0;
      if (first_in_row) wt.down_left = 0;
      if (last_row) wt.down_left = wt.down = 0;
      const float total = wt.right + wt.down_left + wt.down;
      if (total > 0) {
        const float scale = e / total;
        here[x + 1 + dir] += scale * wt.right;
        below[x + 1 - dir] += scale * wt.down_left;
        below[x + 1] += scale * wt.down;
      }
    }
    std::swap(here, below);
  }
  return out;
}

}  // namespace phosphor::quantize
