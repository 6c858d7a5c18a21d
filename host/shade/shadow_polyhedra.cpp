#include "host/shade/shadow_polyhedra.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "host/shade/raster.h"

// The lane routines pass 32-byte vectors by value; they are always inlined.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace phosphor::shade {

ShadowPolyhedra::ShadowPolyhedra(const Geometry& g, const std::vector<uint32_t>& occluders,
                                 const LightSample& light)
    : light_(light) {
  tolerance_ = 1e-7 * g.extent();
  const glm::dvec3 L = light.position;  // directional: unit direction toward the light
  for (uint32_t id : occluders) {
    const uint32_t* idx = &g.indices[3 * static_cast<size_t>(id)];
    const glm::dvec3 v0 = g.positions[idx[0]], v1 = g.positions[idx[1]], v2 = g.positions[idx[2]];
    const glm::dvec3 n = glm::cross(v1 - v0, v2 - v0);
    const double len = glm::length(n);
    if (!(len > 0) || !std::isfinite(len)) continue;  // degenerate: shadows nothing
    const double toward = light.directional ? glm::dot(n, L) : glm::dot(n, L - v0);
    // Closed solids: the triangles facing the light bound every shadow they cast.
    if (g.objects[g.triangle_object[id]].closed && !(toward > 0)) continue;
    if (toward == 0) continue;  // the light lies in its plane: the polyhedron is flat
    Tri t{v0, v1 - v0, v2 - v0, (toward > 0 ? 1.0 : -1.0) * n / len, {}, {}, 0.0, id, g.triangle_object[id]};
    precompute(t);
    triangles_.push_back(t);
  }
  const size_t count = triangles_.size();
  if (light.directional) {
    const glm::dvec3 helper = std::abs(L.x) < 0.9 ? glm::dvec3{1, 0, 0} : glm::dvec3{0, 1, 0};
    a_ = glm::normalize(glm::cross(helper, L));
    b_ = glm::cross(L, a_);
    glm::dvec2 lo{INFINITY}, hi{-INFINITY};
    for (int c = 0; c < 8; ++c) {
      const glm::dvec3 p{(c & 1) ? g.bounds_max.x : g.bounds_min.x, (c & 2) ? g.bounds_max.y : g.bounds_min.y,
                         (c & 4) ? g.bounds_max.z : g.bounds_min.z};
      const glm::dvec2 q{glm::dot(p, a_), glm::dot(p, b_)};
      lo = glm::min(lo, q);
      hi = glm::max(hi, q);
    }
    lo_ = lo;
    span_ = glm::max(hi - lo, glm::dvec2(1e-300));
    grid_ = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(count)) * 3.0), 8, 1024);
  } else {
    grid_ = std::clamp(static_cast<int>(std::sqrt(count / 6.0) * 3.0), 8, 384);
  }
  const int g2 = grid_ * grid_;
  const size_t cells = light.directional ? static_cast<size_t>(g2) : 6 * static_cast<size_t>(g2);

  // Each triangle's covered cell rectangles, as (cell-range, face) records.
  struct Rect {
    int face, x0, y0, x1, y1;
  };
  auto rects_of = [&](const Tri& t, auto&& emit_rect) {
    const glm::dvec3 v[3] = {t.v0, t.v0 + t.e1, t.v0 + t.e2};
    if (light.directional) {
      double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
      for (const auto& p : v) {
        const double x = (glm::dot(p, a_) - lo_.x) / span_.x * 2 - 1, y = (glm::dot(p, b_) - lo_.y) / span_.y * 2 - 1;
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
      emit_rect(Rect{0, cell_index(x0, grid_), cell_index(y0, grid_), cell_index(x1, grid_), cell_index(y1, grid_)});
      return;
    }
    const glm::dvec3 d[3] = {v[0] - L, v[1] - L, v[2] - L};
    for (int k = 0; k < 6; ++k) {
      glm::dvec3 poly[12], tmp[12];
      int n = 3;
      for (int i = 0; i < 3; ++i) poly[i] = face_coords(k, d[i]);
      // Clip against the face's frustum: m ± s ≥ 0, m ± t ≥ 0.
      for (int plane = 0; plane < 4 && n > 0; ++plane) {
        auto dist = [&](const glm::dvec3& q) {
          switch (plane) {
            case 0: return q.x - q.y;
            case 1: return q.x + q.y;
            case 2: return q.x - q.z;
            default: return q.x + q.z;
          }
        };
        int m = 0;
        for (int i = 0; i < n; ++i) {
          const glm::dvec3& a = poly[i];
          const glm::dvec3& b = poly[(i + 1) % n];
          const double da = dist(a), db = dist(b);
          if (da >= 0) tmp[m++] = a;
          if ((da >= 0) != (db >= 0)) tmp[m++] = a + (da / (da - db)) * (b - a);
        }
        n = m;
        std::copy(tmp, tmp + n, poly);
      }
      if (n == 0) continue;
      double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
      bool whole = false;
      for (int i = 0; i < n; ++i) {
        if (!(poly[i].x > 1e-300)) {
          whole = true;  // passes through the light itself: could be anywhere on the face
          break;
        }
        const double s = poly[i].y / poly[i].x, tt = poly[i].z / poly[i].x;
        x0 = std::min(x0, s);
        x1 = std::max(x1, s);
        y0 = std::min(y0, tt);
        y1 = std::max(y1, tt);
      }
      if (whole) {
        emit_rect(Rect{k, 0, 0, grid_ - 1, grid_ - 1});
      } else {
        emit_rect(Rect{k, cell_index(x0, grid_), cell_index(y0, grid_), cell_index(x1, grid_), cell_index(y1, grid_)});
      }
    }
  };
  // Two passes (count, fill) give compact cell lists.
  cell_start_.assign(cells + 1, 0);
  for (const Tri& t : triangles_) {
    rects_of(t, [&](const Rect& r) {
      for (int y = r.y0; y <= r.y1; ++y)
        for (int x = r.x0; x <= r.x1; ++x) ++cell_start_[static_cast<size_t>(r.face) * g2 + y * grid_ + x + 1];
    });
  }
  for (size_t i = 0; i < cells; ++i) cell_start_[i + 1] += cell_start_[i];
  cell_items_.resize(cell_start_[cells]);
  std::vector<uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (uint32_t ti = 0; ti < triangles_.size(); ++ti) {
    rects_of(triangles_[ti], [&](const Rect& r) {
      for (int y = r.y0; y <= r.y1; ++y)
        for (int x = r.x0; x <= r.x1; ++x) cell_items_[fill[static_cast<size_t>(r.face) * g2 + y * grid_ + x]++] = ti;
    });
  }
}

