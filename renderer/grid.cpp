#include "renderer/grid.h"

#include <algorithm>
#include <cmath>

#include "renderer/error.h"
#include "renderer/parallel_guard.h"

namespace tcvol {

namespace {
template <class T>
void summariseCodes(const T* v, Grid& g) {
  BrickRanges& b = g.bricks;
  const int B = BrickRanges::kBrickCells;
  const int cx = std::max(g.cx(), 1), cy = std::max(g.cy(), 1), cz = std::max(g.cz(), 1);
  b.bx = (cx + B - 1) / B;
  b.by = (cy + B - 1) / B;
  b.bz = (cz + B - 1) / B;
  const std::size_t n = static_cast<std::size_t>(b.bx) * b.by * b.bz;
  b.lo.assign(n, 0);
  b.hi.assign(n, 0);
  const std::size_t sy = static_cast<std::size_t>(g.nx), sz = sy * static_cast<std::size_t>(g.ny);
  ParallelGuard guard("grid.bricks");  // renderer/parallel_guard.h
#pragma omp parallel for schedule(dynamic, 1) collapse(2)
  for (int bk = 0; bk < b.bz; ++bk)
    for (int bj = 0; bj < b.by; ++bj) guard.run([&] {
      for (int bi = 0; bi < b.bx; ++bi) {
        const int i0 = bi * B, j0 = bj * B, k0 = bk * B;
        const int i1 = std::min(i0 + B, g.nx - 1), j1 = std::min(j0 + B, g.ny - 1), k1 = std::min(k0 + B, g.nz - 1);
        T mn = v[g.index(i0, j0, k0)], mx = mn;
        for (int k = k0; k <= k1; ++k)
          for (int j = j0; j <= j1; ++j) {
            const T* row = v + j * sy + k * sz;
            for (int i = i0; i <= i1; ++i) {
              mn = std::min(mn, row[i]);
              mx = std::max(mx, row[i]);
            }
          }
        const std::size_t idx = b.index(bi, bj, bk);
        b.lo[idx] = mn;
        b.hi[idx] = mx;
      }
    });
  guard.rethrow();
}
}  // namespace

Grid Grid::zeros(int nx, int ny, int nz, const glm::dvec3& spacing, VoxelCode code) {
  Grid g;
  g.nx = nx;
  g.ny = ny;
  g.nz = nz;
  g.spacing = spacing;
  g.code = code;
  g.scale = code == VoxelCode::U8 ? 1.f / 255.f : 1.f / 65535.f;
  const std::size_t bytes = checkedVolumeBytes({nx, ny, nz}, g.codeBytes());
  auto store = std::make_shared<std::vector<std::uint8_t>>(bytes, 0);
  g.writable_ = store->data();
  g.data_ = store->data();
  g.owner_ = std::move(store);
  g.summarise();
  return g;
}

std::uint32_t Grid::quantise(float v) const {
  const float c = std::min(std::max(v, 0.f), 1.f) * static_cast<float>(maxCode());
  return static_cast<std::uint32_t>(std::lround(c));
}

void Grid::setCode(std::size_t idx, std::uint32_t c) {
  if (!writable_) throw Error("internal: writing to a grid that shares its volume's voxels");
  if (code == VoxelCode::U8) static_cast<std::uint8_t*>(writable_)[idx] = static_cast<std::uint8_t>(c);
  else static_cast<std::uint16_t*>(writable_)[idx] = static_cast<std::uint16_t>(c);
}

void Grid::summarise() {
  if (!empty()) {
    if (code == VoxelCode::U8) summariseCodes(u8(), *this);
    else summariseCodes(u16(), *this);
  }
  summarised_ = true;
}

Grid normalisedGrid(const Volume& vol) {
  const int nx = static_cast<int>(vol.nx()), ny = static_cast<int>(vol.ny()), nz = static_cast<int>(vol.nz());
  const bool typeWindow8 = vol.type() == VoxelType::U8 && vol.windowLo() == 0 && vol.windowHi() == 255;
  const bool typeWindow16 = vol.type() == VoxelType::U16 && vol.windowLo() == 0 && vol.windowHi() == 65535;
  if (typeWindow8 || typeWindow16) {
    Grid g;
    g.nx = nx;
    g.ny = ny;
    g.nz = nz;
    g.spacing = vol.spacing();
    g.code = typeWindow8 ? VoxelCode::U8 : VoxelCode::U16;
    g.scale = typeWindow8 ? 1.f / 255.f : 1.f / 65535.f;
    auto bytes = vol.sharedBytes();
    g.data_ = bytes->data();
    g.owner_ = std::move(bytes);
    g.shared_ = true;
    g.summarise();
    return g;
  }
  Grid g = Grid::zeros(nx, ny, nz, vol.spacing(), VoxelCode::U16);
  const std::int64_t n = static_cast<std::int64_t>(vol.voxelCount());
  std::uint16_t* out = static_cast<std::uint16_t*>(g.writable_);
  ParallelGuard guard("grid.quantise");
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i)
    guard.run([&] { out[i] = static_cast<std::uint16_t>(std::lround(vol.value(static_cast<std::size_t>(i)) * 65535.0)); });
  guard.rethrow();
  g.summarise();
  return g;
}

glm::vec3 voxelGradient(const Grid& g, int i, int j, int k) {
  const int c[3] = {i, j, k}, n[3] = {g.nx, g.ny, g.nz};
  const std::size_t idx = g.index(i, j, k);
  const std::size_t stride[3] = {1, static_cast<std::size_t>(g.nx), static_cast<std::size_t>(g.nx) * g.ny};
  glm::vec3 out(0.f);
  for (int a = 0; a < 3; ++a) {
    if (n[a] < 2) continue;
    std::size_t lo = idx, hi = idx;
    float denom = static_cast<float>(g.spacing[a]);
    if (c[a] == 0) hi = idx + stride[a];
    else if (c[a] == n[a] - 1) lo = idx - stride[a];
    else {
      lo = idx - stride[a];
      hi = idx + stride[a];
      denom = static_cast<float>(2 * g.spacing[a]);
    }
    out[a] = (static_cast<float>(g.codeAt(hi)) - static_cast<float>(g.codeAt(lo))) * (g.scale / denom);
  }
  return out;
}

}  // namespace tcvol
