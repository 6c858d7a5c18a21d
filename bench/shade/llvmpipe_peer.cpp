// Side-by-side peer: the same scenes rendered by phosphor's shading core and by Mesa's
// llvmpipe (EGL surfaceless + FBO, a GLSL fragment shader of the same equations: ambient
// k_d·I_a, I_p/(d + d0), Lambert, Phong R·V with the stable cosⁿ form, and for S2 the
// pattern texture, Blinn bump, Fresnel w(θ), shadow map and blended transparency), in one
// process, interleaved. Before timing, both images must agree within 1 LSB of 8-bit linear
// output on the pixels both cover. Prints min/median per frame (ours includes writing the
// finished frame into the caller's buffer, theirs glFinish + glReadPixels into one) and the
// ratio of medians. A scene with a shadow map is timed twice on the peer: testing our map's
// texels (uploaded once; our renderer also reuses its map while the light stays put) and
// rendering its own 2048² depth pass every frame (compared away from shadow edges only).
//
//   shade_llvmpipe_peer [runs [scene-name-part]]   (LP_NUM_THREADS unset = llvmpipe's default)
//   PHOSPHOR_PEER_DUMP=DIR writes each scene's two (three) images there as PFM.
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <chrono>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "bench/shade/bench_scenes.h"
#include "io/image_io.h"
#include "host/shade/mesh.h"
#include "host/shade/raster.h"
#include "host/shade/kernel.h"
#include "host/shade/renderer.h"
#include "host/shade/shadow_map.h"
#include "host/shade/texture.h"

namespace {

using phosphor::shade::Scene;

[[noreturn]] void die(const std::string& what) {
  std::fprintf(stderr, "shade_llvmpipe_peer: %s\n", what.c_str());
  std::exit(1);
}

const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 face_normal;
uniform mat4 view_projection;
out vec3 world_position;
out vec3 world_normal;
flat out vec3 world_face;
void main() {
  world_position = position;
  world_normal = normal;
  world_face = face_normal;
  gl_Position = view_projection * vec4(position, 1.0);
}
)";

// The depth-only pass of the peer's own shadow map (SHADOW 2): the reference's glbench2 way.
const char* kDepthVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 light_view_projection;
void main() { gl_Position = light_view_projection * vec4(position, 1.0); }
)";
const char* kDepthFragment = R"(#version 330 core
void main() {}
)";

// Every feature is a #define, per scene (NUM_LIGHTS, SHADOW, SHADOW_LIGHT) and per material
// (SPECULAR 0 none / 1 constant w / 2 Fresnel w(θ); PATTERN and BUMP 0 none / 1 planar /
// 2 spherical / 3 cylindrical mapping), so each draw runs a shader specialised for what it
// uses: the peer at its best. The code follows host/shade (texture.cpp, lighting.h,
// simd_math.h, shadow_map.cpp, kernel.cpp) term by term, in float.
const char* kFragment = R"(
in vec3 world_position;
in vec3 world_normal;
flat in vec3 world_face;
uniform vec3 eye;
uniform vec3 ambient;
uniform vec3 kd;
uniform float w;
uniform float ior;
uniform float fresnel_scale;
uniform float n;
uniform float r;
uniform vec3 light_position[NUM_LIGHTS];
uniform vec3 light_intensity[NUM_LIGHTS];
uniform float light_d0[NUM_LIGHTS];
out vec4 colour;

const float kPi = 3.14159265358979324;
const float kTwoPi = 6.28318530717958648;

// atan2 to about 1 ulp (Cephes atanf: reduction to |t| ≤ tan(π/8) and its polynomial).
// llvmpipe's atan and acos are coarser approximations: their error moved the spherical
// mapping's texture edges by up to 4 LSB against our double-precision atan2/acos.
float atan2_accurate(float y, float x) {
  float ax = abs(x), ay = abs(y);
  float hi = max(ax, ay);
  if (!(hi > 0.0)) return 0.0;
  float t = min(ax, ay) / hi;
  float base = 0.0;
  if (t > 0.41421356237) {
    base = 0.25 * kPi;
    t = (t - 1.0) / (t + 1.0);
  }
  float z = t * t;
  float a = base + ((((8.05374449538e-2 * z - 1.38776856032e-1) * z + 1.99777106478e-1) * z - 3.33329491539e-1) * z * t + t);
  if (ay > ax) a = 0.5 * kPi - a;
  if (x < 0.0) a = kPi - a;
  return y < 0.0 ? -a : a;
}

struct Mapping {
  vec3 origin, axis, a, b;
  vec2 scale, repeat, offset;
};

vec2 map_uv(int kind, Mapping m, vec3 p) {
  vec3 d = p - m.origin;
  if (kind == 1) return vec2(dot(d, m.a) / m.scale.x, dot(d, m.b) / m.scale.y) + m.offset;
  float phi = atan2_accurate(dot(d, m.b), dot(d, m.a));
  if (kind == 2) {
    float rr = length(d);
    if (!(rr > 0.0)) return m.offset;
    float c = clamp(dot(d, m.axis) / rr, -1.0, 1.0);
    float theta = atan2_accurate(sqrt(max(0.0, (1.0 - c) * (1.0 + c))), c);  // acos(c)
    return vec2(phi / kTwoPi * m.repeat.x, theta / kPi * m.repeat.y) + m.offset;
  }
  return vec2(phi / kTwoPi * m.repeat.x, dot(d, m.axis) / m.scale.y) + m.offset;
}

