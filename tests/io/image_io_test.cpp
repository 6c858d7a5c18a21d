#include "io/image_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "driver/error.h"
#include "io/srgb.h"

namespace phosphor {
namespace {

namespace fs = std::filesystem;

class ImageIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("phosphor_io_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const char* name) const { return (dir_ / name).string(); }
  void write_bytes(const char* name, const std::string& bytes) const {
    std::ofstream(path(name), std::ios::binary) << bytes;
  }
  fs::path dir_;
};

TEST_F(ImageIo, PfmRoundTripsGreyAndColourBitExactly) {
  Frame<float> grey(5, 3, 1);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) grey.at(x, y) = x * 0.125f + y * 10.0f;
  write_pfm(path("g.pfm"), grey);
  EXPECT_EQ(read_pfm(path("g.pfm")), grey);

  Frame<float> rgb(2, 2, 3);
  for (size_t i = 0; i < rgb.samples().size(); ++i) rgb.samples()[i] = 1.0f / (1 + i);
  write_pfm(path("c.pfm"), rgb);
  EXPECT_EQ(read_pfm(path("c.pfm")), rgb);
}

TEST_F(ImageIo, PfmStoresRowsBottomUp) {
  Frame<float> f(1, 2, 1);
  f.at(0, 0) = 1.0f;  // top row
  f.at(0, 1) = 2.0f;
  write_pfm(path("o.pfm"), f);
  std::ifstream in(path("o.pfm"), std::ios::binary);
  std::string magic, dims, scale;
  std::getline(in, magic);
  std::getline(in, dims);
  std::getline(in, scale);
  EXPECT_EQ(magic, "Pf");
  EXPECT_EQ(dims, "1 2");
  EXPECT_EQ(scale, "-1.0");
  float first;
  in.read(reinterpret_cast<char*>(&first), 4);
  EXPECT_EQ(first, 2.0f);  // bottom row first
}

TEST_F(ImageIo, PgmRoundTripsEightAndSixteenBit) {
  Frame<uint8_t> f(4, 2, 1);
  for (size_t i = 0; i < f.samples().size(); ++i) f.samples()[i] = static_cast<uint8_t>(i % 4);
  write_pgm(path("l.pgm"), f, 3);
  const RawImage back = read_pnm(path("l.pgm"));
  EXPECT_EQ(back.maxval, 3);
  for (size_t i = 0; i < f.samples().size(); ++i) EXPECT_EQ(back.samples.samples()[i], f.samples()[i]);

  Frame<uint16_t> w(3, 1, 1);
  w.samples() = {0, 1000, 65535};
  write_pgm(path("w.pgm"), w, 65535);
  EXPECT_EQ(read_pnm(path("w.pgm")).samples, w);
}

TEST_F(ImageIo, PngRoundTripsGreyAndRgb) {
  Frame<uint8_t> g(3, 2, 1);
  g.samples() = {0, 50, 100, 150, 200, 255};
  write_png(path("g.png"), g);
  const RawImage back = read_png(path("g.png"));
  EXPECT_EQ(back.maxval, 255);
  ASSERT_EQ(back.samples.channels(), 1);
  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(back.samples.samples()[i], g.samples()[i]);

  Frame<uint8_t> c(1, 1, 3);
  c.samples() = {10, 20, 30};
  write_png(path("c.png"), c);
  const RawImage cb = read_png(path("c.png"));
  ASSERT_EQ(cb.samples.channels(), 3);
  EXPECT_EQ(cb.samples.samples()[2], 30);
}

TEST_F(ImageIo, LoadLinearDecodesSrgbAtTheEdge) {
  Frame<uint8_t> g(2, 1, 1);
  g.samples() = {128, 255};
  write_png(path("s.png"), g);
  const Frame<float> lin = load_linear_image(path("s.png"), false, true);
  EXPECT_NEAR(lin.at(0, 0), srgb_to_linear(128 / 255.0), 1e-6);
  EXPECT_NEAR(lin.at(0, 0), 0.2158605, 1e-6);
  EXPECT_FLOAT_EQ(lin.at(1, 0), 1.0f);
  const Frame<float> raw = load_linear_image(path("s.png"), true, true);
  EXPECT_NEAR(raw.at(0, 0), 128 / 255.0, 1e-6);
}

TEST_F(ImageIo, BadFilesGiveErrorsNamingTheFile) {
  write_bytes("trunc.pgm", "P5\n4 4\n255\nab");
  write_bytes("magic.pgm", "P2\n1 1\n255\n0");
  write_bytes("huge.pgm", "P5\n100000 100000\n255\n");
  write_bytes("bad.png", "\x89PNG\r\n\x1a\nnot really");
  write_bytes("nan.pfm", std::string("Pf\n1 1\n-1.0\n") + std::string("\x00\x00\xc0\x7f", 4));
  for (const char* name : {"trunc.pgm", "magic.pgm", "huge.pgm", "bad.png", "nan.pfm", "missing.pgm",
                           "what.tiff"}) {
    try {
      load_linear_image(path(name), false, true);
      ADD_FAILURE() << name << " loaded";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

TEST_F(ImageIo, WritingIntoAMissingFolderFails) {
  EXPECT_THROW(write_pgm(path("no/such/dir/x.pgm"), Frame<uint8_t>(1, 1, 1), 1), Error);
  EXPECT_THROW(write_png(path("no/such/dir/x.png"), Frame<uint8_t>(1, 1, 1)), Error);
}

}  // namespace
}  // namespace phosphor
