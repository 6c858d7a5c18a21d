#include "io/image_io.h"

#include <png.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>

#include "io/srgb.h"

namespace phosphor {

namespace {

std::string ext_of(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return "";
  std::string e = path.substr(dot + 1);
  for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

[[noreturn]] void fail(ErrorCode code, const std::string& path, const std::string& what) {
  throw Error(code, path + ": " + what);
}

std::ofstream open_out(const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    fail(ErrorCode::kIo, path,
         std::string("cannot open for writing (") + std::strerror(errno) +
             "); check that the folder exists and is writable");
  }
  return out;
}

void finish(std::ofstream& out, const std::string& path) {
  out.flush();
  if (!out) fail(ErrorCode::kIo, path, "write failed (disk full?)");
}

std::ifstream open_in(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    fail(ErrorCode::kIo, path,
         std::string("cannot open for reading (") + std::strerror(errno) + "); check the path");
  }
  return in;
}

// Reads one whitespace-separated header token, skipping '#' comments (netpbm rules).
std::string header_token(std::istream& in, const std::string& path) {
  std::string tok;
  int c;
  while ((c = in.get()) != EOF) {
    if (c == '#') {
      while ((c = in.get()) != EOF && c != '\n') {}
      continue;
    }
    if (std::isspace(c)) {
      if (!tok.empty()) return tok;
      continue;
    }
    tok.push_back(static_cast<char>(c));
    if (tok.size() > 32) fail(ErrorCode::kInvalidInput, path, "header token too long: not a netpbm/PFM file");
  }
  if (tok.empty()) fail(ErrorCode::kInvalidInput, path, "truncated header");
  return tok;
}

long header_int(std::istream& in, const std::string& path, const char* field, long lo, long hi) {
  const std::string tok = header_token(in, path);
  char* end = nullptr;
  const long v = std::strtol(tok.c_str(), &end, 10);
  if (*end != '\0' || v < lo || v > hi) {
    fail(ErrorCode::kInvalidInput, path,
         std::string("header ") + field + " '" + tok + "' is not a whole number in " +
             std::to_string(lo) + ".." + std::to_string(hi));
  }
  return v;
}

// A header may claim up to 16384×16384 pixels in a file of a few bytes: the bytes left in
// the file are checked against the claim before the frame is allocated (a 20-byte PGM
// claiming 16384×16384×16 bit made the reader allocate and fill 1 GiB twice).
void check_data_size(std::istream& in, const std::string& path, size_t needed, const char* format) {
  const auto here = in.tellg();
  in.seekg(0, std::ios::end);
  const auto end = in.tellg();
  in.seekg(here);
  if (here < 0 || end < here || static_cast<size_t>(end - here) < needed) {
    fail(ErrorCode::kInvalidInput, path,
         std::string("truncated ") + format + " data: the header needs " + std::to_string(needed) +
             " bytes of samples, the file holds " + std::to_string(end >= here ? static_cast<long>(end - here) : 0L));
  }
}

}  // namespace

// ---- PFM ------------------------------------------------------------------------------

void write_pfm(const std::string& path, const Frame<float>& frame) {
  if (frame.channels() != 1 && frame.channels() != 3) {
    fail(ErrorCode::kInvalidInput, path, "PFM holds 1 or 3 channels, frame has " +
                                             std::to_string(frame.channels()));
  }
  auto out = open_out(path);
  // Negative scale marks little-endian samples.
  out << (frame.channels() == 1 ? "Pf" : "PF") << "\n"
      << frame.width() << " " << frame.height() << "\n-1.0\n";
  const size_t row_len = static_cast<size_t>(frame.width()) * frame.channels();
  std::vector<float> row(row_len);
  for (int y = frame.height() - 1; y >= 0; --y) {  // PFM stores rows bottom-up
    std::memcpy(row.data(), frame.row(y), row_len * sizeof(float));
    if constexpr (std::endian::native == std::endian::big) {
      for (auto& v : row) {
        uint32_t u;
        std::memcpy(&u, &v, 4);
        u = __builtin_bswap32(u);
        std::memcpy(&v, &u, 4);
      }
    }
    out.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(row_len * 4));
  }
  finish(out, path);
}

