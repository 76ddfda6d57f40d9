#include <softgfx/raster2d/limits.h>

#include <string>

#include <softgfx/util/error.h>

namespace softgfx {

void check_coordinate(long long v, std::string_view what) {
  if (v < -kMaxCoordinate || v > kMaxCoordinate)
    fail_field(std::string(what), std::to_string(v) + " is out of range (at most 1e6 in magnitude)");
}

void check_radius(long long r, std::string_view what) {
  if (r < 0) fail_field(std::string(what), std::to_string(r) + " is negative");
  if (r > kMaxCoordinate) fail_field(std::string(what), std::to_string(r) + " is out of range (at most 1e6)");
}

void check_semi_axis(long long a, std::string_view what) {
  if (a < 0) fail_field(std::string(what), std::to_string(a) + " is negative");
  if (a > kMaxSemiAxis) fail_field(std::string(what), std::to_string(a) + " is out of range (at most 32767)");
}

void check_result_size(std::size_t pixels, std::string_view what) {
  if (pixels > kMaxResultPixels)
    fail_field(std::string(what), "the result would have " + std::to_string(pixels) +
         " pixels (at most 1e7)");
}

}  // namespace softgfx