void ShadowPolyhedra::precompute(Tri& t) const {
  const glm::dvec3& L = light_.position;
  t.plane_offset = glm::dot(t.n, t.v0);
  const glm::dvec3 v[3] = {t.v0, t.v0 + t.e1, t.v0 + t.e2};
  for (int e = 0; e < 3; ++e) {
    const glm::dvec3& a = v[e];
    const glm::dvec3& b = v[(e + 1) % 3];
    const glm::dvec3& c = v[(e + 2) % 3];
    // The plane through the edge and the light (a direction, for a directional light).
    glm::dvec3 side = light_.directional ? glm::cross(b - a, L) : glm::cross(a - L, b - L);
    const glm::dvec3 base = light_.directional ? a : L;
    if (glm::dot(side, c - base) < 0) side = -side;
    t.side[e] = side;
    t.side_offset[e] = glm::dot(side, base);
  }
}

bool ShadowPolyhedra::shadowed(const glm::dvec3& p, uint32_t receiver, uint32_t skip_object) const {
  const simd::V q[3] = {simd::splat(p.x), simd::splat(p.y), simd::splat(p.z)};
  uint32_t receivers[simd::kLanes];
  std::fill(receivers, receivers + simd::kLanes, receiver);
  simd::M first{};
  first[0] = -1;
  return shadowed(q, receivers, first, skip_object)[0] != 0;
}

}  // namespace phosphor::shade
