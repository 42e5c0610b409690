#include "io/den_format.h"

namespace tcvol::io_detail {
namespace {

// Field order after the version: nine triples, the warp count, the voxel count.
template <class F>
void forEachTriple(DenHeader& h, F&& f) {
  DenHeader::Triple* t[9] = {&h.origMin, &h.origMax, &h.origLen, &h.extrMin, &h.extrMax,
                             &h.extrLen, &h.mapMin,  &h.mapMax,  &h.mapLen};
  for (auto* p : t) f(*p);
}

}  // namespace

bool decodeDenHeader(const unsigned char (&in)[kDenHeaderBytes], DenHeader& out) {
  bool little;
  if (in[0] == 1 && in[1] == 0) little = true;
  else if (in[0] == 0 && in[1] == 1) little = false;
  else return false;
  std::size_t pos = 2;
  auto u16 = [&]() {
    unsigned a = in[pos], b = in[pos + 1];
    pos += 2;
    return static_cast<std::int16_t>(static_cast<std::uint16_t>(little ? a | (b << 8) : b | (a << 8)));
  };
  forEachTriple(out, [&](DenHeader::Triple& t) { for (auto& v : t) v = u16(); });
  out.warps = u16();
  std::uint32_t w = 0;
  for (int i = 0; i < 4; ++i) {
    std::uint32_t byte = in[pos + (little ? i : 3 - i)];
    w |= byte << (8 * i);
  }
  out.length = static_cast<std::int32_t>(w);
  return true;
}

void encodeDenHeader(const DenHeader& h, unsigned char (&out)[kDenHeaderBytes]) {
  std::size_t pos = 0;
  auto put16 = [&](std::int16_t v) {
    auto u = static_cast<std::uint16_t>(v);
    out[pos++] = static_cast<unsigned char>(u & 0xff);
    out[pos++] = static_cast<unsigned char>(u >> 8);
  };
  put16(static_cast<std::int16_t>(kDenVersion));
  DenHeader copy = h;
  forEachTriple(copy, [&](DenHeader::Triple& t) { for (auto v : t) put16(v); });
  put16(h.warps);
  auto u = static_cast<std::uint32_t>(h.length);
  for (int i = 0; i < 4; ++i) out[pos++] = static_cast<unsigned char>((u >> (8 * i)) & 0xff);
}

}  // namespace tcvol::io_detail
