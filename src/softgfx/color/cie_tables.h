// The CIE tables the colorimetry uses (cie_tables.cpp names their sources): the 1931 2° observer's
// colour-matching functions and illuminant D65, both sampled at 360, 365, ..., 830 nm.
#pragma once

#include <array>
#include <cstddef>

namespace softgfx::cie {

inline constexpr std::size_t kTableRows = 95;  // 360..830 nm every 5 nm
inline constexpr double kTableFirstNm = 360;
inline constexpr double kTableStepNm = 5;
inline constexpr double kTableLastNm = 830;

struct CmfRow {
  double nm, x, y, z;
};

extern const std::array<CmfRow, kTableRows> kCie1931;
extern const std::array<double, kTableRows> kD65;  // at kCie1931[i].nm

}  // namespace softgfx::cie
