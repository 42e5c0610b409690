#pragma once
// A scalar volume as it came from disk (u8, u16, i16 or f32), with its spacing and the
// value window that normalises it (docs/rendering-model.md section 1).
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "renderer/byte_buffer.h"
#include "renderer/error.h"

namespace tcvol {

enum class VoxelType { U8, U16, I16, F32 };

const char* voxelTypeName(VoxelType t);
std::size_t voxelTypeSize(VoxelType t);
VoxelType parseVoxelType(const std::string& name);  // "u8", "u16", "i16", "f32"; throws Error

using Dims = std::array<std::int64_t, 3>;

// Bytes needed for nx*ny*nz voxels of `bytesPerVoxel`, with overflow and absurdity checks.
// Throws Error with a clear message when the size cannot be held on this machine.
std::size_t checkedVolumeBytes(const Dims& dims, std::size_t bytesPerVoxel);
// Physical memory of this machine in bytes (the ceiling for any one allocation we plan).
std::size_t physicalMemoryBytes();

// Where the file places the grid in patient (scanner) space, docs/file-formats.md: the
// centre of voxel (i, j, k) lies at origin + direction * (spacing * (i, j, k)), in the
// coordinate convention the file uses. The renderer ignores it (it centres the grid on the
// world origin, axis-aligned); it is carried for `tcvol info`, conversion and the viewer.
// None: the file gives no placement (identity, origin 0). Unlabeled: it gives origin and
// directions without an anatomical convention (VTK image data).
enum class PatientSpace { None, Unlabeled, RAS, LPS };
const char* patientSpaceName(PatientSpace s);  // "none", "unlabeled", "RAS", "LPS"

struct Placement {
  PatientSpace space = PatientSpace::None;
  glm::dmat3 direction{1.0};  // columns: the unit vectors of the i, j and k axes
  glm::dvec3 origin{0.0};     // centre of voxel (0, 0, 0)
  bool operator==(const Placement&) const = default;
};

class Volume {
 public:
  Volume() = default;
  // Zero-filled volume; validates dims (each >= 1) and memory before allocating. The zeros
  // cost nothing (renderer/byte_buffer.h): a reader that writes every byte touches each page once.
  Volume(VoxelType type, const Dims& dims, const glm::dvec3& spacing = {1, 1, 1});

  VoxelType type() const { return type_; }
  const Dims& dims() const { return dims_; }
  std::int64_t nx() const { return dims_[0]; }
  std::int64_t ny() const { return dims_[1]; }
  std::int64_t nz() const { return dims_[2]; }
  std::size_t voxelCount() const { return static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]); }
  const glm::dvec3& spacing() const { return spacing_; }
  void setSpacing(const glm::dvec3& s);  // each component finite and > 0, else Error
  const Placement& placement() const { return placement_; }
  // Direction columns finite and of unit length (within 1e-3), origin finite, else Error.
  void setPlacement(const Placement& p);

  // The voxels as stored. Copies of a Volume share them until one is written to (the
  // non-const bytes() and setRaw() detach first), so a level-0 grid can alias the bytes of
  // the volume it came from instead of holding a second copy (docs/renderer.md, "Storage").
  std::uint8_t* bytes() { detach(); return data_->data(); }
  const std::uint8_t* bytes() const { return data_->data(); }
  std::size_t byteCount() const { return data_ ? data_->size() : 0; }
  // The shared storage itself, for aliasing without a copy.
  std::shared_ptr<const ByteBuffer> sharedBytes() const { return data_; }

  std::size_t index(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return static_cast<std::size_t>(i + dims_[0] * (j + dims_[1] * k));
  }
  // Raw value as stored (converted to double); NaN stays NaN.
  double raw(std::size_t idx) const;
  void setRaw(std::size_t idx, double value);  // converts (no clamping checks beyond the type)

  // The window [lo, hi]. updateStatistics() must run after the data is filled; it sets the
  // default window (type range for u8/u16, finite min/max for i16/f32) unless one was set.
  void updateStatistics();
  void setWindow(double lo, double hi);  // lo < hi, finite, else Error
  double windowLo() const { return lo_; }
  double windowHi() const { return hi_; }
  double dataMin() const { return dataMin_; }  // finite min/max of the raw data
  double dataMax() const { return dataMax_; }
  std::size_t nonFiniteCount() const { return nonFinite_; }

  // Normalised value (docs/rendering-model.md section 1): clamp((raw - lo) / (hi - lo), 0, 1); 0 for a constant
  // window or a non-finite voxel.
  double value(std::size_t idx) const {
    double r = raw(idx);
    if (!(r == r) || r - r != 0.0 || !(hi_ > lo_)) return 0.0;  // NaN, Inf, constant
    double v = (r - lo_) * invRange_;
    return v < 0 ? 0 : (v > 1 ? 1 : v);
  }
  double value(std::int64_t i, std::int64_t j, std::int64_t k) const { return value(index(i, j, k)); }

  // World position of voxel (i, j, k): the grid is centred on the origin.
  glm::dvec3 voxelPosition(double i, double j, double k) const;
  // Half-extent of the box spanned by the voxel centres.
  glm::dvec3 halfExtent() const;

 private:
  VoxelType type_ = VoxelType::U8;
  Dims dims_{0, 0, 0};
  glm::dvec3 spacing_{1, 1, 1};
  Placement placement_;
  void detach();
  std::shared_ptr<ByteBuffer> data_ = std::make_shared<ByteBuffer>();
  double lo_ = 0, hi_ = 1, invRange_ = 1;
  bool windowSet_ = false;
  double dataMin_ = 0, dataMax_ = 0;
  std::size_t nonFinite_ = 0;
};

}  // namespace tcvol
