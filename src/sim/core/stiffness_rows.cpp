#include "sim/core/stiffness_rows.h"

#include "sim/core/thread_pool.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

namespace mfem::sim::core {
namespace {

// g_p(s) * m_p: point p's own energy's term and those of every k with p in N(k) (the reverse list).
Real rowSum(const PointData& d, const StiffnessRows& rows, const std::vector<Real>& s, std::uint32_t p) {
  Real g = s[p] * rows.weight[p] * glm::length(d.di[p]);
  for (std::uint32_t e = d.reverseOffset[p]; e < d.reverseOffset[p + 1]; ++e) {
    const std::uint32_t k = d.reverseNeighbours[e];
    g += s[k] * rows.weight[k] * glm::length(d.dkp[e]);
  }
  return g;
}

// max_p over the free points of g_p(s) / max_q g_q(1), less g_p(1) / max_q g_q(1) where `rise`.
double largestRow(const PointData& d, const StiffnessRows& rows, const std::vector<Real>& s, bool rise,
                  ThreadPool* pool) {
  Real largest = 0.0;
  std::mutex m;
  const auto body = [&](std::size_t begin, std::size_t end) {
    Real local = 0.0;
    for (auto p = std::uint32_t(begin); p < end; ++p) {
      if (!std::isfinite(s[p])) local = std::numeric_limits<Real>::infinity();  // a blown-up point
      else if (rows.scale[p] > 0.0)
        local = std::max(local, rows.scale[p] * rowSum(d, rows, s, p) - (rise ? rows.rest[p] : 0.0));
    }
    const std::lock_guard lock(m);
    largest = std::max(largest, local);
  };
  forEach(pool, d.size(), body);
  return largest;
}

}  // namespace

StiffnessRows stiffnessRows(const PointData& d, const std::vector<std::uint8_t>& fixed) {
  const std::size_t n = d.size();
  StiffnessRows rows;
  rows.weight.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    Real sum = glm::length(d.di[i]);
    for (std::uint32_t e = d.neighbourOffset[i]; e < d.neighbourOffset[i + 1]; ++e) sum += glm::length(d.dij[e]);
    rows.weight[i] = d.volume[i] * sum;
  }
  const std::vector<Real> one(n, 1.0);
  std::vector<Real> g(n, 0.0);
  Real largest = 0.0;
  for (std::uint32_t p = 0; p < n; ++p) {
    if (fixed[p] || !(d.mass[p] > 0.0)) continue;
    g[p] = rowSum(d, rows, one, p) / d.mass[p];
    largest = std::max(largest, g[p]);
  }
  rows.scale.assign(n, 0.0);
  rows.guard.assign(n, 0.0);
  rows.rest.assign(n, 0.0);
  rows.largest = largest;
  if (!(largest > 0.0)) return rows;
  for (std::uint32_t p = 0; p < n; ++p) {
    rows.rest[p] = g[p] / largest;
    if (g[p] > 0.0) rows.scale[p] = 1.0 / (d.mass[p] * largest);
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    Real r = g[i];
    for (std::uint32_t e = d.neighbourOffset[i]; e < d.neighbourOffset[i + 1]; ++e) r = std::max(r, g[d.neighbours[e]]);
    rows.guard[i] = r / largest;
  }
  return rows;
}

double rowStiffening(const PointData& d, const StiffnessRows& rows, const std::vector<Real>& s, ThreadPool* pool) {
  return largestRow(d, rows, s, false, pool);
}

double rowRiseStiffening(const PointData& d, const StiffnessRows& rows, const std::vector<Real>& s, double gamma,
                         ThreadPool* pool) {
  return 1.0 + gamma * largestRow(d, rows, s, true, pool);
}

double guardStiffening(const StiffnessRows& rows, const std::vector<Real>& s) {
  Real largest = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s[i])) return std::numeric_limits<Real>::infinity();  // a blown-up point
    largest = std::max(largest, rows.guard[i] * s[i]);
  }
  return largest;
}

}  // namespace mfem::sim::core
