#include "parallel/icet_compositor.h"

#include <algorithm>
#include <cmath>

#include <IceT.h>
#include <IceTMPI.h>
#include <mpi.h>

#include "renderer/error.h"

namespace tcvol {

struct IceTCompositor::Impl {
  IceTCommunicator comm = nullptr;
  IceTContext context = nullptr;
  CompositeFormat format = CompositeFormat::Float;
  int width = -1, height = -1;
  std::vector<unsigned char> bytes;  // the 8-bit partial
};

IceTCompositor::IceTCompositor(CompositeFormat format) : impl_(std::make_unique<Impl>()) {
  impl_->format = format;
  impl_->comm = icetCreateMPICommunicator(MPI_COMM_WORLD);
  impl_->context = icetCreateContext(impl_->comm);
  icetDiagnostics(ICET_DIAG_ERRORS | ICET_DIAG_ROOT_NODE);
  // One tile, the whole image, shown on rank 0. Sequential with a single tile is IceT's
  // single-image compositing; AUTOMATIC picks radix-k or binary swap by the process count.
  icetStrategy(ICET_STRATEGY_SEQUENTIAL);
  icetSingleImageStrategy(ICET_SINGLE_IMAGE_STRATEGY_AUTOMATIC);
  icetSetColorFormat(format == CompositeFormat::Float ? ICET_IMAGE_COLOR_RGBA_FLOAT : ICET_IMAGE_COLOR_RGBA_UBYTE);
  icetSetDepthFormat(ICET_IMAGE_DEPTH_NONE);
  icetCompositeMode(ICET_COMPOSITE_MODE_BLEND);
  icetEnable(ICET_ORDERED_COMPOSITE);
  // Background 0 inside IceT; rank 0 adds the real one (see composite()).
  icetDisable(ICET_CORRECT_COLORED_BACKGROUND);
}

IceTCompositor::~IceTCompositor() {
  if (impl_->context) icetDestroyContext(impl_->context);
  if (impl_->comm) icetDestroyMPICommunicator(impl_->comm);
}

std::string IceTCompositor::strategyName() const {
  icetSetContext(impl_->context);
  return std::string(icetGetStrategyName()) + " / " + icetGetSingleImageStrategyName();
}

void IceTCompositor::composite(const Image& partial, const std::vector<int>& order, const float background[3],
                               Image& out) {
  icetSetContext(impl_->context);
  Impl& m = *impl_;
  if (partial.width != m.width || partial.height != m.height) {
    icetResetTiles();
    icetAddTile(0, 0, partial.width, partial.height, 0);
    m.width = partial.width;
    m.height = partial.height;
  }
  icetCompositeOrder(order.data());
  const IceTDouble identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const IceTFloat zero[4] = {0, 0, 0, 0};
  const std::size_t n = static_cast<std::size_t>(partial.width) * partial.height;
  const void* colour = partial.rgba.data();
  if (m.format == CompositeFormat::U8) {
    m.bytes.resize(n * 4);
    for (std::size_t i = 0; i < n * 4; ++i)
      m.bytes[i] = static_cast<unsigned char>(std::lround(255.f * std::clamp(partial.rgba[i], 0.f, 1.f)));
    colour = m.bytes.data();
  }
  IceTImage result = icetCompositeImage(colour, nullptr, nullptr, identity, identity, zero);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  out = Image();
  if (rank != 0) return;
  if (icetImageIsNull(result) || icetImageGetWidth(result) != partial.width ||
      icetImageGetHeight(result) != partial.height)
    throw Error("IceT returned no composited image on rank 0");
  out = Image(partial.width, partial.height);
  if (m.format == CompositeFormat::Float) {
    const IceTFloat* c = icetImageGetColorcf(result);
    std::copy(c, c + n * 4, out.rgba.begin());
  } else {
    const IceTUByte* c = icetImageGetColorcub(result);
    for (std::size_t i = 0; i < n * 4; ++i) out.rgba[i] = static_cast<float>(c[i]) / 255.f;
  }
  // The traversal's background: C + (1 - A) bg, the same arithmetic (renderer/traversal.cpp).
  for (std::size_t i = 0; i < n; ++i) {
    float* p = &out.rgba[i * 4];
    for (int k = 0; k < 3; ++k) p[k] = p[k] + (1.f - p[3]) * background[k];
  }
}

}  // namespace tcvol