// dP/du and dP/dv of the mapping (zero where it is singular).
void map_frame(int kind, Mapping m, vec3 p, out vec3 pu, out vec3 pv) {
  pu = vec3(0.0);
  pv = vec3(0.0);
  if (kind == 1) {
    pu = m.a * m.scale.x;
    pv = m.b * m.scale.y;
    return;
  }
  vec3 d = p - m.origin;
  float ca = dot(d, m.a), cb = dot(d, m.b);
  float rxy = sqrt(ca * ca + cb * cb);
  if (kind == 2) {
    float rr = length(d);
    if (!(rr > 0.0) || !(rxy > 1e-12 * rr)) return;
    float cos_phi = ca / rxy, sin_phi = cb / rxy;
    float cos_t = dot(d, m.axis) / rr, sin_t = rxy / rr;
    pu = (kTwoPi / m.repeat.x) * rr * sin_t * (-sin_phi * m.a + cos_phi * m.b);
    pv = (kPi / m.repeat.y) * rr * (cos_t * cos_phi * m.a + cos_t * sin_phi * m.b - sin_t * m.axis);
    return;
  }
  if (!(rxy > 0.0)) return;
  pu = (kTwoPi / m.repeat.x) * (-cb * m.a + ca * m.b);
  pv = m.axis * m.scale.y;
}

#if PATTERN
uniform sampler2D pattern_texture;  // bilinear, GL_REPEAT, no mipmaps: texture.cpp's sample()
uniform Mapping pattern_map;
#endif
#if BUMP
uniform sampler2D bump_texture;
uniform Mapping bump_map;
uniform vec2 bump_texel;  // 1/width, 1/height
uniform float bump_height;
// Blinn: N' = N + (B_u·(N×P_v) − B_v·(N×P_u)) / |P_u×P_v|, B from central differences one texel apart.
vec3 bumped(vec3 N, vec3 p) {
  vec2 uv = map_uv(BUMP, bump_map, p);
  vec3 pu, pv;
  map_frame(BUMP, bump_map, p, pu, pv);
  vec2 g = vec2((textureLod(bump_texture, vec2(uv.x + bump_texel.x, uv.y), 0.0).r -
                 textureLod(bump_texture, vec2(uv.x - bump_texel.x, uv.y), 0.0).r) / (2.0 * bump_texel.x),
                (textureLod(bump_texture, vec2(uv.x, uv.y + bump_texel.y), 0.0).r -
                 textureLod(bump_texture, vec2(uv.x, uv.y - bump_texel.y), 0.0).r) / (2.0 * bump_texel.y)) * bump_height;
  if (g.x == 0.0 && g.y == 0.0) return N;
  float area = length(cross(pu, pv));
  if (!(area > 0.0)) return N;
  vec3 np = N + (g.x * cross(N, pv) - g.y * cross(N, pu)) / area;
  float len2 = dot(np, np);
  if (!(len2 > 1e-24)) return N;
  return np * inversesqrt(len2);
}
#endif

#if SPECULAR == 2
// Unpolarised Fresnel reflectance of a dielectric seen from air (simd_math.h).
float fresnel(float c) {
  c = clamp(c, 0.0, 1.0);
  float sin_t2 = (1.0 - c * c) / (ior * ior);
  if (sin_t2 >= 1.0) return 1.0;
  float ct = sqrt(max(1.0 - sin_t2, 0.0));
  float rs = (c - ior * ct) / (c + ior * ct);
  float rp = (ct - ior * c) / (ct + ior * c);
  return 0.5 * (rs * rs + rp * rp);
}
#endif

