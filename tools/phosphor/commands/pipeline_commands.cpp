// demo, render, quantize: the commands that run one frame through the pipeline.
#include <memory>

#include "host/shade/scene.h"
#include "host/shade/scene_json.h"
#include "tools/phosphor/command.h"

namespace phosphor::cli {
namespace {

PHOSPHOR_COMMAND(10, [](CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<CommonFlags>();
  auto* cmd = app.add_subcommand("demo", "render the built-in scene on the default bilevel monitor");
  add_common_flags(cmd, *flags);
  cmd->callback([flags, &exit_code] {
    PipelineInput input;
    input.scene = shade::default_scene();
    input.source_name = "built-in default scene";
    print_stages(run_pipeline(input, pipeline_options(*flags)));
    exit_code = 0;
  });
});

PHOSPHOR_COMMAND(20, [](CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<CommonFlags>();
  auto scene_path = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("render", "shade a scene, quantize, encode and show it");
  cmd->add_option("scene", *scene_path, "scene JSON file (docs/scene-format.md)")->required();
  add_common_flags(cmd, *flags);
  cmd->callback([flags, scene_path, &exit_code] {
    PipelineInput input;
    input.scene = shade::load_scene(*scene_path);
    input.source_name = *scene_path;
    print_stages(run_pipeline(input, pipeline_options(*flags)));
    exit_code = 0;
  });
});

PHOSPHOR_COMMAND(30, [](CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<CommonFlags>();
  auto image_path = std::make_shared<std::string>();
  auto linear = std::make_shared<bool>(false);
  auto size = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("quantize", "quantize an image for a display");
  cmd->add_option("image", *image_path, "PNG, PGM/PPM or PFM image")->required();
  cmd->add_flag("--linear", *linear, "PNG/PGM codes are linear intensity, not sRGB");
  cmd->add_option("--size", *size,
                  "WxH: quantize at this size instead of the display preset's (e.g. the image's own "
                  "size, so it is not resampled); without it the image is fitted to the preset");
  add_common_flags(cmd, *flags);
  cmd->callback([flags, image_path, linear, size, &exit_code] {
    PipelineOptions options = pipeline_options(*flags);
    if (!size->empty()) apply_size_flag(*size, options.display);
    PipelineInput input;
    input.image_path = *image_path;
    input.linear_image = *linear;
    input.source_name = *image_path;
    print_stages(run_pipeline(input, options));
    exit_code = 0;
  });
});

}  // namespace
}  // namespace phosphor::cli
