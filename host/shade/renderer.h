// Scene → linear-intensity frame: tessellate, rasterize into a G-buffer, shade each
// visible pixel once with the seed's model.
#pragma once

#include "driver/frame.h"
#include "host/shade/scene.h"

namespace phosphor::shade {

// Throws Error(kInvalidInput) for a scene that cannot be drawn (see validate()).
Frame<float> render(const Scene& scene, int width, int height);

// Checks every value of the scene; the message names the field (JSON-path style) and the fix.
void validate(const Scene& scene);

}  // namespace phosphor::shade
