#include "host/shade/raster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

namespace phosphor::shade {

GBuffer::GBuffer(int w, int h)
    : width(w),
      height(h),
      depth(static_cast<size_t>(w) * h, 1.0f),
      position(static_cast<size_t>(w) * h),
      normal(static_cast<size_t>(w) * h),
      material(static_cast<size_t>(w) * h, -1) {}

glm::dmat4 view_projection(const Camera& camera, int width, int height) {
  const glm::dmat4 view = glm::lookAt(camera.eye, camera.target, camera.up);
  const glm::dmat4 proj = glm::perspective(glm::radians(camera.fov_y_degrees),
                                           static_cast<double>(width) / height, camera.near_plane,
                                           camera.far_plane);
  return proj * view;
}

namespace {

struct ClipVertex {
  glm::dvec4 clip;
  glm::dvec3 position;
  glm::dvec3 normal;
};

// Sutherland–Hodgman against w > near-epsilon (the near plane in clip space is z > -w;
// clipping on z + w >= 0 keeps every vertex in front of the camera).
int clip_near(const std::array<ClipVertex, 3>& in, std::array<ClipVertex, 4>& out) {
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const ClipVertex& a = in[i];
    const ClipVertex& b = in[(i + 1) % 3];
    const double da = a.clip.z + a.clip.w;
    const double db = b.clip.z + b.clip.w;
    if (da >= 0) out[n++] = a;
    if ((da >= 0) != (db >= 0)) {
      const double t = da / (da - db);
      out[n++] = ClipVertex{a.clip + t * (b.clip - a.clip), a.position + t * (b.position - a.position),
                            a.normal + t * (b.normal - a.normal)};
    }
  }
  return n;
}

struct ScreenVertex {
  double x, y, z, inv_w;
  glm::dvec3 position_over_w;
  glm::dvec3 normal_over_w;
};

// Top-left rule: an edge owns the pixels exactly on it when it is a top edge or a left
// edge, so shared edges are drawn once.
bool is_top_left(const ScreenVertex& a, const ScreenVertex& b) {
  const double dy = b.y - a.y, dx = b.x - a.x;
  return (dy == 0 && dx < 0) || dy > 0;
}

void draw_triangle(ScreenVertex v0, ScreenVertex v1, ScreenVertex v2, int material, GBuffer& g) {
  double area = (v1.x - v0.x) * (v2.y - v0.y) - (v1.y - v0.y) * (v2.x - v0.x);
  if (area == 0.0 || !std::isfinite(area)) return;
  // Back faces are drawn too (a plane seen from below); normals are flipped at shading.
  if (area < 0) {
    std::swap(v1, v2);
    area = -area;
  }
  const int x_min = std::max(0, static_cast<int>(std::floor(std::min({v0.x, v1.x, v2.x}))));
  const int x_max = std::min(g.width - 1, static_cast<int>(std::ceil(std::max({v0.x, v1.x, v2.x}))));
  const int y_min = std::max(0, static_cast<int>(std::floor(std::min({v0.y, v1.y, v2.y}))));
  const int y_max = std::min(g.height - 1, static_cast<int>(std::ceil(std::max({v0.y, v1.y, v2.y}))));
  const bool tl0 = is_top_left(v1, v2), tl1 = is_top_left(v2, v0), tl2 = is_top_left(v0, v1);
  auto edge = [](const ScreenVertex& a, const ScreenVertex& b, double px, double py) {
    return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
  };
  for (int y = y_min; y <= y_max; ++y) {
    const double py = y + 0.5;
    for (int x = x_min; x <= x_max; ++x) {
      const double px = x + 0.5;
      const double w0 = edge(v1, v2, px, py);
      const double w1 = edge(v2, v0, px, py);
      const double w2 = edge(v0, v1, px, py);
      if (w0 < 0 || w1 < 0 || w2 < 0) continue;
      if ((w0 == 0 && !tl0) || (w1 == 0 && !tl1) || (w2 == 0 && !tl2)) continue;
      const double b0 = w0 / area, b1 = w1 / area, b2 = w2 / area;
      const double z = b0 * v0.z + b1 * v1.z + b2 * v2.z;
      if (z < 0.0 || z > 1.0) continue;
      const size_t i = g.index(x, y);
      if (z >= g.depth[i]) continue;
      const double inv_w = b0 * v0.inv_w + b1 * v1.inv_w + b2 * v2.inv_w;
      g.depth[i] = static_cast<float>(z);
      g.position[i] =
          (b0 * v0.position_over_w + b1 * v1.position_over_w + b2 * v2.position_over_w) / inv_w;
      g.normal[i] = (b0 * v0.normal_over_w + b1 * v1.normal_over_w + b2 * v2.normal_over_w) / inv_w;
      g.material[i] = material;
    }
  }
}

}  // namespace

void rasterize(const std::vector<Mesh>& meshes, const glm::dmat4& vp, GBuffer& g) {
  for (const Mesh& mesh : meshes) {
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      std::array<ClipVertex, 3> tri;
      for (int k = 0; k < 3; ++k) {
        const uint32_t idx = mesh.indices[t + k];
        tri[k] = {vp * glm::dvec4(mesh.positions[idx], 1.0), mesh.positions[idx], mesh.normals[idx]};
      }
      std::array<ClipVertex, 4> poly;
      const int n = clip_near(tri, poly);
      if (n < 3) continue;
      std::array<ScreenVertex, 4> sv;
      for (int k = 0; k < n; ++k) {
        const double inv_w = 1.0 / poly[k].clip.w;
        const glm::dvec3 ndc = glm::dvec3(poly[k].clip) * inv_w;
        sv[k] = {(ndc.x * 0.5 + 0.5) * g.width, (0.5 - ndc.y * 0.5) * g.height, ndc.z * 0.5 + 0.5,
                 inv_w, poly[k].position * inv_w, poly[k].normal * inv_w};
      }
      for (int k = 1; k + 1 < n; ++k) draw_triangle(sv[0], sv[k], sv[k + 1], mesh.material, g);
    }
  }
}

}  // namespace phosphor::shade
