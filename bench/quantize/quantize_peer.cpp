// The phosphor side of bench/quantize/peers.sh: the shared input frame, timing of a peer
// command or of a phosphor method, and the error figure of any output, all in one place
// so that phosphor and the peers are measured and scored the same way.
//   quantize_peer frame SIZE OUT.pgm        the bench frame, sRGB-encoded 8-bit grey
//   quantize_peer palette LEVELS OUT.pgm    the level set as a 1-row palette (pnmremap, -remap)
//   quantize_peer time REPS CMD [ARGS...]   median CPU and wall seconds of REPS runs of CMD
//   quantize_peer score LEVELS IN OUT       HVS-PSNR and tone bias of OUT against IN
//   quantize_peer phosphor METHOD LEVELS IN REPS [--no-score]
//                                           median CPU seconds of the method, compute only,
//                                           and its HVS-PSNR; METHOD "packed-bayer8" is the
//                                           8-bit-to-packed-bits fast path
// Images are decoded from sRGB at the edge; every figure is in linear light (Näsänen,
// S = 3000). A peer's output is read as the sRGB codes it wrote.
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/quantize/bench_frame.h"
#include "driver/error.h"
#include "host/metrics/error_metrics.h"
#include "host/quantize/ordered_packed.h"
#include "host/quantize/quantizer.h"
#include "io/image_io.h"
#include "io/srgb.h"

using namespace phosphor;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double thread_cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + t.tv_nsec * 1e-9;
}

double wall_seconds() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) + t.tv_nsec * 1e-9;
}

int parse_count(const char* text, const char* what, int lo, int hi) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < lo || v > hi) {
    throw Error(ErrorCode::kInvalidInput, std::string(what) + " '" + text + "' is not a whole number in [" +
                                              std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<int>(v);
}

int parse_levels(const char* text) {
  const int levels = parse_count(text, "LEVELS", 2, 4);
  if (levels == 3) throw Error(ErrorCode::kInvalidInput, "LEVELS must be 2 or 4 (the reference's level sets), not 3");
  return levels;
}

Frame<uint8_t> encode(const Frame<float>& linear) {
  Frame<uint8_t> codes(linear.width(), linear.height(), 1);
  for (size_t i = 0; i < codes.samples().size(); ++i) codes.samples()[i] = linear_to_srgb8(linear.samples()[i]);
  return codes;
}

// Runs argv once with stdout and stdin left as they are; returns the child's CPU seconds.
double run_once(char** argv, double& wall) {
  const double start = wall_seconds();
  const pid_t pid = fork();
  if (pid < 0) throw Error(ErrorCode::kInternal, "fork failed");
  if (pid == 0) {
    execvp(argv[0], argv);
    std::fprintf(stderr, "quantize_peer: cannot run '%s' (not installed? see bench/quantize/packages.txt)\n", argv[0]);
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid) throw Error(ErrorCode::kInternal, "wait4 failed");
  wall = wall_seconds() - start;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw Error(ErrorCode::kInvalidInput, std::string("peer command '") + argv[0] + "' failed (status " +
                                              std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
  auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

Frame<float> load_grey(const std::string& path) { return load_linear_image(path, false, true); }

void print_score(const Frame<float>& original, const Frame<float>& shown, int levels) {
  if (shown.width() != original.width() || shown.height() != original.height()) {
    throw Error(ErrorCode::kInvalidInput, "output is " + std::to_string(shown.width()) + "x" +
                                              std::to_string(shown.height()) + ", input " +
                                              std::to_string(original.width()) + "x" +
                                              std::to_string(original.height()));
  }
  const LevelTable table = quantize::bench_levels(levels);
  std::printf("%.2f %+.4f\n", metrics::hvs_psnr(original, shown, table).value,
              metrics::tone_bias(original, shown, table).value);
}

int run(int argc, char** argv) {
  const std::string verb = argc > 1 ? argv[1] : "";
  if (verb == "frame" && argc == 4) {
    const int size = parse_count(argv[2], "SIZE", 1, 16384);
    write_pgm(argv[3], encode(quantize::bench_frame(size)), 255);
    return 0;
  }
  if (verb == "palette" && argc == 4) {
    const LevelTable table = quantize::bench_levels(parse_levels(argv[2]));
    Frame<uint8_t> row(table.levels(), 1, 1);
    for (int k = 0; k < table.levels(); ++k) row.at(k, 0) = linear_to_srgb8(table[k]);
    write_pgm(argv[3], row, 255);
    return 0;
  }
  if (verb == "time" && argc >= 4) {
    const int reps = parse_count(argv[2], "REPS", 1, 1000);
    std::vector<double> cpu, wall;
    for (int r = 0; r < reps; ++r) {
      double w = 0;
      cpu.push_back(run_once(argv + 3, w));
      wall.push_back(w);
    }
    std::printf("%.6f %.6f\n", median(cpu), median(wall));
    return 0;
  }
  if (verb == "score" && argc == 5) {
    print_score(load_grey(argv[3]), load_grey(argv[4]), parse_levels(argv[2]));
    return 0;
  }
  if (verb == "phosphor" && (argc == 6 || (argc == 7 && std::string(argv[6]) == "--no-score"))) {
    const std::string name = argv[2];
    const int levels = parse_levels(argv[3]);
    const int reps = parse_count(argv[5], "REPS", 1, 1000);
    const Frame<float> original = load_grey(argv[4]);
    const LevelTable table = quantize::bench_levels(levels);
    std::vector<double> cpu;
    LevelFrame out;
    if (name == "packed-bayer8") {
      if (levels != 2) throw Error(ErrorCode::kInvalidInput, "packed-bayer8 is bilevel only");
      std::array<float, 256> decode{};
      for (int c = 0; c < 256; ++c) decode[c] = static_cast<float>(srgb_to_linear(c / 255.0));
      const Frame<uint8_t> codes = encode(original);
      const quantize::PackedOrderedDither dither(quantize::bayer_matrix(8), table, decode);
      const size_t pitch = (static_cast<size_t>(codes.width()) + 7) / 8;
      std::vector<uint8_t> bits(pitch * codes.height());
      for (int r = 0; r < reps; ++r) {
        const double start = thread_cpu_seconds();
        dither.run(codes, bits.data(), pitch);
        cpu.push_back(thread_cpu_seconds() - start);
      }
      out = quantize::find_method("bayer8").run(original, table, {});  // bit-identical (ordered_packed_test)
    } else {
      const quantize::Method& m = quantize::find_method(name);
      for (int r = 0; r < reps; ++r) {
        const double start = thread_cpu_seconds();
        out = m.run(original, table, {});
        cpu.push_back(thread_cpu_seconds() - start);
      }
    }
    std::printf("%.6f", median(cpu));
    if (argc == 7) {
      std::printf("\n");
    } else {
      std::printf(" ");
      print_score(original, metrics::displayed_intensity(out, table), levels);
    }
    return 0;
  }
  std::fprintf(stderr,
               "usage: quantize_peer frame SIZE OUT.pgm | palette LEVELS OUT.pgm | time REPS CMD [ARGS...] |\n"
               "       score LEVELS IN OUT | phosphor METHOD LEVELS IN REPS [--no-score]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const Error& e) {
    std::fprintf(stderr, "quantize_peer: %s\n", e.what());
    return 1;
  }
}