#if SHADOW == 1
// phosphor's own shadow map, uploaded: six cube faces of nearness keys 1/w, tested as
// ShadowMap::visibility does (normal offset and slope-scaled depth bias in texels, 2×2 PCF).
uniform sampler2DArray shadow_keys;
uniform mat4 shadow_face_vp[6];
uniform vec3 shadow_light;
uniform float shadow_bias;
uniform int shadow_size;
float shadow_lit(int x, int y, int k, float q_dist, float depth_bias) {
  float key = texelFetch(shadow_keys, ivec3(clamp(x, 0, shadow_size - 1), clamp(y, 0, shadow_size - 1), k), 0).r;
  if (key <= 0.0) return 1.0;
  return q_dist <= 1.0 / key + depth_bias ? 1.0 : 0.0;
}
float visibility(vec3 p, vec3 normal) {
  vec3 d = shadow_light - p;
  float dist = length(d);
  if (!(dist > 0.0)) return 1.0;
  vec3 to_light = d / dist;
  vec3 nn = dot(normal, to_light) >= 0.0 ? normal : -normal;
  float cos_t = clamp(dot(nn, to_light), 0.0, 1.0);
  float texel = 2.0 * dist / float(shadow_size);
  float sin_t = sqrt(max(0.0, 1.0 - cos_t * cos_t));
  vec3 q = p + nn * (shadow_bias * texel * (0.5 + sin_t));
  float tan_t = cos_t > 0.2 ? sin_t / cos_t : 5.0;
  float depth_bias = shadow_bias * texel * (0.5 + min(tan_t, 5.0));
  vec3 dq = q - shadow_light;
  vec3 a = abs(dq);
  int k;
  float q_dist;
  if (a.x >= a.y && a.x >= a.z) { k = dq.x >= 0.0 ? 0 : 1; q_dist = a.x; }
  else if (a.y >= a.z) { k = dq.y >= 0.0 ? 2 : 3; q_dist = a.y; }
  else { k = dq.z >= 0.0 ? 4 : 5; q_dist = a.z; }
  vec4 c = shadow_face_vp[k] * vec4(q, 1.0);
  if (!(c.w > 0.0)) return 1.0;
  float u = (c.x / c.w * 0.5 + 0.5) * float(shadow_size) - 0.5;
  float v = (0.5 - c.y / c.w * 0.5) * float(shadow_size) - 0.5;
  float fu = floor(u), fv = floor(v);
  float tu = u - fu, tv = v - fv;
  int x0 = int(fu), y0 = int(fv);
  float l00 = shadow_lit(x0, y0, k, q_dist, depth_bias), l10 = shadow_lit(x0 + 1, y0, k, q_dist, depth_bias);
  float l01 = shadow_lit(x0, y0 + 1, k, q_dist, depth_bias), l11 = shadow_lit(x0 + 1, y0 + 1, k, q_dist, depth_bias);
  float top = l00 + tu * (l10 - l00);
  float bottom = l01 + tu * (l11 - l01);
  return top + tv * (bottom - top);
}
#elif SHADOW == 2
// The peer's own 2048² depth map of this frame: hardware 2×2 PCF, glPolygonOffset bias.
uniform sampler2DShadow shadow_depth;
uniform mat4 shadow_light_vp;  // light view-projection, then [-1, 1] → [0, 1]
float visibility(vec3 p, vec3 normal) {
  vec4 c = shadow_light_vp * vec4(p, 1.0);
  if (!(c.w > 0.0)) return 1.0;
  return textureProj(shadow_depth, c);
}
#endif

void main() {
  vec3 P = world_position;
  vec3 N = normalize(world_normal);
  if (!gl_FrontFacing) N = -N;
  vec3 K = kd;
#if PATTERN
  K *= textureLod(pattern_texture, map_uv(PATTERN, pattern_map, P), 0.0).rgb;
#endif
#if BUMP
  N = bumped(N, P);
#endif
  vec3 V = normalize(eye - P);
  vec3 diffuse = vec3(0.0), specular = vec3(0.0);
  for (int i = 0; i < NUM_LIGHTS; ++i) {
    vec3 delta = light_position[i] - P;
    float d = length(delta);
    vec3 L = delta / d;
    float ndl = dot(N, L);
    if (ndl <= 0.0) continue;
    float f = 1.0 / (d + light_d0[i]);
    vec3 ld = light_intensity[i] * (f * ndl);
    vec3 ls = vec3(0.0);
#if SPECULAR
    vec3 RV = (2.0 * ndl * N - L) - V;
    float x = 0.5 * dot(RV, RV);  // 1 - cos(phi) without cancellation
#if SPECULAR == 2
    float wt = fresnel_scale * fresnel(ndl);
#else
    float wt = w;
#endif
    if (x < 1.0) ls = light_intensity[i] * (f * wt * exp(n * log(1.0 - x)));
#endif
#if SHADOW
    if (i == SHADOW_LIGHT) {
      float vis = visibility(P, world_face);
      ld *= vis;
      ls *= vis;
    }
#endif
    diffuse += ld;
    specular += ls;
  }
#if TRANSPARENT
  colour = vec4(K * (ambient + diffuse) + specular, r);
#else
  // An opaque surface's alpha: |cos| of its geometric normal to the eye, for the gate's
  // grazing-pixel count (kGrazingCos); the transparent pass keeps it (see glBlendFuncSeparate).
  colour = vec4(K * (ambient + diffuse) + specular, abs(dot(world_face, V)));
#endif
}
)";

// Stops with GL's info log when a shader did not compile or a program did not link.
template <typename GetIv, typename GetLog>
void require(GLuint id, GLenum status, GetIv get_iv, GetLog get_log, const char* what) {
  GLint ok = 0;
  get_iv(id, status, &ok);
  if (ok) return;
  char log[4096];
  get_log(id, sizeof log, nullptr, log);
  die(std::string(what) + ": " + log);
}

GLuint compile(GLenum type, const std::string& src) {
  GLuint s = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  require(s, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, "shader");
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

GLuint link(const std::string& vertex, const std::string& fragment) {
  GLuint program = glCreateProgram();
  glAttachShader(program, compile(GL_VERTEX_SHADER, vertex));
  glAttachShader(program, compile(GL_FRAGMENT_SHADER, fragment));
  glLinkProgram(program);
  require(program, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, "link");
  return program;
}

void set_matrix(GLint location, const glm::dmat4& m) {
  float f[16];
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) f[c * 4 + r] = static_cast<float>(m[c][r]);
  glUniformMatrix4fv(location, 1, GL_FALSE, f);
}
void set3(GLint location, const glm::dvec3& v) { glUniform3f(location, float(v.x), float(v.y), float(v.z)); }
void set2(GLint location, const glm::dvec2& v) { glUniform2f(location, float(v.x), float(v.y)); }

