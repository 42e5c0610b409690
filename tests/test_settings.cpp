// The change signal's ground: every field of Settings is in the one field list, changes
// equality, the JSON form and exactly the comparisons of its roles.
#include <gtest/gtest.h>

#include <set>

#include "io/settings_json.h"
#include "renderer/settings.h"
#include "tests/settings_fields.h"

using namespace tcvol;
using namespace tcvol::test;

namespace {

TEST(Settings, TheFieldListHasEveryFieldOnceWithARole) {
  EXPECT_EQ(visitedSettingsFields(), kSettingsFields);
  std::set<std::string> names;
  Settings s;
  forEachSettingsField(s, [&](const char* name, auto&, unsigned roles) {
    EXPECT_TRUE(names.insert(name).second) << name;
    EXPECT_NE(roles & kRoleAll, 0u) << name;
    EXPECT_EQ(roles & ~kRoleAll, 0u) << name;
  });
}

TEST(Settings, EveryFieldChangesEqualityAndItsRolesOnly) {
  const Settings base;
  EXPECT_TRUE(base == Settings{});
  EXPECT_TRUE(sameFields(base, base, kRoleAll));
  for (int k = 0; k < kSettingsFields; ++k) {
    std::string name;
    unsigned roles = 0;
    const Settings changed = withFieldChanged(base, k, &name, &roles);
    EXPECT_FALSE(changed == base) << name;
    EXPECT_FALSE(sameFields(base, changed, roles)) << name;
    EXPECT_FALSE(sameFields(base, changed, kRoleAll)) << name;
    EXPECT_TRUE(sameFields(base, changed, kRoleAll & ~roles)) << name;
  }
}

TEST(Settings, TheJsonFormHasEveryField) {
  Settings base;
  base.threads = 1;  // threads are written as used: 0 would be this machine's core count
  const nlohmann::json j0 = settingsJson(base);
  EXPECT_EQ(j0.size(), static_cast<std::size_t>(kSettingsFields));
  for (int k = 0; k < kSettingsFields; ++k) {
    std::string name;
    const Settings changed = withFieldChanged(base, k, &name);
    const nlohmann::json j = settingsJson(changed);
    ASSERT_TRUE(j.contains(name)) << name;
    EXPECT_NE(j.at(name), j0.at(name)) << name;
  }
}

TEST(Settings, TheJsonFormWritesValuesAsRendered) {
  Settings s;
  s.mode = RenderMode::Reference;
  s.threads = 3;
  s.background[1] = 0.5f;
  const nlohmann::json j = settingsJson(s);
  EXPECT_DOUBLE_EQ(j.at("step").get<double>(), 1.0 / 16);  // the reference's default step
  EXPECT_DOUBLE_EQ(j.at("ert").get<double>(), 1.0);        // the reference never stops early
  EXPECT_EQ(j.at("threads").get<int>(), 3);
  EXPECT_EQ(j.at("mode").get<std::string>(), "reference");
  EXPECT_EQ(j.at("background"), nlohmann::json({0.0, 0.5, 0.0}));
}

}  // namespace