Frame<float> read_pfm(const std::string& path) {
  auto in = open_in(path);
  const std::string magic = header_token(in, path);
  int channels;
  if (magic == "Pf") channels = 1;
  else if (magic == "PF") channels = 3;
  else fail(ErrorCode::kInvalidInput, path, "not a PFM file (magic '" + magic + "', want Pf or PF)");
  const long w = header_int(in, path, "width", 1, kMaxFrameWidth);
  const long h = header_int(in, path, "height", 1, kMaxFrameHeight);
  const std::string scale_tok = header_token(in, path);
  char* end = nullptr;
  const double scale = std::strtod(scale_tok.c_str(), &end);
  if (*end != '\0' || !std::isfinite(scale) || scale == 0.0) {
    fail(ErrorCode::kInvalidInput, path, "PFM scale '" + scale_tok + "' must be a non-zero number");
  }
  const bool little = scale < 0;
  check_data_size(in, path, static_cast<size_t>(w) * h * channels * 4, "PFM");
  Frame<float> frame(static_cast<int>(w), static_cast<int>(h), channels);
  const size_t row_len = static_cast<size_t>(w) * channels;
  for (long y = h - 1; y >= 0; --y) {
    float* row = frame.row(static_cast<int>(y));
    in.read(reinterpret_cast<char*>(row), static_cast<std::streamsize>(row_len * 4));
    if (static_cast<size_t>(in.gcount()) != row_len * 4) {
      fail(ErrorCode::kInvalidInput, path, "truncated PFM data (file shorter than its header says)");
    }
    if (little != (std::endian::native == std::endian::little)) {
      for (size_t i = 0; i < row_len; ++i) {
        uint32_t u;
        std::memcpy(&u, &row[i], 4);
        u = __builtin_bswap32(u);
        std::memcpy(&row[i], &u, 4);
      }
    }
  }
  return frame;
}

// ---- netpbm ---------------------------------------------------------------------------