// Where a shadow-mapped light's depth texels come from.
enum class ShadowSource {
  kUploaded,  // phosphor's own map (built once, as our renderer reuses it): the same texels, the same test
  kOwnPass,   // a 2048² depth pass rendered by llvmpipe every frame (the reference's glbench2 frame)
};

int mapping_define(const phosphor::shade::TextureRef& ref) {
  if (!ref.used()) return 0;
  using K = phosphor::shade::Mapping::Kind;
  return ref.mapping.kind == K::kPlanar ? 1 : ref.mapping.kind == K::kSpherical ? 2 : 3;
}

// One scene uploaded to GL: buffers, textures, one specialised program per material, FBO of
// the frame size; the shadow-mapped light (at most one) per ShadowSource.
struct GlScene {
  const Scene& scene;
  int width, height;
  ShadowSource shadow_source;
  GLuint vao = 0, fbo = 0, colour_rb = 0, depth_rb = 0;
  struct Draw {
    GLint first, count;
    int material;
    bool closed;
    bool transparent;
  };
  std::vector<Draw> draws;
  GLint opaque_vertices = 0;  // opaque objects come first in the vertex buffer
  std::vector<GLuint> programs;  // per material
  std::vector<GLuint> textures;  // per scene texture
  int shadow_light = -1;
  GLuint shadow_texture = 0, shadow_fbo = 0, depth_program = 0;
  int shadow_size = 0;
  glm::dmat4 light_view_projection{1.0};
  std::vector<float> pixels;

