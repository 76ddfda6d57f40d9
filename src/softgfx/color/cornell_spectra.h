// The measured spectra of the Cornell box (cornell_spectra.cpp names the source): reflectances of
// the white, green and red surfaces every 4 nm from 400 to 700 nm, and the light's emission.
#pragma once

#include <array>
#include <cstddef>

#include <softgfx/color/spectrum.h>

namespace softgfx::cornell {

inline constexpr std::size_t kRows = 76;  // 400, 404, ..., 700 nm
inline constexpr double kFirstNm = 400, kStepNm = 4, kLastNm = 700;

extern const std::array<double, kRows> kWhite;
extern const std::array<double, kRows> kGreen;
extern const std::array<double, kRows> kRed;

// A reflectance as a spectrum over 360–830 nm: the table, its end values held outside 400–700 nm.
inline Spectrum reflectance(const std::array<double, kRows>& table) {
  std::vector<SpectralPoint> p;
  p.push_back({360, table.front()});
  for (std::size_t i = 0; i < kRows; ++i) p.push_back({kFirstNm + kStepNm * static_cast<double>(i), table[i]});
  p.push_back({830, table.back()});
  return Spectrum::table(std::move(p));
}
// The light's relative emission, piecewise linear through 400:0, 500:8, 600:15.6, 700:18.4, and
// 18.4 held from 700 to 830 nm (0 below 400 nm, where the data start at 0).
inline Spectrum light() { return Spectrum::table({{400, 0}, {500, 8}, {600, 15.6}, {700, 18.4}, {830, 18.4}}); }

}  // namespace softgfx::cornell
