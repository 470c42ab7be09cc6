#pragma once
// CPU reference for the renderer tests: exact ray-tet chords (double precision), the same
// transfer-function sampling and the same per-segment emission-absorption integral
// (preintegration.h, integrated directly rather than through the psi table), composited front to
// back along each pixel-centre ray in exact chord order; optionally with RenderSettings::Lighting's
// per-tet gradient shading (same formula). Rows bottom to top, like readFloat().
#include "mesh/tet_mesh.h"
#include "render/camera.h"
#include "render/preintegration.h"
#include "render/renderer.h"
#include "render/transfer_function.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <array>
#include <optional>
#include <vector>

namespace mfem::test {

struct Ray {
  glm::dvec3 origin, direction;  // direction unit length
};

// Ray through the centre of pixel (x, y) of `camera` (starting on the near plane).
inline Ray pixelRay(const render::Camera& camera, int x, int y) {
  const glm::dmat4 inverse = glm::inverse(glm::dmat4(camera.projection) * glm::dmat4(camera.view));
  const glm::dvec2 ndc((x + 0.5) / camera.viewport.x * 2.0 - 1.0, (y + 0.5) / camera.viewport.y * 2.0 - 1.0);
  const glm::dvec4 nearPoint = inverse * glm::dvec4(ndc, -1.0, 1.0), farPoint = inverse * glm::dvec4(ndc, 1.0, 1.0);
  const glm::dvec3 a = glm::dvec3(nearPoint) / nearPoint.w, b = glm::dvec3(farPoint) / farPoint.w;
  return {a, glm::normalize(b - a)};
}

struct Chord {
  double enter, exit;          // ray parameters (distance along the unit direction)
  double scalarIn, scalarOut;  // linear scalar at the entry and exit points
  glm::dvec2 shade{1.0, 0.0};  // tetShade of the tet (unlit: 1, 0)
};

// Exact intersection of a ray with the tet p (any orientation) carrying scalars s.
inline std::optional<Chord> intersectTet(const Ray& ray, const std::array<glm::dvec3, 4>& p,
                                         const std::array<double, 4>& s) {
  double t0 = 0.0, t1 = 1e300;
  for (int k = 0; k < 4; ++k) {  // the face opposite vertex k
    const glm::dvec3 &a = p[(k + 1) % 4], &b = p[(k + 2) % 4], &c = p[(k + 3) % 4];
    glm::dvec3 n = glm::cross(b - a, c - a);
    if (glm::dot(n, p[k] - a) > 0.0) n = -n;  // outward
    const double denom = glm::dot(n, ray.direction), num = glm::dot(n, a - ray.origin);
    if (denom == 0.0) {
      if (num < 0.0) return std::nullopt;
      continue;
    }
    const double t = num / denom;
    if (denom < 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  if (!(t1 > t0)) return std::nullopt;
  const glm::dmat3 edges(p[1] - p[0], p[2] - p[0], p[3] - p[0]);
  const glm::dmat3 inverse = glm::inverse(edges);
  auto scalarAt = [&](double t) {
    const glm::dvec3 l = inverse * (ray.origin + t * ray.direction - p[0]);
    return s[0] * (1.0 - l.x - l.y - l.z) + s[1] * l.x + s[2] * l.y + s[3] * l.z;
  };
  return Chord{t0, t1, scalarAt(t0), scalarAt(t1)};
}

struct ReferenceScene {
  std::vector<glm::dvec3> position;  // deformed positions
  std::vector<glm::uvec4> tets;
  std::vector<double> scalar;        // normalised to [0, 1]
  render::TransferFunction transfer;
  double opacityScale = 1.0;
  render::Lighting lighting{};       // RenderSettings::Lighting; enabled needs `distance`
  std::vector<double> distance{};    // normalised distance to the surface (the normal's fallback)
};

// RenderSettings::Lighting's per-tet factor (a, s): emitted colour C -> a C + s (white). n is the
// gradient of the tet's linear scalar, else of its distance where the scalar spans <= flatSpan, else l;
// l = h = the eye's +z axis in world space.
inline glm::dvec2 tetShade(const render::Lighting& lighting, const std::array<glm::dvec3, 4>& p,
                           const std::array<double, 4>& s, const std::array<double, 4>& d, const glm::dvec3& light) {
  auto span = [](const std::array<double, 4>& v) {
    return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
  };
  auto gradient = [&](const std::array<double, 4>& v) {  // solves (p_i - p_0) . g = v_i - v_0
    const glm::dmat3 edges(p[1] - p[0], p[2] - p[0], p[3] - p[0]);
    return glm::inverse(glm::transpose(edges)) * glm::dvec3(v[1] - v[0], v[2] - v[0], v[3] - v[0]);
  };
  const glm::dvec3 g = span(s) > lighting.flatSpan ? gradient(s) : span(d) > lighting.flatSpan ? gradient(d) : light;
  const double nl = glm::length(g) > 0.0 ? std::abs(glm::dot(g, light)) / glm::length(g) : 1.0;
  return {lighting.ambient + lighting.diffuse * nl, lighting.specular * std::pow(nl, double(lighting.shininess))};
}

// Premultiplied RGBA per pixel, rows bottom to top.
inline std::vector<glm::dvec4> referenceImage(const ReferenceScene& scene, const render::Camera& camera) {
  const int w = camera.viewport.x, h = camera.viewport.y;
  std::vector<std::vector<Chord>> hits(std::size_t(w) * std::size_t(h));
  const glm::dmat4 toClip = glm::dmat4(camera.projection) * glm::dmat4(camera.view);
  const glm::dvec3 light = glm::normalize(glm::transpose(glm::dmat3(camera.view))[2]);  // eye +z in world
  for (const glm::uvec4& t : scene.tets) {
    std::array<glm::dvec3, 4> p;
    std::array<double, 4> s;
    glm::dvec2 lo(1e300), hi(-1e300);
    std::array<double, 4> d{};
    for (int i = 0; i < 4; ++i) {
      p[std::size_t(i)] = scene.position[t[i]];
      s[std::size_t(i)] = scene.scalar[t[i]];
      if (scene.lighting.enabled) d[std::size_t(i)] = scene.distance.at(t[i]);
      const glm::dvec4 c = toClip * glm::dvec4(p[std::size_t(i)], 1.0);
      const glm::dvec2 pixel = (glm::dvec2(c) / c.w * 0.5 + 0.5) * glm::dvec2(w, h);
      lo = glm::min(lo, pixel);
      hi = glm::max(hi, pixel);
    }
    for (int y = std::max(0, int(lo.y) - 1); y <= std::min(h - 1, int(hi.y) + 1); ++y)
      for (int x = std::max(0, int(lo.x) - 1); x <= std::min(w - 1, int(hi.x) + 1); ++x)
        if (auto chord = intersectTet(pixelRay(camera, x, y), p, s)) {
          if (scene.lighting.enabled) chord->shade = tetShade(scene.lighting, p, s, d, light);
          hits[std::size_t(y * w + x)].push_back(*chord);
        }
  }
  std::vector<glm::dvec4> image(hits.size(), glm::dvec4(0.0));
  for (std::size_t i = 0; i < hits.size(); ++i) {
    std::sort(hits[i].begin(), hits[i].end(), [](const Chord& a, const Chord& b) { return a.enter < b.enter; });
    double transparency = 1.0;
    glm::dvec3 colour(0.0);
    for (const Chord& c : hits[i]) {
      const glm::dvec4 front = scene.transfer.sample(float(c.scalarIn)), back = scene.transfer.sample(float(c.scalarOut));
      const double length = c.exit - c.enter;
      const glm::dvec3 white(c.shade.y);
      const glm::dvec4 seg = render::integrateSegment(c.shade.x * glm::dvec3(front) + white, c.shade.x * glm::dvec3(back) + white,
                                                      front.a * scene.opacityScale * length,
                                                      back.a * scene.opacityScale * length);
      colour += transparency * glm::dvec3(seg);
      transparency *= 1.0 - seg.a;
    }
    image[i] = glm::dvec4(colour, 1.0 - transparency);
  }
  return image;
}

}  // namespace mfem::test