  GlScene(const Scene& s, int w, int h, ShadowSource source)
      : scene(s), width(w), height(h), shadow_source(source), pixels(static_cast<size_t>(w) * h * 4) {
    using namespace phosphor::shade;
    const Geometry g = build_geometry(s);
    check_supported(s);
    std::vector<float> vertices;
    vertices.reserve(g.triangle_count() * 27);
    for (int pass = 0; pass < 2; ++pass) {  // opaque objects, then transparent ones
      for (const auto& o : g.objects) {
        if (o.transparent != (pass == 1)) continue;
        draws.push_back({static_cast<GLint>(vertices.size() / 9), static_cast<GLint>(o.triangle_count * 3), o.material,
                         o.closed, o.transparent});
        for (uint32_t t = o.first_triangle; t < o.first_triangle + o.triangle_count; ++t) {
          const uint32_t* idx = &g.indices[3 * static_cast<size_t>(t)];
          const glm::dvec3 face = safe_unit(glm::cross(g.positions[idx[1]] - g.positions[idx[0]], g.positions[idx[2]] - g.positions[idx[0]]),
                                            g.normals[idx[0]]);
          for (int k = 0; k < 3; ++k) {
            for (int c = 0; c < 3; ++c) vertices.push_back(static_cast<float>(g.positions[idx[k]][c]));
            for (int c = 0; c < 3; ++c) vertices.push_back(static_cast<float>(g.normals[idx[k]][c]));
            for (int c = 0; c < 3; ++c) vertices.push_back(static_cast<float>(face[c]));
          }
        }
      }
      if (pass == 0) opaque_vertices = static_cast<GLint>(vertices.size() / 9);
    }
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    GLuint vbo;
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(), GL_STATIC_DRAW);
    for (GLuint a = 0; a < 3; ++a) {
      glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, 36, reinterpret_cast<void*>(static_cast<uintptr_t>(12 * a)));
      glEnableVertexAttribArray(a);
    }
    upload_textures();
    for (size_t l = 0; l < s.lights.size(); ++l) {
      if (s.lights[l].shadow == ShadowKind::kMap) shadow_light = static_cast<int>(l);
    }
    if (shadow_light >= 0) build_shadow(g);

    const std::string scene_defs = "#version 330 core\n#define NUM_LIGHTS " + std::to_string(s.lights.size()) +
                                   "\n#define SHADOW " + std::to_string(shadow_light < 0 ? 0 : source == ShadowSource::kUploaded ? 1 : 2) +
                                   "\n#define SHADOW_LIGHT " + std::to_string(shadow_light) + "\n";
    const glm::dmat4 vp = view_projection(s.camera, w, h);
    for (const Material& m : s.materials) {
      using SK = SpecularCurve::Kind;
      const int specular = m.specular.kind == SK::kFresnel ? 2 : m.specular.constant != 0.0 ? 1 : 0;
      const int bump = m.bump_height != 0.0 ? mapping_define(m.bump) : 0;
      const std::string defs = scene_defs + "#define SPECULAR " + std::to_string(specular) + "\n#define PATTERN " +
                               std::to_string(mapping_define(m.pattern)) + "\n#define BUMP " + std::to_string(bump) +
                               "\n#define TRANSPARENT " + (m.transparent ? "1" : "0") + "\n";
      const GLuint program = link(kVertex, defs + kFragment);
      glUseProgram(program);
      auto at = [&](const std::string& name) { return glGetUniformLocation(program, name.c_str()); };
      set_matrix(at("view_projection"), vp);
      set3(at("eye"), s.camera.eye);
      set3(at("ambient"), s.ambient);
      for (size_t i = 0; i < s.lights.size(); ++i) {
        const auto& l = s.lights[i];
        std::string k = "[";  // not "[" + to_string(i): GCC 12 warns (-Wrestrict) on that
        k += std::to_string(i) + "]";
        set3(at("light_position" + k), l.position);
        set3(at("light_intensity" + k), l.intensity);
        glUniform1f(at("light_d0" + k), float(l.d0));
      }
      set3(at("kd"), m.kd);
      glUniform1f(at("w"), float(m.specular.constant));
      glUniform1f(at("ior"), float(m.specular.ior));
      glUniform1f(at("fresnel_scale"), float(m.specular.scale));
      glUniform1f(at("n"), float(m.exponent));
      glUniform1f(at("r"), float(m.transparent ? m.r : 1.0));
      auto bind_map = [&](const std::string& prefix, const TextureRef& ref) {
        const MappingBasis b = prepare_mapping(ref.mapping);
        set3(at(prefix + ".origin"), b.origin);
        set3(at(prefix + ".axis"), b.axis);
        set3(at(prefix + ".a"), b.a);
        set3(at(prefix + ".b"), b.b);
        set2(at(prefix + ".scale"), b.scale);
        set2(at(prefix + ".repeat"), b.repeat);
        set2(at(prefix + ".offset"), b.offset);
      };
      if (m.pattern.used()) {
        glUniform1i(at("pattern_texture"), 0);
        bind_map("pattern_map", m.pattern);
      }
      if (bump) {
        const Texture& t = s.textures[m.bump.texture];
        glUniform1i(at("bump_texture"), 1);
        bind_map("bump_map", m.bump);
        glUniform2f(at("bump_texel"), 1.0f / float(t.width), 1.0f / float(t.height));
        glUniform1f(at("bump_height"), float(m.bump_height));
      }
      if (shadow_light >= 0) set_shadow_uniforms(at);
      programs.push_back(program);
    }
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
    // I = r·I_t + (1 − r)·I_b with α = r; the opaque surface's alpha (see kFragment) stays.
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  }

  // The peer covers what S1, S2 and the demo use; anything else would be compared against a
  // different model, so it stops instead.
  static void check_supported(const Scene& s) {
    using namespace phosphor::shade;
    int maps = 0;
    for (const Light& l : s.lights) {
      if (l.kind != Light::Kind::kPoint) die("only point lights are implemented in the peer");
      if (l.shadow != ShadowKind::kNone && l.shadow != ShadowKind::kMap) die("only shadow maps are implemented in the peer");
      maps += l.shadow == ShadowKind::kMap;
    }
    if (maps > 1) die("the peer implements one shadow-mapped light");
    for (const Material& m : s.materials) {
      if (m.specular.kind == SpecularCurve::Kind::kTable) die("material '" + m.name + "': w(θ) tables are not in the peer");
      if (m.reflectivity.used()) die("material '" + m.name + "': reflectivity maps are not in the peer");
      if (m.transparent && m.refraction_shift != 0.0) die("material '" + m.name + "': refraction shift is not in the peer");
    }
  }

  void upload_textures() {
    for (const auto& t : scene.textures) {
      GLuint id;
      glGenTextures(1, &id);
      glBindTexture(GL_TEXTURE_2D, id);
      // Rows from the top, as ours; GL's v = 0 is the first row uploaded, which is also ours.
      glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
      glTexImage2D(GL_TEXTURE_2D, 0, t.channels == 3 ? GL_RGB32F : GL_R32F, t.width, t.height, 0,
                   t.channels == 3 ? GL_RGB : GL_RED, GL_FLOAT, t.texels.data());
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);  // bilinear, no mipmaps: our filter
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
      if (t.channels == 1) {
        const GLint grey[4] = {GL_RED, GL_RED, GL_RED, GL_ONE};
        glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, grey);
      }
      textures.push_back(id);
    }
  }

  void build_shadow(const phosphor::shade::Geometry& g) {
    using namespace phosphor::shade;
    const Light& light = scene.lights[shadow_light];
    shadow_size = light.shadow_map_size;
    if (shadow_source == ShadowSource::kUploaded) {
      // The very map our renderer builds (same triangles, light sample, size, bias).
      std::vector<uint32_t> opaque;
      for (uint32_t i = 0; i < g.triangle_count(); ++i) {
        if (!g.objects[g.triangle_object[i]].transparent) opaque.push_back(i);
      }
      const ShadowMap map(g, opaque, light_samples(light)[0], shadow_size, light.shadow_bias,
                          std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
      if (map.face_count() != 6) die("expected a cube shadow map for a point light");
      glGenTextures(1, &shadow_texture);
      glBindTexture(GL_TEXTURE_2D_ARRAY, shadow_texture);
      glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_R32F, shadow_size, shadow_size, 6, 0, GL_RED, GL_FLOAT, nullptr);
      for (int k = 0; k < 6; ++k) {
        glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, k, shadow_size, shadow_size, 1, GL_RED, GL_FLOAT, map.face_keys(k).data());
        face_vp[k] = map.face_view_projection(k);
      }
      glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0);
      return;
    }
    // One perspective map from the light towards the scene centre, its field of view fitted
    // to the opaque geometry's bounding box (glbench2's single 2048² map).
    glm::dvec3 lo{1e300}, hi{-1e300};
    for (uint32_t i = 0; i < g.triangle_count(); ++i) {
      if (g.objects[g.triangle_object[i]].transparent) continue;
      for (int k = 0; k < 3; ++k) {
        lo = glm::min(lo, g.positions[g.indices[3 * static_cast<size_t>(i) + k]]);
        hi = glm::max(hi, g.positions[g.indices[3 * static_cast<size_t>(i) + k]]);
      }
    }
    const glm::dvec3 centre = 0.5 * (lo + hi);
    const glm::dvec3 axis = glm::normalize(centre - light.position);
    double half_angle = 0, far_dist = 0;
    for (int c = 0; c < 8; ++c) {
      const glm::dvec3 corner{(c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z};
      const glm::dvec3 d = corner - light.position;
      half_angle = std::max(half_angle, std::acos(std::clamp(glm::dot(glm::normalize(d), axis), -1.0, 1.0)));
      far_dist = std::max(far_dist, glm::length(d));
    }
    const glm::dvec3 up = std::abs(axis.y) < 0.9 ? glm::dvec3{0, 1, 0} : glm::dvec3{1, 0, 0};
    light_view_projection = glm::perspective(std::min(2.0 * half_angle * 1.02, glm::radians(170.0)), 1.0, 0.05 * far_dist, 1.01 * far_dist) *
                            glm::lookAt(light.position, centre, up);
    glGenTextures(1, &shadow_texture);
    glBindTexture(GL_TEXTURE_2D, shadow_texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, shadow_size, shadow_size, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);  // with the compare mode: 2×2 PCF
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float far_border[4] = {1, 1, 1, 1};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, far_border);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glGenFramebuffers(1, &shadow_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_texture, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) die("shadow FBO incomplete");
    depth_program = link(kDepthVertex, kDepthFragment);
    glUseProgram(depth_program);
    set_matrix(glGetUniformLocation(depth_program, "light_view_projection"), light_view_projection);
  }

  template <typename At>
  void set_shadow_uniforms(At at) {
    const auto& light = scene.lights[shadow_light];
    if (shadow_source == ShadowSource::kUploaded) {
      glUniform1i(at("shadow_keys"), 2);
      for (int k = 0; k < 6; ++k) set_matrix(at("shadow_face_vp[" + std::to_string(k) + "]"), face_vp[k]);
      set3(at("shadow_light"), light.position);
      glUniform1f(at("shadow_bias"), float(light.shadow_bias));
      glUniform1i(at("shadow_size"), shadow_size);
    } else {
      glUniform1i(at("shadow_depth"), 2);
      const glm::dmat4 to_unit = glm::translate(glm::dmat4(1.0), glm::dvec3(0.5)) * glm::scale(glm::dmat4(1.0), glm::dvec3(0.5));
      set_matrix(at("shadow_light_vp"), to_unit * light_view_projection);
    }
  }

  void frame() {
    if (shadow_source == ShadowSource::kOwnPass && shadow_light >= 0) {
      // The light's depth pass, every frame.
      glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
      glViewport(0, 0, shadow_size, shadow_size);
      glEnable(GL_DEPTH_TEST);
      glDepthMask(GL_TRUE);
      glDisable(GL_CULL_FACE);
      glClear(GL_DEPTH_BUFFER_BIT);
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(2.0f, 4.0f);
      glUseProgram(depth_program);
      // Closed solids store only their far side (front faces culled), so their lit side
      // cannot shadow itself (acne); open surfaces store both sides.
      for (const Draw& d : draws) {
        if (d.transparent) continue;
        if (d.closed) {
          glEnable(GL_CULL_FACE);
          glCullFace(GL_FRONT);
        } else {
          glDisable(GL_CULL_FACE);
        }
        glDrawArrays(GL_TRIANGLES, d.first, d.count);
      }
      glCullFace(GL_BACK);
      glDisable(GL_POLYGON_OFFSET_FILL);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, width, height);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (shadow_texture) {
      glActiveTexture(GL_TEXTURE2);
      glBindTexture(shadow_source == ShadowSource::kUploaded ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D, shadow_texture);
    }
    for (const Draw& d : draws) {
      const auto& m = scene.materials[d.material];
      glUseProgram(programs[d.material]);
      if (m.pattern.used()) {
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, textures[m.pattern.texture]);
      }
      if (m.bump.used() && m.bump_height != 0.0) {
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, textures[m.bump.texture]);
      }
      if (!d.transparent) {
        if (d.closed) glEnable(GL_CULL_FACE);
        else glDisable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glDrawArrays(GL_TRIANGLES, d.first, d.count);
        continue;
      }
      // Transparent, after every opaque draw: depth-tested, no depth writes, blended; a
      // convex solid's far wall first, then its near wall (back to front at every pixel).
      glEnable(GL_BLEND);
      glDepthMask(GL_FALSE);
      glEnable(GL_CULL_FACE);
      glCullFace(GL_FRONT);
      glDrawArrays(GL_TRIANGLES, d.first, d.count);
      glCullFace(GL_BACK);
      glDrawArrays(GL_TRIANGLES, d.first, d.count);
      glDepthMask(GL_TRUE);
      glDisable(GL_BLEND);
    }
    glFinish();
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, pixels.data());
  }
  // Linear intensity of channel c at (x, y), y from the top.
  float at(int x, int y, int c) const { return pixels[(static_cast<size_t>(height - 1 - y) * width + x) * 4 + c]; }

  glm::dmat4 face_vp[6];
};