void write_pnm(const std::string& path, const Frame<uint16_t>& frame, int maxval) {
  if (frame.channels() != 1 && frame.channels() != 3) {
    fail(ErrorCode::kInvalidInput, path, "netpbm holds one (PGM) or three (PPM) channels");
  }
  if (maxval < 1 || maxval > 65535) fail(ErrorCode::kInvalidInput, path, "PGM maxval must be 1..65535");
  for (uint16_t v : frame.samples()) {
    if (v > maxval) {
      fail(ErrorCode::kInternal, path, "sample " + std::to_string(v) + " exceeds maxval " +
                                           std::to_string(maxval));
    }
  }
  auto out = open_out(path);
  out << (frame.channels() == 1 ? "P5\n" : "P6\n") << frame.width() << " " << frame.height() << "\n" << maxval << "\n";
  if (maxval < 256) {
    std::vector<char> bytes(frame.samples().begin(), frame.samples().end());
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  } else {
    std::vector<char> bytes;
    bytes.reserve(frame.samples().size() * 2);
    for (uint16_t v : frame.samples()) {  // 16-bit netpbm samples are big-endian
      bytes.push_back(static_cast<char>(v >> 8));
      bytes.push_back(static_cast<char>(v & 0xff));
    }
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  finish(out, path);
}

void write_pnm(const std::string& path, const Frame<uint8_t>& frame, int maxval) {
  Frame<uint16_t> wide(frame.width(), frame.height(), frame.channels());
  std::copy(frame.samples().begin(), frame.samples().end(), wide.samples().begin());
  write_pnm(path, wide, maxval);
}

void write_pgm(const std::string& path, const Frame<uint16_t>& frame, int maxval) {
  if (frame.channels() != 1) fail(ErrorCode::kInvalidInput, path, "PGM holds one channel");
  write_pnm(path, frame, maxval);
}

void write_pgm(const std::string& path, const Frame<uint8_t>& frame, int maxval) {
  if (frame.channels() != 1) fail(ErrorCode::kInvalidInput, path, "PGM holds one channel");
  write_pnm(path, frame, maxval);
}

RawImage read_pnm(const std::string& path) {
  auto in = open_in(path);
  const std::string magic = header_token(in, path);
  int channels;
  if (magic == "P5") channels = 1;
  else if (magic == "P6") channels = 3;
  else fail(ErrorCode::kInvalidInput, path, "not a binary PGM/PPM (magic '" + magic + "', want P5 or P6)");
  const long w = header_int(in, path, "width", 1, kMaxFrameWidth);
  const long h = header_int(in, path, "height", 1, kMaxFrameHeight);
  const long maxval = header_int(in, path, "maxval", 1, 65535);
  check_data_size(in, path, static_cast<size_t>(w) * h * channels * (maxval < 256 ? 1 : 2), "netpbm");
  RawImage img{Frame<uint16_t>(static_cast<int>(w), static_cast<int>(h), channels),
               static_cast<int>(maxval)};
  const size_t n = img.samples.samples().size();
  const size_t bytes_per = maxval < 256 ? 1 : 2;
  std::vector<unsigned char> raw(n * bytes_per);
  in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size()));
  if (static_cast<size_t>(in.gcount()) != raw.size()) {
    fail(ErrorCode::kInvalidInput, path, "truncated netpbm data (file shorter than its header says)");
  }
  auto& s = img.samples.samples();
  for (size_t i = 0; i < n; ++i) {
    s[i] = bytes_per == 1 ? raw[i] : static_cast<uint16_t>((raw[2 * i] << 8) | raw[2 * i + 1]);
    if (s[i] > maxval) {
      fail(ErrorCode::kInvalidInput, path, "sample " + std::to_string(s[i]) + " exceeds maxval " +
                                               std::to_string(maxval));
    }
  }
  return img;
}

// ---- PNG ------------------------------------------------------------------------------

namespace {
struct PngError {
  std::string message;
};

void png_error_fn(png_structp png, png_const_charp msg) {
  auto* err = static_cast<PngError*>(png_get_error_ptr(png));
  err->message = msg ? msg : "unknown libpng error";
  png_longjmp(png, 1);
}
void png_warning_fn(png_structp, png_const_charp) {}

struct FileCloser {
  void operator()(FILE* f) const { if (f) std::fclose(f); }
};
using FilePtr = std::unique_ptr<FILE, FileCloser>;
}  // namespace

// libpng reports errors by longjmp; these wrappers hold no C++ objects with destructors
// in the frame that calls setjmp, so the jump is safe. Each returns false on a libpng error.
bool png_write_rows_safe(png_structp png, png_infop info, FILE* f, int width, int height,
                         int channels, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, f);
  png_set_IHDR(png, info, width, height, 8, channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  png_write_rows(png, rows, height);
  png_write_end(png, info);
  return true;
}

struct PngHeader {
  png_uint_32 width = 0, height = 0;
  int channels = 0, depth = 0;
  size_t rowbytes = 0;
};

