#include "renderer/volume.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

namespace tcvol {

const char* voxelTypeName(VoxelType t) {
  switch (t) {
    case VoxelType::U8: return "u8";
    case VoxelType::U16: return "u16";
    case VoxelType::I16: return "i16";
    case VoxelType::F32: return "f32";
  }
  return "?";
}

const char* patientSpaceName(PatientSpace s) {
  switch (s) {
    case PatientSpace::None: return "none";
    case PatientSpace::Unlabeled: return "unlabeled";
    case PatientSpace::RAS: return "RAS";
    case PatientSpace::LPS: return "LPS";
  }
  return "?";
}

std::size_t voxelTypeSize(VoxelType t) {
  switch (t) {
    case VoxelType::U8: return 1;
    case VoxelType::U16: return 2;
    case VoxelType::I16: return 2;
    case VoxelType::F32: return 4;
  }
  return 1;
}

VoxelType parseVoxelType(const std::string& name) {
  if (name == "u8" || name == "uint8") return VoxelType::U8;
  if (name == "u16" || name == "uint16") return VoxelType::U16;
  if (name == "i16" || name == "int16") return VoxelType::I16;
  if (name == "f32" || name == "float32" || name == "float") return VoxelType::F32;
  throw Error("unknown voxel type '" + name + "' (expected u8, u16, i16 or f32)");
}

std::size_t physicalMemoryBytes() {
  long pages = sysconf(_SC_PHYS_PAGES);
  long page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return std::size_t(1) << 34;  // assume 16 GiB if unknown
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(page);
}

std::size_t checkedVolumeBytes(const Dims& dims, std::size_t bytesPerVoxel) {
  std::ostringstream d;
  d << dims[0] << "x" << dims[1] << "x" << dims[2];
  for (auto n : dims)
    if (n < 1) throw Error("invalid volume dimensions " + d.str() + ": each must be at least 1");
  constexpr std::uint64_t kMax = std::numeric_limits<std::int32_t>::max();
  for (auto n : dims)
    if (static_cast<std::uint64_t>(n) > kMax)
      throw Error("invalid volume dimensions " + d.str() + ": an axis exceeds 2^31-1 voxels");
  unsigned __int128 total = static_cast<unsigned __int128>(dims[0]) * dims[1] * dims[2] * bytesPerVoxel;
  // The renderer keeps a float copy and per-cell data beside the raw voxels: refuse what
  // cannot fit in this machine's memory at all.
  unsigned __int128 need = total + static_cast<unsigned __int128>(dims[0]) * dims[1] * dims[2] * 8;
  if (need > physicalMemoryBytes()) {
    std::ostringstream m;
    m << "volume " << d.str() << " needs about " << static_cast<double>(need) / (1 << 30)
      << " GiB, more than this machine's " << static_cast<double>(physicalMemoryBytes()) / (1 << 30)
      << " GiB of memory";
    throw Error(m.str());
  }
  return static_cast<std::size_t>(total);
}

Volume::Volume(VoxelType type, const Dims& dims, const glm::dvec3& spacing) : type_(type), dims_(dims) {
  std::size_t n = checkedVolumeBytes(dims, voxelTypeSize(type));
  setSpacing(spacing);
  data_ = std::make_shared<ByteBuffer>(n);
}

void Volume::detach() {
  if (data_.use_count() > 1) data_ = std::make_shared<ByteBuffer>(*data_);
}

void Volume::setSpacing(const glm::dvec3& s) {
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(s[a]) || !(s[a] > 0))
      throw Error("invalid voxel spacing: each component must be finite and > 0");
  spacing_ = s;
}

void Volume::setPlacement(const Placement& p) {
  for (int c = 0; c < 3; ++c) {
    double len2 = 0;
    for (int r = 0; r < 3; ++r) {
      if (!std::isfinite(p.direction[c][r])) throw Error("invalid placement: a direction cosine is not finite");
      len2 += p.direction[c][r] * p.direction[c][r];
    }
    if (std::fabs(std::sqrt(len2) - 1.0) > 1e-3)
      throw Error("invalid placement: the direction of axis " + std::to_string(c) + " is not a unit vector");
    if (!std::isfinite(p.origin[c])) throw Error("invalid placement: the origin is not finite");
  }
  placement_ = p;
}

double Volume::raw(std::size_t idx) const {
  const std::uint8_t* p = data_->data() + idx * voxelTypeSize(type_);
  switch (type_) {
    case VoxelType::U8: return *p;
    case VoxelType::U16: { std::uint16_t x; std::memcpy(&x, p, 2); return x; }
    case VoxelType::I16: { std::int16_t x; std::memcpy(&x, p, 2); return x; }
    case VoxelType::F32: { float x; std::memcpy(&x, p, 4); return x; }
  }
  return 0;
}

