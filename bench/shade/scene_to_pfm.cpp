// Renders a scene file to a colour PFM (for the documentation's pictures and for eyeballing):
//   shade_scene_to_pfm SCENE.json OUT.pfm [width height]
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "driver/error.h"
#include "host/shade/renderer.h"
#include "host/shade/scene_json.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: shade_scene_to_pfm SCENE.json OUT.pfm [width height]\n");
    return 2;
  }
  try {
    const int w = argc > 4 ? std::atoi(argv[3]) : 640, h = argc > 4 ? std::atoi(argv[4]) : 480;
    phosphor::shade::RenderOptions o;
    o.colour = true;
    phosphor::shade::RenderStats st;
    const phosphor::Frame<float> f = phosphor::shade::render(phosphor::shade::load_scene(argv[1]), w, h, o, &st);
    std::ofstream out(argv[2], std::ios::binary);
    out << "PF\n" << w << " " << h << "\n-1\n";
    for (int y = h - 1; y >= 0; --y) out.write(reinterpret_cast<const char*>(f.row(y)), static_cast<std::streamsize>(w * 3 * sizeof(float)));
    for (const auto& s : st.stages) std::printf("%-18s %-8s %8.2f ms  %s\n", s.name.c_str(), s.ran ? "run" : "skipped", s.milliseconds, s.note.c_str());
  } catch (const phosphor::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
