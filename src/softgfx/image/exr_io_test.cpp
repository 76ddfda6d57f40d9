// EXR writing, read back with the OpenEXR library: values above 1 and below 0 kept exactly
// (linear float, no clamping), the Z channel, row order (row 0 at the top), and the errors.
#include <softgfx/image/exr_io.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>

#include <softgfx/image/image_io.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

float channel_at(const std::string& file, const char* name, int i, int j) {
  Imf::InputFile in(file.c_str());
  const Imath::Box2i dw = in.header().dataWindow();
  const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
  std::vector<float> v(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), -7.0f);
  Imf::FrameBuffer fb;
  fb.insert(name, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(v.data()), sizeof(float), sizeof(float) * w));
  in.setFrameBuffer(fb);
  in.readPixels(dw.min.y, dw.max.y);
  return v[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i)];
}

TEST(ExrIo, LinearValuesRowOrderAndDepthReadBack) {
  Image img(3, 2);
  img.row(0)[2] = {2.5f, -0.25f, 1e-3f, 1};  // top right
  img.row(1)[0] = {0.125f, 16.0f, 0.5f, 1};  // bottom left
  std::vector<float> depth = {1, 2, 3, 4, 5, std::numeric_limits<float>::infinity()};
  const std::string file = ::testing::TempDir() + "softgfx_exr_test.exr";
  write_exr(img, file, &depth);
  EXPECT_EQ(channel_at(file, "R", 2, 0), 2.5f);
  EXPECT_EQ(channel_at(file, "G", 2, 0), -0.25f);
  EXPECT_EQ(channel_at(file, "B", 2, 0), 1e-3f);
  EXPECT_EQ(channel_at(file, "G", 0, 1), 16.0f);
  EXPECT_EQ(channel_at(file, "Z", 1, 0), 2.0f);
  EXPECT_TRUE(std::isinf(channel_at(file, "Z", 2, 1)));
  {
    Imf::InputFile in(file.c_str());
    EXPECT_EQ(in.header().channels().findChannel("A"), nullptr);  // RGB (+ Z), no alpha
  }
  // write_image by extension writes the same colours, without Z.
  const std::string plain = ::testing::TempDir() + "softgfx_exr_plain.EXR";
  write_image(img, plain);
  EXPECT_EQ(channel_at(plain, "R", 0, 1), 0.125f);
  {
    Imf::InputFile in(plain.c_str());
    EXPECT_EQ(in.header().channels().findChannel("Z"), nullptr);
  }
  EXPECT_TRUE(is_exr_path("a/b.exr"));
  EXPECT_FALSE(is_exr_path("a.exr/b.png"));
  std::filesystem::remove(file);
  std::filesystem::remove(plain);
}

TEST(ExrIo, ErrorsLeaveNoFile) {
  const Image img(2, 2);
  const std::vector<float> wrong(3, 1.0f);
  const std::string file = ::testing::TempDir() + "softgfx_exr_wrong.exr";
  try {
    write_exr(img, file, &wrong);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_status(), 2);
  }
  EXPECT_FALSE(std::filesystem::exists(file));
  try {
    write_exr(img, "/nonexistent-softgfx-dir/x.exr");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_status(), 1);
  }
}

}  // namespace
}  // namespace softgfx
