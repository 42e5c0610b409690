#pragma once
// The VolPack .den density-file layout (internal to tcvol_io), as VolPack's example
// denfile.c reads and writes it: a 62-byte header of 16-bit fields and one 32-bit count,
// in the writer's byte order (the version field tells which), then nx*ny*nz bytes, x fastest.
#include <array>
#include <cstddef>
#include <cstdint>

namespace tcvol::io_detail {

constexpr std::size_t kDenHeaderBytes = 62;
constexpr std::uint16_t kDenVersion = 1;

struct DenHeader {
  using Triple = std::array<std::int16_t, 3>;
  Triple origMin{}, origMax{}, origLen{};  // the original data set
  Triple extrMin{}, extrMax{}, extrLen{};  // the part extracted from it
  Triple mapMin{}, mapMax{}, mapLen{};     // this file's grid: mapLen are the dims
  std::int16_t warps = 0;                  // warps since extraction
  std::int32_t length = 0;                 // voxel count, = mapLen product
};

// Decodes the header; returns false if the version field matches neither byte order.
bool decodeDenHeader(const unsigned char (&in)[kDenHeaderBytes], DenHeader& out);
// Encodes in little-endian order.
void encodeDenHeader(const DenHeader& h, unsigned char (&out)[kDenHeaderBytes]);

}  // namespace tcvol::io_detail