double ms(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
int lsb(float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

// Pixels whose 8-bit value depends on light `l`'s shadow within `radius` pixels of a pixel
// where it does not: the band around shadow edges (and penumbrae), where two different
// shadow maps may legitimately place the edge a texel apart.
std::vector<bool> shadow_edge_band(const Scene& s, int l, int w, int h, int radius) {
  Scene unshadowed = s;
  unshadowed.lights[l].shadow = phosphor::shade::ShadowKind::kNone;
  phosphor::shade::RenderOptions o;
  o.colour = true;
  const phosphor::Frame<float> a = phosphor::shade::Renderer(s).render(w, h, o);
  const phosphor::Frame<float> b = phosphor::shade::Renderer(unshadowed).render(w, h, o);
  std::vector<bool> shadowed(static_cast<size_t>(w) * h), band(static_cast<size_t>(w) * h, false);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      bool differs = false;
      for (int c = 0; c < 3; ++c) differs = differs || lsb(a.at(x, y, c)) != lsb(b.at(x, y, c));
      shadowed[static_cast<size_t>(y) * w + x] = differs;
    }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool here = shadowed[static_cast<size_t>(y) * w + x];
      for (int dy = -radius; dy <= radius && !band[static_cast<size_t>(y) * w + x]; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
          const int xx = std::clamp(x + dx, 0, w - 1), yy = std::clamp(y + dy, 0, h - 1);
          if (shadowed[static_cast<size_t>(yy) * w + xx] != here) {
            band[static_cast<size_t>(y) * w + x] = true;
            break;
          }
        }
    }
  return band;
}

