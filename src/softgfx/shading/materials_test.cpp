// The one material-preparation rule: reflection parameters per material, a texture only where the
// material's index names a loaded image, each object's index kept, and an index naming no
// material rejected with the rasterizer's message.
#include <softgfx/shading/materials.h>

#include <string>

#include <gtest/gtest.h>

#include <softgfx/util/error.h>

namespace softgfx {
namespace {

Scene two_material_scene() {
  Scene s;
  s.ambient = {0.5, 0.5, 0.5};
  Material red;
  red.name = "red";
  red.color = {1, 0.5, 0.25};
  red.ka = 0.5;
  red.kd = 0.75;
  red.texture = 0;
  Material missing;
  missing.name = "missing texture";
  missing.texture = 3;  // the scene has one texture
  s.materials = {red, missing};
  Texture t;
  t.image = Image(2, 1, {0.25f, 0.5f, 1.0f, 1.0f});
  s.textures.push_back(t);
  SceneObject a, b;
  a.material = 1;
  b.material = 0;
  s.objects = {a, b};
  return s;
}

TEST(Materials, TableHoldsEachMaterialsParametersTextureAndEachObjectsIndex) {
  const MaterialTable<float> t = prepare_materials<float>(two_material_scene());
  ASSERT_EQ(t.surfaces.size(), 2u);
  ASSERT_EQ(t.textures.size(), 2u);
  // ka·I_a·O_d = 0.5 · 0.5 · (1, 0.5, 0.25) and kd·O_d = 0.75 · (1, 0.5, 0.25).
  EXPECT_FLOAT_EQ(t.surfaces[0].ambient.x, 0.25f);
  EXPECT_FLOAT_EQ(t.surfaces[0].ambient.y, 0.125f);
  EXPECT_FLOAT_EQ(t.surfaces[0].ambient.z, 0.0625f);
  EXPECT_FLOAT_EQ(t.surfaces[0].diffuse.x, 0.75f);
  EXPECT_FLOAT_EQ(t.surfaces[0].diffuse.z, 0.1875f);
  ASSERT_FALSE(t.textures[0].empty());
  EXPECT_EQ(t.textures[0].width(), 2);
  EXPECT_FLOAT_EQ(t.textures[0].texel(1, 0).y, 0.5f);
  EXPECT_TRUE(t.textures[1].empty()) << "texture index 3 of 1 texture: untextured";
  EXPECT_EQ(t.object_material, (std::vector<std::uint32_t>{1, 0}));
}

TEST(Materials, AnEmptyTextureImageIsUntextured) {
  Scene s = two_material_scene();
  s.textures[0].image = Image();
  EXPECT_TRUE(prepare_materials<double>(s).textures[0].empty());
}

TEST(Materials, AnObjectIndexNamingNoMaterialIsAnError) {
  Scene s = two_material_scene();
  s.objects[1].material = 2;  // two materials: 0 and 1
  try {
    prepare_materials<double>(s);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "mesh material index out of range");
    EXPECT_EQ(e.exit_status(), 2);
  }
  s.objects[1].material = 1;
  EXPECT_NO_THROW(check_material_indices(s));
  s.materials.clear();
  EXPECT_THROW(check_material_indices(s), Error) << "no materials: every object's index is out of range";
}

}  // namespace
}  // namespace softgfx
