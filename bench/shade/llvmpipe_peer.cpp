// Side-by-side peer: the same scenes rendered by phosphor's shading core and by Mesa's
// llvmpipe (EGL surfaceless + FBO, a GLSL fragment shader of the same equations: ambient
// k_d·I_a, I_p/(d + d0), Lambert, Phong R·V with the stable cosⁿ form), in one process,
// interleaved. Before timing, both images must agree within 1 LSB of 8-bit linear output on
// the pixels both cover. Prints min/median per frame (ours includes writing the finished frame
// into the caller's buffer, theirs glFinish + glReadPixels into one) and the ratio of medians.
//
//   shade_llvmpipe_peer [runs]      (LP_NUM_THREADS unset = llvmpipe's default)
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/shade/bench_scenes.h"
#include "host/shade/mesh.h"
#include "host/shade/raster.h"
#include "host/shade/renderer.h"

namespace {

using phosphor::shade::Scene;

[[noreturn]] void die(const std::string& what) {
  std::fprintf(stderr, "shade_llvmpipe_peer: %s\n", what.c_str());
  std::exit(1);
}

const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 view_projection;
out vec3 world_position;
out vec3 world_normal;
void main() {
  world_position = position;
  world_normal = normal;
  gl_Position = view_projection * vec4(position, 1.0);
}
)";

// NUM_LIGHTS and SPECULAR are #defined per scene: the peer runs specialised, at its best.
const char* kFragment = R"(
in vec3 world_position;
in vec3 world_normal;
uniform vec3 eye;
uniform vec3 ambient;
uniform vec3 kd;
uniform float w;
uniform float n;
uniform vec3 light_position[NUM_LIGHTS];
uniform vec3 light_intensity[NUM_LIGHTS];
uniform float light_d0[NUM_LIGHTS];
out vec4 colour;
void main() {
  vec3 N = normalize(world_normal);
  vec3 V = normalize(eye - world_position);
  if (!gl_FrontFacing) N = -N;
  vec3 diffuse = vec3(0.0), specular = vec3(0.0);
  for (int i = 0; i < NUM_LIGHTS; ++i) {
    vec3 delta = light_position[i] - world_position;
    float d = length(delta);
    vec3 L = delta / d;
    float ndl = dot(N, L);
    if (ndl <= 0.0) continue;
    float f = 1.0 / (d + light_d0[i]);
    diffuse += light_intensity[i] * (f * ndl);
#if SPECULAR
    vec3 R = 2.0 * ndl * N - L;
    vec3 RV = R - V;
    float x = 0.5 * dot(RV, RV);  // 1 - cos(phi) without cancellation
    if (x < 1.0) specular += light_intensity[i] * (f * w * exp(n * log(1.0 - x)));
#endif
  }
  colour = vec4(kd * (ambient + diffuse) + specular, 1.0);
}
)";

GLuint compile(GLenum type, const std::string& src) {
  GLuint s = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    die(std::string("shader: ") + log);
  }
  return s;
}

struct Peer {
  EGLDisplay dpy = EGL_NO_DISPLAY;
  EGLContext ctx = EGL_NO_CONTEXT;
  std::string renderer;

  Peer() {
    auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_display) die("eglGetPlatformDisplayEXT missing (install libegl-mesa0)");
    dpy = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, nullptr, nullptr)) die("EGL surfaceless display failed");
    if (!eglBindAPI(EGL_OPENGL_API)) die("eglBindAPI(OpenGL) failed");
    const EGLint attrs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3, EGL_NONE};
    ctx = eglCreateContext(dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attrs);
    if (ctx == EGL_NO_CONTEXT) die("eglCreateContext failed");
    if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) die("eglMakeCurrent failed");
    renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  }
  ~Peer() {
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(dpy, ctx);
    eglTerminate(dpy);
  }
};

// One scene uploaded to GL: buffers, program, FBO of the frame size.
struct GlScene {
  const Scene& scene;
  int width, height;
  GLuint program = 0, vao = 0, fbo = 0, colour_rb = 0, depth_rb = 0;
  struct Draw {
    GLint first, count;
    int material;
    bool closed;
  };
  std::vector<Draw> draws;
  std::vector<float> pixels;