// Opaque pixels whose triangle is seen within 3° of edge-on (|cos| of its geometric normal to
// the eye below this). There the projected triangle is a sliver, and both rasterizers' float
// barycentrics (perspective-correct, from different sub-pixel setups) place the point
// measurably apart on it; the first S2 runs found one channel of 991k pixels at 2 LSB there
// (a sphere's silhouette at 1920×1080, no texture). Such pixels are counted and their worst
// difference is printed next to the gate, which covers every other pixel.
constexpr float kGrazingCos = 0.05f;

struct Agreement {
  int worst = 0;
  size_t both = 0, coverage_differs = 0, over = 0, excluded = 0;
  size_t grazing = 0, grazing_over = 0;
  int grazing_worst = 0;
};
// 8-bit linear comparison where both drew a surface (and outside `exclude`, if given).
Agreement compare(const phosphor::Frame<float>& img, const GlScene& gl, const std::vector<bool>* exclude) {
  Agreement r;
  for (int y = 0; y < gl.height; ++y) {
    for (int x = 0; x < gl.width; ++x) {
      if (exclude && (*exclude)[static_cast<size_t>(y) * gl.width + x]) {
        ++r.excluded;
        continue;
      }
      const bool a = img.at(x, y, 0) + img.at(x, y, 1) + img.at(x, y, 2) > 0;
      const bool b = gl.at(x, y, 0) + gl.at(x, y, 1) + gl.at(x, y, 2) > 0;
      if (a != b) {
        ++r.coverage_differs;
        continue;
      }
      if (!a) continue;
      ++r.both;
      const bool grazing = gl.at(x, y, 3) < kGrazingCos;
      r.grazing += grazing;
      int& worst = grazing ? r.grazing_worst : r.worst;
      size_t& over = grazing ? r.grazing_over : r.over;
      for (int c = 0; c < 3; ++c) {
        const int d = std::abs(lsb(img.at(x, y, c)) - lsb(gl.at(x, y, c)));
        worst = std::max(worst, d);
        over += d > 1;
      }
    }
  }
  return r;
}