bool png_read_header_safe(png_structp png, png_infop info, FILE* f, PngHeader* h) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_user_limits(png, kMaxFrameWidth, kMaxFrameHeight);
  png_set_chunk_malloc_max(png, 64u << 20);
  // Ancillary chunks phosphor never reads (ICC profiles, text, palettes, Exif) are skipped
  // unparsed: their decompression is libpng's largest attack surface on hostile files.
  static const png_byte kIgnoredChunks[] = "iCCP\0tEXt\0zTXt\0iTXt\0sPLT\0eXIf\0";
  png_set_keep_unknown_chunks(png, PNG_HANDLE_CHUNK_NEVER, kIgnoredChunks, 6);
  png_init_io(png, f);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  const int depth = png_get_bit_depth(png, info);
  const int color = png_get_color_type(png, info);
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (depth == 16) png_set_swap(png);  // host-order 16-bit samples
  png_read_update_info(png, info);
  h->width = png_get_image_width(png, info);
  h->height = png_get_image_height(png, info);
  h->channels = png_get_channels(png, info);
  h->depth = png_get_bit_depth(png, info);
  h->rowbytes = png_get_rowbytes(png, info);
  return true;
}

bool png_read_rows_safe(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

void write_png(const std::string& path, const Frame<uint8_t>& frame) {
  if (frame.channels() != 1 && frame.channels() != 3) {
    fail(ErrorCode::kInvalidInput, path, "PNG writer takes 1 or 3 channels");
  }
  FilePtr f(std::fopen(path.c_str(), "wb"));
  if (!f) {
    fail(ErrorCode::kIo, path, std::string("cannot open for writing (") + std::strerror(errno) +
                                   "); check that the folder exists and is writable");
  }
  PngError err;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, png_error_fn, png_warning_fn);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    fail(ErrorCode::kInternal, path, "libpng could not allocate a writer");
  }
  std::vector<png_bytep> rows(frame.height());
  for (int y = 0; y < frame.height(); ++y) rows[y] = const_cast<png_bytep>(frame.row(y));
  const bool ok = png_write_rows_safe(png, info, f.get(), frame.width(), frame.height(),
                                      frame.channels(), rows.data());
  png_destroy_write_struct(&png, &info);
  if (!ok) fail(ErrorCode::kIo, path, "PNG write failed: " + err.message);
  if (std::fflush(f.get()) != 0) fail(ErrorCode::kIo, path, "write failed (disk full?)");
}

RawImage read_png(const std::string& path) {
  FilePtr f(std::fopen(path.c_str(), "rb"));
  if (!f) {
    fail(ErrorCode::kIo, path, std::string("cannot open for reading (") + std::strerror(errno) +
                                   "); check the path");
  }
  unsigned char sig[8];
  if (std::fread(sig, 1, 8, f.get()) != 8 || png_sig_cmp(sig, 0, 8) != 0) {
    fail(ErrorCode::kInvalidInput, path, "not a PNG file (bad signature)");
  }
  PngError err;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &err, png_error_fn, png_warning_fn);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, &info, nullptr);
    fail(ErrorCode::kInternal, path, "libpng could not allocate a reader");
  }
  PngHeader h;
  if (!png_read_header_safe(png, info, f.get(), &h)) {
    png_destroy_read_struct(&png, &info, nullptr);
    fail(ErrorCode::kInvalidInput, path, "corrupt or oversized PNG: " + err.message);
  }
  try {
    check_frame_size(static_cast<int>(h.width), static_cast<int>(h.height), h.channels, path);
  } catch (...) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw;
  }
  // Deflate expands at most 1032:1, so a file this short cannot hold the rows its header
  // claims: refuse before allocating them (a few hundred bytes claiming 16384 rows of
  // 16-bit RGBA would otherwise ask for 2 GiB).
  const long here = std::ftell(f.get());
  std::fseek(f.get(), 0, SEEK_END);
  const long file_bytes = std::ftell(f.get());
  std::fseek(f.get(), here, SEEK_SET);  // libpng reads on from where the header ended
  const uint64_t raw_bytes = static_cast<uint64_t>(h.rowbytes + 1) * h.height;
  if (file_bytes >= 0 && raw_bytes > static_cast<uint64_t>(file_bytes) * 1032 + 4096) {
    png_destroy_read_struct(&png, &info, nullptr);
    fail(ErrorCode::kInvalidInput, path,
         "truncated PNG: " + std::to_string(h.width) + "x" + std::to_string(h.height) + " needs " +
             std::to_string(raw_bytes) + " bytes of rows, more than a " + std::to_string(file_bytes) +
             "-byte file can hold");
  }
  std::vector<unsigned char> pixels(h.rowbytes * h.height);
  std::vector<png_bytep> rows(h.height);
  for (png_uint_32 y = 0; y < h.height; ++y) rows[y] = pixels.data() + y * h.rowbytes;
  const bool ok = png_read_rows_safe(png, rows.data());
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) fail(ErrorCode::kInvalidInput, path, "corrupt PNG: " + err.message);

  RawImage img{Frame<uint16_t>(static_cast<int>(h.width), static_cast<int>(h.height), h.channels),
               h.depth == 16 ? 65535 : 255};
  auto& s = img.samples.samples();
  for (size_t i = 0; i < s.size(); ++i) {
    if (h.depth == 16) {
      uint16_t v;
      std::memcpy(&v, pixels.data() + 2 * i, 2);
      s[i] = v;
    } else {
      s[i] = pixels[i];
    }
  }
  return img;
}

