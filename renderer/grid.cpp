#include "renderer/grid.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <omp.h>

#include "renderer/error.h"
#include "renderer/parallel_guard.h"

namespace tcvol {

namespace {
// The brick ranges, one row of bricks (bj, bk) at a time: the element-wise min and max of the
// row's 9 x 9 voxel lines (a vectorised pass over contiguous bytes), then each brick's range
// from its 9 columns of those. Min and max are exact, so the result does not depend on the
// order or the thread count.
// lo = min(lo, line), hi = max(hi, line), element-wise (restrict parameters: vectorised).
template <class T>
void minMaxInto(T* __restrict lo, T* __restrict hi, const T* __restrict line, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    lo[i] = std::min(lo[i], line[i]);
    hi[i] = std::max(hi[i], line[i]);
  }
}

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
  const std::size_t nx = static_cast<std::size_t>(g.nx);
  const std::size_t sy = nx, sz = sy * static_cast<std::size_t>(g.ny);
  const int rows = b.by * b.bz;
  const int threads = std::max(1, std::min(omp_get_max_threads(), rows));
  std::vector<std::vector<T>> lineLo(static_cast<std::size_t>(threads), std::vector<T>(nx)), lineHi = lineLo;
  ParallelGuard guard("grid.bricks");  // renderer/parallel_guard.h
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int row = 0; row < rows; ++row) guard.run([&] {
    const int bj = row % b.by, bk = row / b.by;
    T* lo = lineLo[static_cast<std::size_t>(omp_get_thread_num())].data();
    T* hi = lineHi[static_cast<std::size_t>(omp_get_thread_num())].data();
    const int j0 = bj * B, k0 = bk * B;
    const int j1 = std::min(j0 + B, g.ny - 1), k1 = std::min(k0 + B, g.nz - 1);
    bool first = true;
    for (int k = k0; k <= k1; ++k)
      for (int j = j0; j <= j1; ++j) {
        const T* line = v + static_cast<std::size_t>(j) * sy + static_cast<std::size_t>(k) * sz;
        if (first) {
          std::copy(line, line + nx, lo);
          std::copy(line, line + nx, hi);
          first = false;
          continue;
        }
        minMaxInto(lo, hi, line, nx);
      }
    for (int bi = 0; bi < b.bx; ++bi) {
      const int i0 = bi * B, i1 = std::min(i0 + B, g.nx - 1);
      T mn = lo[i0], mx = hi[i0];
      for (int i = i0 + 1; i <= i1; ++i) {
        mn = std::min(mn, lo[i]);
        mx = std::max(mx, hi[i]);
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
  auto store = std::make_shared<ByteBuffer>(bytes);  // zeros without a pass (renderer/byte_buffer.h)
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