// One scene, phosphor against each peer variant: quality gate first, then warm-up and
// interleaved timing (ours, then every variant, per run).
bool compare_and_time(const char* name, const Scene& s, int w, int h, int runs) {
  phosphor::shade::Renderer ours(s);
  phosphor::shade::RenderOptions o;
  o.colour = true;
  phosphor::Frame<float> img;
  ours.render_into(img, w, h, o);
  struct Variant {
    std::string label;
    std::unique_ptr<GlScene> gl;
    std::vector<bool> band;  // excluded from the gate (own shadow pass only)
    Agreement agreement;
    std::vector<double> times;
  };
  std::vector<Variant> variants;
  bool has_map = false;
  for (size_t l = 0; l < s.lights.size(); ++l) has_map = has_map || s.lights[l].shadow == phosphor::shade::ShadowKind::kMap;
  variants.push_back({has_map ? std::string(name) + ", our shadow map uploaded" : name,
                      std::make_unique<GlScene>(s, w, h, ShadowSource::kUploaded), {}, {}, {}});
  if (has_map) {
    variants.push_back({std::string(name) + ", llvmpipe's own 2048² depth pass per frame",
                        std::make_unique<GlScene>(s, w, h, ShadowSource::kOwnPass), {}, {}, {}});
    // 3 px at 640×480: the two maps' texels are about half a pixel there; they grow with the frame.
    variants.back().band = shadow_edge_band(s, variants.back().gl->shadow_light, w, h, std::max(3, 3 * h / 480));
  }
  bool ok = true;
  const char* dump = std::getenv("PHOSPHOR_PEER_DUMP");  // a folder: write both images as PFM
  std::string slug = std::string(name) + "-" + std::to_string(w) + "x" + std::to_string(h);
  for (char& c : slug) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (dump) phosphor::write_pfm(std::string(dump) + "/" + slug + "-phosphor.pfm", img);
  for (size_t k = 0; k < variants.size(); ++k) {
    Variant& v = variants[k];
    v.gl->frame();
    v.agreement = compare(img, *v.gl, v.band.empty() ? nullptr : &v.band);
    if (dump) {
      phosphor::Frame<float> peer_img(w, h, 3, 0.0f);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          for (int c = 0; c < 3; ++c) peer_img.at(x, y, c) = v.gl->at(x, y, c);
      phosphor::write_pfm(std::string(dump) + "/" + slug + "-llvmpipe" + std::to_string(k) + ".pfm", peer_img);
    }
  }
  for (int i = 0; i < 3; ++i) {  // warm-up
    ours.render_into(img, w, h, o);
    for (Variant& v : variants) v.gl->frame();
  }
  std::vector<double> t_ours;
  for (int i = 0; i < runs; ++i) {
    auto a = std::chrono::steady_clock::now();
    ours.render_into(img, w, h, o);
    t_ours.push_back(ms(a, std::chrono::steady_clock::now()));
    for (Variant& v : variants) {
      auto b = std::chrono::steady_clock::now();
      v.gl->frame();
      v.times.push_back(ms(b, std::chrono::steady_clock::now()));
    }
  }
  for (const Variant& v : variants) {
    const Agreement& g = v.agreement;
    const bool agree = g.worst <= 1 && g.coverage_differs * 1000 <= g.both;
    ok = ok && agree;
    std::string where = std::to_string(g.coverage_differs) + " edge px differ of " + std::to_string(g.both);
    where += "; " + std::to_string(g.grazing) + " px within 3° of edge-on (not gated): max " + std::to_string(g.grazing_worst) +
             " LSB, " + std::to_string(g.grazing_over) + " ch >1";
    if (!v.band.empty()) where += ", " + std::to_string(g.excluded) + " px near shadow edges not compared";
    std::printf("| %s | %dx%d | %.2f / %.2f | %.2f / %.2f | %.2fx | max %d LSB, %zu ch >1, %s %s |\n", v.label.c_str(), w, h,
                *std::min_element(t_ours.begin(), t_ours.end()), median(t_ours), *std::min_element(v.times.begin(), v.times.end()),
                median(v.times), median(v.times) / median(t_ours), g.worst, g.over, where.c_str(), agree ? "ok" : "DISAGREE");
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  const std::string only = argc > 2 ? argv[2] : "";  // optional: run only scenes whose name contains this
  Peer peer;
  std::printf("peer: %s; runs: %d interleaved after 3 warm-up frames; times in ms (min / median)\n\n", peer.renderer.c_str(), runs);
  std::printf("| scene | size | phosphor | llvmpipe | llvmpipe/phosphor | agreement (8-bit linear) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  bool ok = true;
  auto run = [&](const char* name, const Scene& s, int w, int h) {
    if (only.empty() || std::string(name).find(only) != std::string::npos) ok &= compare_and_time(name, s, w, h, runs);
  };
  run("lit sphere 10k tris", phosphor::bench::lit_sphere(10000), 640, 480);
  run("lit sphere 100k tris", phosphor::bench::lit_sphere(100000), 640, 480);
  run("lit sphere 100k tris", phosphor::bench::lit_sphere(100000), 1920, 1080);
  run("featureless (demo)", phosphor::bench::featureless(), 640, 480);
  run("demo (specular)", phosphor::shade::default_scene(), 640, 480);
  run("S2 none, 1 light", phosphor::bench::reference_s2_featureless(), 640, 480);
  run("S2 TBSAF, 4 lights", phosphor::bench::reference_s2(), 640, 480);
  run("S2 none, 1 light", phosphor::bench::reference_s2_featureless(), 1920, 1080);
  run("S2 TBSAF, 4 lights", phosphor::bench::reference_s2(), 1920, 1080);
  if (!ok) {
    std::fprintf(stderr, "shade_llvmpipe_peer: images disagree beyond 1 LSB; timings are not comparable\n");
    return 2;
  }
  return 0;
}