// ---- linear loading -------------------------------------------------------------------

Frame<float> load_linear_image(const std::string& path, bool linear_input, bool want_grey) {
  const std::string ext = ext_of(path);
  Frame<float> linear;
  int colour_channels;
  bool has_alpha;
  if (ext == "pfm") {
    linear = read_pfm(path);
    for (float v : linear.samples()) {
      if (!std::isfinite(v) || v < 0.0f) {
        fail(ErrorCode::kInvalidInput, path,
             "PFM holds a negative, NaN or infinite intensity; intensities must be finite and >= 0");
      }
    }
    colour_channels = linear.channels();
    has_alpha = false;
  } else {
    RawImage raw;
    if (ext == "png") raw = read_png(path);
    else if (ext == "pgm" || ext == "ppm" || ext == "pnm") raw = read_pnm(path);
    else fail(ErrorCode::kInvalidInput, path, "unknown image type '." + ext + "'; use .png, .pgm, .ppm or .pfm");
    const int ch = raw.samples.channels();
    has_alpha = ch == 2 || ch == 4;
    colour_channels = has_alpha ? ch - 1 : ch;
    linear = Frame<float>(raw.samples.width(), raw.samples.height(), ch);
    // A table per code: 65536 entries at most, far cheaper than pow per sample.
    std::vector<float> lut(static_cast<size_t>(raw.maxval) + 1);
    for (int v = 0; v <= raw.maxval; ++v) {
      const double code = static_cast<double>(v) / raw.maxval;
      lut[v] = static_cast<float>(linear_input ? code : srgb_to_linear(code));
    }
    const auto& src = raw.samples.samples();
    auto& dst = linear.samples();
    for (size_t i = 0; i < src.size(); ++i) {
      const bool alpha = has_alpha && (i % ch) == static_cast<size_t>(ch - 1);
      dst[i] = alpha ? static_cast<float>(src[i]) / raw.maxval : lut[src[i]];
    }
  }
  const int ch = linear.channels();
  const bool to_grey = want_grey && colour_channels == 3;
  const int out_ch = to_grey ? 1 : colour_channels;
  if (!has_alpha && !to_grey) return linear;
  Frame<float> out(linear.width(), linear.height(), out_ch);
  for (int y = 0; y < linear.height(); ++y) {
    for (int x = 0; x < linear.width(); ++x) {
      const float a = has_alpha ? linear.at(x, y, ch - 1) : 1.0f;
      if (to_grey) {
        out.at(x, y) = a * (0.2126f * linear.at(x, y, 0) + 0.7152f * linear.at(x, y, 1) +
                            0.0722f * linear.at(x, y, 2));
      } else {
        for (int c = 0; c < out_ch; ++c) out.at(x, y, c) = a * linear.at(x, y, c);
      }
    }
  }
  return out;
}

}  // namespace phosphor