void Volume::setRaw(std::size_t idx, double value) {
  detach();
  std::uint8_t* p = data_->data() + idx * voxelTypeSize(type_);
  switch (type_) {
    case VoxelType::U8: *p = static_cast<std::uint8_t>(value); break;
    case VoxelType::U16: { auto x = static_cast<std::uint16_t>(value); std::memcpy(p, &x, 2); break; }
    case VoxelType::I16: { auto x = static_cast<std::int16_t>(value); std::memcpy(p, &x, 2); break; }
    case VoxelType::F32: { auto x = static_cast<float>(value); std::memcpy(p, &x, 4); break; }
  }
}

namespace {

// Min and max of n integers: chunks of one pass the compiler vectorises, in parallel (a 1 GB
// u8 volume in well under a second, where a per-voxel raw() took seconds). Exact, so the
// result does not depend on the thread count.
template <class T>
void integerRange(const T* p, std::size_t n, double& mn, double& mx) {
  if (n == 0) return;
  constexpr std::size_t kChunk = std::size_t(1) << 20;
  const std::int64_t chunks = static_cast<std::int64_t>((n + kChunk - 1) / kChunk);
  T lo = p[0], hi = p[0];
#pragma omp parallel for schedule(static) reduction(min : lo) reduction(max : hi) if (chunks > 1)
  for (std::int64_t c = 0; c < chunks; ++c) {
    const std::size_t b = static_cast<std::size_t>(c) * kChunk, e = std::min(n, b + kChunk);
    T l = p[b], h = p[b];
    for (std::size_t i = b; i < e; ++i) {
      l = p[i] < l ? p[i] : l;
      h = p[i] > h ? p[i] : h;
    }
    lo = l < lo ? l : lo;
    hi = h > hi ? h : hi;
  }
  mn = lo;
  mx = hi;
}

// The same for floats, counting the non-finite values (skipped).
void floatRange(const float* p, std::size_t n, double& mn, double& mx, std::size_t& bad) {
  constexpr std::size_t kChunk = std::size_t(1) << 20;
  const std::int64_t chunks = static_cast<std::int64_t>((n + kChunk - 1) / kChunk);
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  std::size_t nonFinite = 0;
#pragma omp parallel for schedule(static) reduction(min : lo) reduction(max : hi) reduction(+ : nonFinite) if (chunks > 1)
  for (std::int64_t c = 0; c < chunks; ++c) {
    const std::size_t b = static_cast<std::size_t>(c) * kChunk, e = std::min(n, b + kChunk);
    for (std::size_t i = b; i < e; ++i) {
      if (!std::isfinite(p[i])) {
        ++nonFinite;
        continue;
      }
      lo = std::min(lo, p[i]);
      hi = std::max(hi, p[i]);
    }
  }
  mn = lo;
  mx = hi;
  bad = nonFinite;
}

}  // namespace

void Volume::updateStatistics() {
  double mn = std::numeric_limits<double>::infinity(), mx = -mn;
  std::size_t bad = 0;
  const std::size_t n = voxelCount();
  const std::uint8_t* b = data_->data();  // read only: no detach
  switch (type_) {
    case VoxelType::U8: integerRange(b, n, mn, mx); break;
    case VoxelType::U16: integerRange(reinterpret_cast<const std::uint16_t*>(b), n, mn, mx); break;
    case VoxelType::I16: integerRange(reinterpret_cast<const std::int16_t*>(b), n, mn, mx); break;
    case VoxelType::F32: floatRange(reinterpret_cast<const float*>(b), n, mn, mx, bad); break;
  }
  if (bad == n) mn = mx = 0;
  dataMin_ = mn;
  dataMax_ = mx;
  nonFinite_ = bad;
  if (windowSet_) return;
  switch (type_) {
    case VoxelType::U8: lo_ = 0; hi_ = 255; break;
    case VoxelType::U16: lo_ = 0; hi_ = 65535; break;
    default: lo_ = mn; hi_ = mx; break;
  }
  invRange_ = hi_ > lo_ ? 1.0 / (hi_ - lo_) : 0.0;
}

void Volume::setWindow(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo))
    throw Error("invalid value window: need finite LO < HI");
  lo_ = lo;
  hi_ = hi;
  invRange_ = 1.0 / (hi - lo);
  windowSet_ = true;
}

glm::dvec3 Volume::voxelPosition(double i, double j, double k) const {
  return {(i - (dims_[0] - 1) * 0.5) * spacing_.x, (j - (dims_[1] - 1) * 0.5) * spacing_.y,
          (k - (dims_[2] - 1) * 0.5) * spacing_.z};
}

glm::dvec3 Volume::halfExtent() const {
  return {(dims_[0] - 1) * 0.5 * spacing_.x, (dims_[1] - 1) * 0.5 * spacing_.y, (dims_[2] - 1) * 0.5 * spacing_.z};
}

}  // namespace tcvol
