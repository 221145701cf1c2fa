// The cloth's pattern: a texture with trims at the hems and scales between, a sheen, both
// carried through the .glb (an embedded PNG and KHR_materials_sheen) and read back the same.

#include "cast/costume_pattern.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "cast/asset_generator.h"
#include "cast/gltf_io.h"
#include "cast/groom.h"

namespace liondance::cast {
namespace {

std::array<std::uint8_t, 3> pixel(const TextureImage& t, int x, int y) {
  const std::size_t i = 3 * (std::size_t(y) * t.width + x);
  return {t.rgb[i], t.rgb[i + 1], t.rgb[i + 2]};
}

TEST(CostumePattern, HemsAreTrimmedAndTheBodyIsScaled) {
  const CostumeScheme& s = default_costume_scheme();
  const TextureImage t = cloth_texture(s, 512, 256);
  ASSERT_EQ(t.rgb.size(), 3u * 512 * 256);
  // The hem rows (v near 0 and 1) are the trim colour all along.
  for (int x = 0; x < 512; x += 17) {
    EXPECT_EQ(pixel(t, x, 2), pixel(t, 0, 2));
    EXPECT_EQ(pixel(t, x, 253), pixel(t, 0, 2));
  }
  // Between hem and spine, scales: many shades along a row.
  std::set<std::array<std::uint8_t, 3>> shades;
  for (int x = 0; x < 512; ++x)
    shades.insert(pixel(t, x, 64));
  EXPECT_GT(shades.size(), 20u);
  // Each scheme looks different.
  std::set<std::string> looks;
  for (const CostumeScheme& scheme : costume_schemes()) {
    const std::vector<std::uint8_t> rgb = cloth_texture(scheme, 64, 32).rgb;
    looks.insert(std::string(rgb.begin(), rgb.end()));
  }
  EXPECT_EQ(looks.size(), costume_schemes().size());
}

TEST(CostumePattern, TheTextureAndSheenTravelThroughTheGlb) {
  const CharacterAsset a = default_costume_asset();
  const CharacterAsset b = read_character_glb_bytes(character_glb_bytes(a), "costume");
  const auto cloth = [](const CharacterAsset& c) {
    return *std::find_if(c.materials.begin(), c.materials.end(),
                         [](const Material& m) { return m.name == "lion_cloth"; });
  };
  const Material ma = cloth(a), mb = cloth(b);
  ASSERT_TRUE(ma.base_color_texture);
  ASSERT_TRUE(mb.base_color_texture);
  EXPECT_EQ(mb.base_color_texture->width, ma.base_color_texture->width);
  EXPECT_EQ(mb.base_color_texture->height, ma.base_color_texture->height);
  const std::vector<std::uint8_t>&pa = ma.base_color_texture->rgb, &pb = mb.base_color_texture->rgb;
  ASSERT_EQ(pa.size(), pb.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < pa.size(); ++i)
    differ += pa[i] != pb[i];
  EXPECT_EQ(differ, 0u);
  EXPECT_EQ(mb.sheen_color, ma.sheen_color);
  EXPECT_EQ(mb.sheen_roughness, ma.sheen_roughness);
  EXPECT_GT(ma.sheen_color[0], 0.0f);
}

TEST(CostumePattern, ASchemeColoursTheHeadTheClothAndTheFur) {
  const CostumeScheme* black = find_costume_scheme("zhang_fei");
  ASSERT_NE(black, nullptr);
  EXPECT_EQ(find_costume_scheme("no such lion"), nullptr);
  const CharacterAsset a = generate_lion_costume(default_costume_bind_rig(), *black);
  const auto material = [&](const char* name) {
    return *std::find_if(a.materials.begin(), a.materials.end(),
                         [&](const Material& m) { return m.name == name; });
  };
  EXPECT_EQ(material("lion_fur").base_color[0], black->head[0]);
  EXPECT_EQ(material("lion_cloth").base_color_texture->name, "lion_cloth.zhang_fei");
  for (const GroomRegion& r : default_groom_regions(*black))
    if (r.name == "mane") {
      EXPECT_EQ(r.colour, black->fur);
    }
}

}  // namespace
}  // namespace liondance::cast