  GlScene(const Scene& s, int w, int h) : scene(s), width(w), height(h), pixels(static_cast<size_t>(w) * h * 4) {
    const phosphor::shade::Geometry g = phosphor::shade::build_geometry(s);
    std::vector<float> vertices;
    vertices.reserve(g.triangle_count() * 18);
    for (const auto& o : g.objects) {
      draws.push_back({static_cast<GLint>(vertices.size() / 6), static_cast<GLint>(o.triangle_count * 3), o.material, o.closed});
      for (uint32_t t = o.first_triangle; t < o.first_triangle + o.triangle_count; ++t) {
        for (int k = 0; k < 3; ++k) {
          const uint32_t i = g.indices[3 * t + k];
          for (int c = 0; c < 3; ++c) vertices.push_back(static_cast<float>(g.positions[i][c]));
          for (int c = 0; c < 3; ++c) vertices.push_back(static_cast<float>(g.normals[i][c]));
        }
      }
    }
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    GLuint vbo;
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 24, nullptr);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<void*>(12));
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    bool specular = false;
    for (const auto& m : s.materials) specular = specular || m.specular.constant != 0.0;
    const std::string defs = "#version 330 core\n#define NUM_LIGHTS " + std::to_string(s.lights.size()) +
                             "\n#define SPECULAR " + (specular ? "1" : "0") + "\n";
    program = glCreateProgram();
    glAttachShader(program, compile(GL_VERTEX_SHADER, kVertex));
    glAttachShader(program, compile(GL_FRAGMENT_SHADER, defs + kFragment));
    glLinkProgram(program);
    glUseProgram(program);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &colour_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, colour_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_rb);
    glGenRenderbuffers(1, &depth_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) die("FBO incomplete");
    glViewport(0, 0, w, h);
    glEnable(GL_DEPTH_TEST);
    const glm::dmat4 vp = phosphor::shade::view_projection(s.camera, w, h);
    float m[16];
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c * 4 + r] = static_cast<float>(vp[c][r]);
    glUniformMatrix4fv(glGetUniformLocation(program, "view_projection"), 1, GL_FALSE, m);
    glUniform3f(glGetUniformLocation(program, "eye"), float(s.camera.eye.x), float(s.camera.eye.y), float(s.camera.eye.z));
    glUniform3f(glGetUniformLocation(program, "ambient"), float(s.ambient.r), float(s.ambient.g), float(s.ambient.b));
    for (size_t i = 0; i < s.lights.size(); ++i) {
      const auto& l = s.lights[i];
      const std::string k = "[" + std::to_string(i) + "]";
      glUniform3f(glGetUniformLocation(program, ("light_position" + k).c_str()), float(l.position.x), float(l.position.y), float(l.position.z));
      glUniform3f(glGetUniformLocation(program, ("light_intensity" + k).c_str()), float(l.intensity.r), float(l.intensity.g), float(l.intensity.b));
      glUniform1f(glGetUniformLocation(program, ("light_d0" + k).c_str()), float(l.d0));
    }
  }

  void frame() {
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (const Draw& d : draws) {
      const auto& m = scene.materials[d.material];
      glUniform3f(glGetUniformLocation(program, "kd"), float(m.kd.r), float(m.kd.g), float(m.kd.b));
      glUniform1f(glGetUniformLocation(program, "w"), float(m.specular.constant));
      glUniform1f(glGetUniformLocation(program, "n"), float(m.exponent));
      if (d.closed) glEnable(GL_CULL_FACE);
      else glDisable(GL_CULL_FACE);
      glDrawArrays(GL_TRIANGLES, d.first, d.count);
    }
    glFinish();
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, pixels.data());
  }
  // Linear intensity of channel c at (x, y), y from the top.
  float at(int x, int y, int c) const { return pixels[(static_cast<size_t>(height - 1 - y) * width + x) * 4 + c]; }
};

double ms(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
int lsb(float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

bool compare_and_time(const char* name, const Scene& s, int w, int h, int runs) {
  GlScene gl(s, w, h);
  phosphor::shade::Renderer ours(s);
  phosphor::shade::RenderOptions o;
  o.colour = true;
  phosphor::Frame<float> img;
  ours.render_into(img, w, h, o);
  gl.frame();
  // Quality gate: 1 LSB of 8-bit linear output where both drew a surface.
  int worst = 0;
  size_t both = 0, coverage_differs = 0, over = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool a = img.at(x, y, 0) + img.at(x, y, 1) + img.at(x, y, 2) > 0;
      const bool b = gl.at(x, y, 0) + gl.at(x, y, 1) + gl.at(x, y, 2) > 0;
      if (a != b) {
        ++coverage_differs;
        continue;
      }
      if (!a) continue;
      ++both;
      for (int c = 0; c < 3; ++c) {
        const int d = std::abs(lsb(img.at(x, y, c)) - lsb(gl.at(x, y, c)));
        worst = std::max(worst, d);
        over += d > 1;
      }
    }
  }
  const bool agree = worst <= 1 && coverage_differs * 1000 <= both;
  for (int i = 0; i < 3; ++i) {  // warm-up
    ours.render_into(img, w, h, o);
    gl.frame();
  }
  std::vector<double> t_ours, t_peer;
  for (int i = 0; i < runs; ++i) {
    auto a = std::chrono::steady_clock::now();
    ours.render_into(img, w, h, o);
    auto b = std::chrono::steady_clock::now();
    gl.frame();
    auto c = std::chrono::steady_clock::now();
    t_ours.push_back(ms(a, b));
    t_peer.push_back(ms(b, c));
  }
  std::printf("| %-22s | %4dx%-4d | %8.2f / %8.2f | %8.2f / %8.2f | %5.2fx | max %d LSB, %zu ch >1, %zu edge px differ of %zu %s |\n",
              name, w, h, *std::min_element(t_ours.begin(), t_ours.end()), median(t_ours),
              *std::min_element(t_peer.begin(), t_peer.end()), median(t_peer), median(t_peer) / median(t_ours), worst, over,
              coverage_differs, both, agree ? "ok" : "DISAGREE");
  return agree;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  Peer peer;
  std::printf("peer: %s; runs: %d interleaved after 3 warm-up frames; times in ms (min / median)\n\n", peer.renderer.c_str(), runs);
  std::printf("| scene | size | phosphor | llvmpipe | llvmpipe/phosphor | agreement (8-bit linear) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  bool ok = true;
  ok &= compare_and_time("lit sphere 10k tris", phosphor::bench::lit_sphere(10000), 640, 480, runs);
  ok &= compare_and_time("lit sphere 100k tris", phosphor::bench::lit_sphere(100000), 640, 480, runs);
  ok &= compare_and_time("lit sphere 100k tris", phosphor::bench::lit_sphere(100000), 1920, 1080, runs);
  ok &= compare_and_time("featureless (demo)", phosphor::bench::featureless(), 640, 480, runs);
  ok &= compare_and_time("demo (specular)", phosphor::shade::default_scene(), 640, 480, runs);
  if (!ok) {
    std::fprintf(stderr, "shade_llvmpipe_peer: images disagree beyond 1 LSB; timings are not comparable\n");
    return 2;
  }
  return 0;
}
