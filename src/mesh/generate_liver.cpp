#include "generate_liver.h"

#include "point_triangle.h"
#include "text_scanner.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace mfem::mesh {
namespace {

// Metres; x = width (the patient's right lobe at +x), y = up, z = front (+z) to back. The organ is
// the smooth intersection (soft minimum, rounding radius kRounding) of convex regions, each
// written as a height-like function that is positive inside:
//   dome   y below T(x, z) = kDomeHeight (1 - ((x - kDomePeak.x) / kDomeRadii.x)^2
//                                           - ((z - kDomePeak.y) / kDomeRadii.y)^2),
//          the diaphragmatic surface, highest over the right lobe and towards the back;
//   floor  y above B(x, z) = kFloor + kFloorSlope.x x + kFloorSlope.y z, the flat inferior
//          (visceral) face, rising towards the left lobe and the front, so the left lobe thins to
//          a sharp edge and the anterior border is thin;
//   taper  |z - kTaperCentre| below D(x) = kTaper.x + kTaper.y x, two planes that narrow the organ
//          from front to back towards the left lobe (seen from above, a rounded triangle);
//   bound  inside the ellipsoid kBoundRadii about the origin, which rounds the right lobe.
// Each region is convex and the soft minimum of concave functions is concave, so the organ is
// convex and every ray from kCentre crosses its surface once.
constexpr double kDomeHeight = 0.075;
constexpr glm::dvec2 kDomePeak{0.05, -0.02}, kDomeRadii{0.17, 0.09};
constexpr double kFloor = -0.045;
constexpr glm::dvec2 kFloorSlope{-0.35, 0.15};
constexpr double kTaperCentre = -0.01;
constexpr glm::dvec2 kTaper{0.055, 0.22};
constexpr glm::dvec3 kBoundRadii{0.13, 0.14, 0.09};
constexpr double kBoundScale = 0.05;   // m: the ellipsoid's 1 - |q|^2 to a length
constexpr double kRounding = 0.006;    // m: soft-minimum width (rounds the rims)
constexpr double kFieldSlope = 200.0;  // 1/m: field = exp(kFieldSlope * soft minimum)
constexpr glm::dvec3 kCentre{0.01, 0.0, 0.0};      // rays start here; inside every lobe's reach
constexpr double kMaxRadius = 0.3;                 // well outside the organ

glm::dvec3 rayHit(const glm::dvec3& dir) {
  constexpr int kMarchSteps = 600, kBisections = 60;
  double outside = kMaxRadius, inside = 0.0;
  for (int s = 1; s <= kMarchSteps; ++s) {  // from outside inwards: first crossing = outer surface
    const double r = kMaxRadius * (1.0 - static_cast<double>(s) / kMarchSteps);
    if (liverField(kCentre + r * dir) >= 1.0) {
      inside = r;
      break;
    }
    outside = r;
  }
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (inside + outside);
    (liverField(kCentre + mid * dir) >= 1.0 ? inside : outside) = mid;
  }
  return kCentre + inside * dir;
}

SurfaceMesh icosphere(int subdivisions) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  SurfaceMesh s;
  for (const auto& p : {glm::dvec3(-1, t, 0), {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                        {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}})
    s.position.push_back(glm::normalize(p));
  s.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<unsigned, unsigned>, unsigned> mid;
    const auto midpoint = [&](unsigned a, unsigned b) {
      const auto key = std::minmax(a, b);
      const auto [it, fresh] = mid.emplace(key, static_cast<unsigned>(s.position.size()));
      if (fresh) s.position.push_back(glm::normalize(s.position[a] + s.position[b]));
      return it->second;
    };
    std::vector<glm::uvec3> next;
    for (const auto& f : s.triangles) {
      const unsigned ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      next.insert(next.end(), {{f[0], ab, ca}, {f[1], bc, ab}, {f[2], ca, bc}, {ab, bc, ca}});
    }
    s.triangles = std::move(next);
  }
  return s;
}

}  // namespace

double liverField(const glm::dvec3& p) {
  const double dx = (p.x - kDomePeak.x) / kDomeRadii.x, dz = (p.z - kDomePeak.y) / kDomeRadii.y;
  const glm::dvec3 q = p / kBoundRadii;
  const double taper = kTaper.x + kTaper.y * p.x;
  const double regions[] = {kDomeHeight * (1.0 - dx * dx - dz * dz) - p.y,
                            p.y - (kFloor + kFloorSlope.x * p.x + kFloorSlope.y * p.z),
                            taper - (p.z - kTaperCentre), taper + (p.z - kTaperCentre),
                            kBoundScale * (1.0 - glm::dot(q, q))};
  double sum = 0.0;  // soft minimum -w log sum exp(-g / w), shifted by the hard minimum for range
  const double hardMin = *std::min_element(std::begin(regions), std::end(regions));
  for (double g : regions) sum += std::exp(-(g - hardMin) / kRounding);
  const double softMin = hardMin - kRounding * std::log(sum);
  return std::exp(kFieldSlope * softMin);
}

SurfaceMesh liverSurface(int subdivisions) {
  if (subdivisions < 0 || subdivisions > 6) throwAt("liver", 0, "icosphere subdivisions must be 0..6");
  SurfaceMesh s = icosphere(subdivisions);
  for (auto& p : s.position) p = rayHit(p);
  return s;
}

TetMesh generateLiver(const LiverOptions& options) {
  const SurfaceMesh surface = liverSurface(options.subdivisions);
  TetMesh mesh = tetrahedralize(surface, {options.tetgenQuality, options.maxTetVolume}, "liver");
  mesh.scalar.assign(mesh.position.size(), 0.0);
  double maxDistance = 0.0;
  for (std::size_t v = 0; v < mesh.position.size(); ++v) {
    double d = INFINITY;
    for (const auto& t : surface.triangles)
      d = std::min(d, pointTriangleDistance(mesh.position[v], surface.position[t[0]], surface.position[t[1]], surface.position[t[2]]));
    mesh.scalar[v] = d;
    maxDistance = std::max(maxDistance, d);
  }
  for (double& s : mesh.scalar) s /= maxDistance;
  return mesh;
}

}  // namespace mfem::mesh
