// Subcommands register themselves: each lives in tools/phosphor/commands/<name>.cpp and
// adds itself with one PHOSPHOR_COMMAND(...) line, so a new command touches no other file.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "tools/phosphor/pipeline.h"

namespace phosphor::cli {

// Adds one subcommand to `app`. Its callback runs the command and stores the process
// exit code in `exit_code`; phosphor::Error thrown from it is printed by main().
using CommandSetup = std::function<void(CLI::App& app, int& exit_code)>;

struct CommandRegistrar {
  // `order` sorts `phosphor --help`.
  CommandRegistrar(int order, CommandSetup setup);
};

void setup_commands(CLI::App& app, int& exit_code);

// Flags shared by the commands that run the pipeline.
struct CommonFlags {
  std::string display;
  std::string method = "ordered2";
  std::string out = "out";
  uint64_t seed = 1;
  int threads = 1;
  int dbs_rounds = quantize::Options{}.dbs_rounds;
  bool dbs_rounds_given = false;  // --dbs-rounds on the command line: only --method dbs may take it
  int scale = 1;
  int gap = 0;
  std::string theme;
  bool physics = false;
};
void add_common_flags(CLI::App* cmd, CommonFlags& flags);
PipelineOptions pipeline_options(const CommonFlags& flags);
void print_stages(const PipelineResult& result);
// --size WxH: replaces the display's width and height (bounded, then validated).
void apply_size_flag(const std::string& size, DisplaySpec& display);

}  // namespace phosphor::cli

#define PHOSPHOR_CONCAT_INNER(a, b) a##b
#define PHOSPHOR_CONCAT(a, b) PHOSPHOR_CONCAT_INNER(a, b)
#define PHOSPHOR_COMMAND(order, setup) \
  static const ::phosphor::cli::CommandRegistrar PHOSPHOR_CONCAT(phosphor_command_, __LINE__)(order, setup)
