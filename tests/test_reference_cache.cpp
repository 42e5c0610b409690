// The reference cache: keys change with every setting that changes the image; files round-trip.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "bench/reference_cache.h"
#include "io/builtin_datasets.h"
#include "tests/test_util.h"

using namespace tcvol;
using namespace tcvol::bench;

namespace {

ReferenceKey baseKey() {
  ReferenceKey k;
  k.dataset = "efield";
  k.volumeHash = 42;
  k.tf = TransferFunction::fromSpec("efield").points();
  k.view.azimuth = 60;
  k.view.elevation = 20;
  k.width = 32;
  k.height = 24;
  return k;
}

// A folder path that does not exist yet (the cache makes it).
std::filesystem::path absentDir(const std::string& name) {
  auto d = test::outputDir() / name;
  std::filesystem::remove_all(d);
  return d;
}

}  // namespace

TEST(ReferenceCache, EverySettingChangesTheKey) {
  const ReferenceKey k = baseKey();
  const std::uint64_t h = keyHash(k);
  auto changed = [&](auto edit) {
    ReferenceKey m = baseKey();
    edit(m);
    return keyHash(m) != h && cacheFileName(m) != cacheFileName(k);
  };
  EXPECT_TRUE(changed([](ReferenceKey& m) { m.volumeHash = 43; }));
  EXPECT_TRUE(changed([](ReferenceKey& m) { m.tf[1].a += 0.01; }));
  EXPECT_TRUE(changed([](ReferenceKey& m) { m.view.azimuth = 70; }));
  EXPECT_TRUE(changed([](ReferenceKey& m) { m.view.elevation = 21; }));
  EXPECT_TRUE(changed([](ReferenceKey& m) { m.view.zoom = 2; }));
  EXPECT_TRUE(changed([](ReferenceKey& m) { m.width = 33; }));
  EXPECT_TRUE(changed([](ReferenceKey& m) { m.shading = true; }));
  EXPECT_TRUE(changed([](ReferenceKey& m) { m.step = 1.0 / 8; }));
  EXPECT_TRUE(changed([](ReferenceKey& m) { m.background[2] = 1; }));
  EXPECT_EQ(keyHash(baseKey()), h);  // and it is deterministic
  EXPECT_EQ(cacheFileName(k).rfind("efield-32x24-flat-az060-el20-", 0), 0u);
}

TEST(ReferenceCache, VolumeHashSeesTheContents) {
  Volume a = makeBuiltin("efield"), b = makeBuiltin("efield");
  EXPECT_EQ(hashVolume(a), hashVolume(b));
  b.setRaw(1234, b.raw(1234) + 1);
  EXPECT_NE(hashVolume(a), hashVolume(b));
  Volume c = makeBuiltin("efield");
  c.setWindow(10, 200);
  EXPECT_NE(hashVolume(a), hashVolume(c));
}

TEST(ReferenceCache, RendersOnceThenLoads) {
  ReferenceCache cache(absentDir("reference-cache").string());
  ReferenceKey k = baseKey();
  int renders = 0;
  auto render = [&] {
    ++renders;
    Image img(k.width, k.height);
    for (std::size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = static_cast<float>(i % 7) / 7.f;
    return img;
  };
  Image first = cache.getOrRender(k, render);
  Image second = cache.getOrRender(k, render);
  EXPECT_EQ(renders, 1);
  EXPECT_EQ(cache.hits(), 1);
  EXPECT_EQ(cache.misses(), 1);
  EXPECT_TRUE(test::identical(first, second));  // what a run compares against does not depend on the cache state
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(cache.path(k)).replace_extension(".txt")));

  // A truncated file is rendered again, not trusted.
  { std::ofstream(cache.path(k), std::ios::trunc) << "PF\n32 24\n-1.0\n"; }
  cache.getOrRender(k, render);
  EXPECT_EQ(renders, 2);
}
