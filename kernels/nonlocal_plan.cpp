#include "nonlocal_plan.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace gbdvib {

namespace {

// The screen's bins: side ℓ/2, so that the bins a cell's neighbourhood reaches are about the 5 × 5
// around its own (smaller bins bound the average tighter but cost more bins per neighbourhood).
// A bin's near bins are read off the CSR itself (the bins of its cells' neighbours), so they
// hold every neighbour by construction, with no distance test of their own to round.
void plan_screen_bins(NonlocalPlan& p, const std::vector<double>& cx, const std::vector<double>& cy, double length) {
  const std::size_t n = cx.size();
  const double side = 0.5 * length;
  std::unordered_map<long long, int> index;
  p.bin_of.resize(n);
  for (std::size_t g = 0; g < n; ++g) {
    const long long i = (long long)std::floor(cx[g] / side), j = (long long)std::floor(cy[g] / side);
    const auto it = index.emplace(i * 1000003LL + j, int(index.size())).first;
    p.bin_of[g] = it->second;
  }
  const std::size_t nbin = index.size();
  std::vector<std::vector<int>> cells(nbin), near(nbin);
  for (std::size_t g = 0; g < n; ++g) cells[std::size_t(p.bin_of[g])].push_back(int(g));
  for (std::size_t g = 0; g < n; ++g) {
    std::vector<int>& nb = near[std::size_t(p.bin_of[g])];
    for (int q = p.ptr[g]; q < p.ptr[g + 1]; ++q) nb.push_back(p.bin_of[std::size_t(p.idx[std::size_t(q)])]);
  }
  p.bin_ptr.assign(1, 0);
  p.near_ptr.assign(1, 0);
  for (std::size_t k = 0; k < nbin; ++k) {
    p.bin_cells.insert(p.bin_cells.end(), cells[k].begin(), cells[k].end());
    p.bin_ptr.push_back(int(p.bin_cells.size()));
    std::sort(near[k].begin(), near[k].end());
    near[k].erase(std::unique(near[k].begin(), near[k].end()), near[k].end());
    p.near_bins.insert(p.near_bins.end(), near[k].begin(), near[k].end());
    p.near_ptr.push_back(int(p.near_bins.size()));
  }
}

}  // namespace

NonlocalPlan plan_nonlocal(const ModelArrays& m, double length) {
  if (!(length > 0.0) || !std::isfinite(length))
    throw std::invalid_argument("plan_nonlocal: the nonlocal length must be a positive number of metres");
  std::vector<double> cx, cy, vol;
  for (const CellBlockArrays* b : {&m.tri_if, &m.quad_if})
    for (std::size_t c = 0; c < b->ncell; ++c) {
      double x = 0.0, y = 0.0;
      for (int a = 0; a < b->N; ++a) {
        x += m.x[std::size_t(b->nodes[c * std::size_t(b->N) + std::size_t(a)])];
        y += m.y[std::size_t(b->nodes[c * std::size_t(b->N) + std::size_t(a)])];
      }
      cx.push_back(x / b->N);
      cy.push_back(y / b->N);
      vol.push_back(b->volume[c]);
    }
  const std::size_t n = cx.size();
  // Buckets of side ℓ: a cell's neighbours are in its bucket and the eight around it.
  auto key = [&](long long i, long long j) { return i * 1000003LL + j; };
  auto bucket = [&](double v) { return (long long)std::floor(v / length); };
  std::unordered_map<long long, std::vector<int>> grid;
  for (std::size_t g = 0; g < n; ++g) grid[key(bucket(cx[g]), bucket(cy[g]))].push_back(int(g));
  NonlocalPlan p;
  p.ptr.reserve(n + 1);
  p.ptr.push_back(0);
  p.scale.resize(n);
  p.volume = vol;
  const double l2 = length * length;
  std::vector<int> near;
  for (std::size_t g = 0; g < n; ++g) {
    near.clear();
    const long long bi = bucket(cx[g]), bj = bucket(cy[g]);
    for (long long i = bi - 1; i <= bi + 1; ++i)
      for (long long j = bj - 1; j <= bj + 1; ++j) {
        const auto it = grid.find(key(i, j));
        if (it == grid.end()) continue;
        for (int h : it->second) {
          const double dx = cx[std::size_t(h)] - cx[g], dy = cy[std::size_t(h)] - cy[g];
          if (dx * dx + dy * dy <= l2) near.push_back(h);
        }
      }
    std::sort(near.begin(), near.end());  // a fixed order for the sums
    double vsum = 0.0;
    for (int h : near) vsum += vol[std::size_t(h)];
    p.idx.insert(p.idx.end(), near.begin(), near.end());
    p.ptr.push_back(int(p.idx.size()));
    p.scale[g] = vol[g] / vsum;  // g is its own neighbour: vsum ≥ V(g) > 0
    p.max_neighbours = std::max(p.max_neighbours, int(near.size()));
  }
  plan_screen_bins(p, cx, cy, length);
  return p;
}

}  // namespace gbdvib
