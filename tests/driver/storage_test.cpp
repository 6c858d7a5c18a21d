// Storage modes: every level gets its own code and comes back exactly.
#include "driver/storage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "driver/display_spec.h"
#include "driver/encode.h"
#include "driver/error.h"

namespace phosphor {
namespace {

DisplaySpec spec_with(LevelTable levels, StorageMode mode, int bpp) {
  DisplaySpec d;
  d.name = "test";
  d.width = 8;
  d.height = 2;
  d.levels = std::move(levels);
  d.storage = mode;
  d.layout.bits_per_pixel = bpp;
  return d;
}

TEST(Storage, LevelNumberStoresK) {
  DisplaySpec d = spec_with(LevelTable::linear(16), StorageMode::kLevelNumber, 4);
  validate(d);
  for (int k = 0; k < 16; ++k) EXPECT_EQ(stored_value(d, k), static_cast<uint32_t>(k));
  EXPECT_DOUBLE_EQ(intensity_of_stored(d, 15), 1.0);
  EXPECT_THROW(intensity_of_stored(d, 16), Error) << "past the lookup table";
}

TEST(Storage, FixedPointIntensityIsTheRoundedFraction) {
  DisplaySpec d = spec_with(LevelTable::linear(4), StorageMode::kIntensity, 8);
  d.intensity = {IntensityFormat::kFixedPoint, 8};
  validate(d);
  EXPECT_EQ(stored_values(d), (std::vector<uint32_t>{0, 85, 170, 255}));
  EXPECT_DOUBLE_EQ(intensity_of_stored(d, 170), 170.0 / 255.0);
  EXPECT_THROW(level_of_stored(d, 84), Error);
}

TEST(Storage, Float32IntensityIsTheBitPattern) {
  DisplaySpec d = spec_with(LevelTable::logarithmic(4, 0.125), StorageMode::kIntensity, 32);
  d.intensity = {IntensityFormat::kFloat32, 32};
  validate(d);
  EXPECT_EQ(stored_value(d, 2), 0x3f000000u);  // 0.5f
  EXPECT_EQ(stored_value(d, 3), 0x3f800000u);  // 1.0f
  EXPECT_EQ(level_of_stored(d, 0x3e000000u), 0);  // 0.125f
  EXPECT_THROW(intensity_of_stored(d, 0x7fc00000u), Error) << "NaN is no intensity";
}

TEST(Storage, GridVoltageMatchesTheTextbookFourLevelExample) {
  // I_0 = 1/8, r = 2 on a γ = 2.5 CRT: V_k = I_k^0.4 = 0.435, 0.574, 0.758, 1 → 8-bit codes.
  DisplaySpec d = spec_with(LevelTable::logarithmic(4, 0.125), StorageMode::kGridVoltage, 8);
  d.grid = GridVoltage{2.5, 0.0, 8, 0.0};
  validate(d);
  EXPECT_EQ(stored_values(d), (std::vector<uint32_t>{111, 146, 193, 255}));
  EXPECT_NEAR(intensity_of_stored(d, 111), 0.125, 0.002) << "DAC rounding only";
  EXPECT_NEAR(grid_voltage_for(d.grid, 0.5), 0.757858, 1e-6);
}

TEST(Storage, GridVoltageHonoursCutoffAndGain) {
  GridVoltage g{2.0, 0.2, 10, 0.0};
  EXPECT_DOUBLE_EQ(grid_gain(g), 1.0 / (0.8 * 0.8));
  EXPECT_DOUBLE_EQ(intensity_for_voltage(g, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(intensity_for_voltage(g, 0.1), 0.0) << "below cut-off: beam off";
  EXPECT_NEAR(intensity_for_voltage(g, grid_voltage_for(g, 0.3)), 0.3, 1e-12);
  g.gain = 4.0;  // a·(V − V_0)^γ reaches 1 at V = 0.7
  EXPECT_NEAR(grid_voltage_for(g, 1.0), 0.7, 1e-12);
}

TEST(Storage, CollidingCodesAreRejectedNamingTheWidthThatWorks) {
  DisplaySpec d = spec_with(LevelTable::logarithmic(256, 0.01), StorageMode::kGridVoltage, 8);
  d.grid = GridVoltage{2.5, 0.0, 8, 0.0};
  try {
    validate(d);
    FAIL() << "8-bit DAC cannot separate 256 log levels";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("both store code"), std::string::npos) << m;
    EXPECT_NE(m.find("raise grid.dac_bits to at least"), std::string::npos) << m;
  }
  DisplaySpec f = spec_with(LevelTable::logarithmic(32, 0.02), StorageMode::kIntensity, 8);
  f.intensity = {IntensityFormat::kFixedPoint, 8};
  try {
    validate(f);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("raise intensity.bits"), std::string::npos) << e.what();
  }
}

TEST(Storage, BadParametersNameTheField) {
  DisplaySpec d = spec_with(LevelTable::linear(4), StorageMode::kGridVoltage, 8);
  d.grid.gamma = 5.0;
  EXPECT_THROW(validate(d), Error);
  d.grid.gamma = 2.2;
  d.grid.dac_bits = 12;
  try {
    validate(d);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("grid.dac_bits"), std::string::npos) << e.what();
  }
  DisplaySpec f = spec_with(LevelTable::linear(4), StorageMode::kIntensity, 8);
  f.intensity.format = IntensityFormat::kFloat32;
  EXPECT_THROW(validate(f), Error) << "float32 needs 32 bpp";
}

TEST(Storage, DescribeSaysWhatACodeMeans) {
  DisplaySpec d = spec_with(LevelTable::logarithmic(4, 0.125), StorageMode::kGridVoltage, 8);
  EXPECT_NE(describe_stored(d, 111).find("DAC code 111"), std::string::npos);
}

// The round-trip matrix: L in {2, 3, 4, 16, 32, 255, 256}, every storage mode, linear
// and logarithmic spacing, at the narrowest code width that validates and at a wide one.
struct ModeCase {
  StorageMode mode;
  IntensityFormat format;
};

int bpp_for(int bits) {
  for (int b : {1, 2, 4, 8, 16, 32}) {
    if (b >= bits) return b;
  }
  return 32;
}

TEST(Storage, EveryModeRoundTripsEveryLevelCount) {
  const ModeCase modes[] = {{StorageMode::kLevelNumber, IntensityFormat::kFixedPoint},
                            {StorageMode::kIntensity, IntensityFormat::kFixedPoint},
                            {StorageMode::kIntensity, IntensityFormat::kFloat32},
                            {StorageMode::kGridVoltage, IntensityFormat::kFixedPoint}};
  int checked = 0;
  for (int L : {2, 3, 4, 16, 32, 255, 256}) {
    for (bool log : {false, true}) {
      const LevelTable table = log ? LevelTable::logarithmic(L, 0.005) : LevelTable::linear(L);
      for (const ModeCase& m : modes) {
        // Narrowest width that validates, then the widest of the mode.
        std::vector<int> widths;
        const int max_bits = m.mode == StorageMode::kGridVoltage ? 16 : 32;
        if (m.mode == StorageMode::kLevelNumber || m.format == IntensityFormat::kFloat32) {
          widths = {0};
        } else {
          for (int b = 1; b <= max_bits; ++b) {
            DisplaySpec probe = spec_with(table, m.mode, bpp_for(b));
            probe.intensity = {m.format, b};
            probe.grid = GridVoltage{2.5, 0.05, b, 0.0};
            try {
              validate(probe);
              widths = {b, max_bits};
              break;
            } catch (const Error&) {
            }
          }
        }
        ASSERT_FALSE(widths.empty()) << "no width works for L=" << L;
        for (int b : widths) {
          const int bits = b ? b : (m.format == IntensityFormat::kFloat32 ? 32 : 8);
          DisplaySpec d = spec_with(table, m.mode, bpp_for(bits));
          d.intensity = {m.format, m.format == IntensityFormat::kFloat32 ? 32 : bits};
          d.grid = GridVoltage{2.5, 0.05, std::min(bits, 16), 0.0};
          validate(d);
          const std::vector<uint32_t> codes = stored_values(d);
          for (int k = 0; k < L; ++k) {
            ASSERT_EQ(level_of_stored(d, codes[k]), k) << to_string(m.mode) << " L=" << L << " bits=" << bits;
            ASSERT_EQ(nearest_level_of_stored(d, codes[k]), k) << to_string(m.mode) << " L=" << L;
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 4000);
}

}  // namespace
}  // namespace phosphor
