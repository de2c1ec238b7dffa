// The band of consistent pairs in numbers and words, on regions of known shape: a band along
// mu_r (mu_s determined), one along mu_s, a diagonal band (neither) and a small patch (both).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "study/band_summary.hpp"

namespace repose {
namespace {

constexpr int kGrid = 41;
const FrictionBox kBox{0.1, 0.6, 0.05, 0.55};

// The grid points of kBox where `inside` holds.
std::vector<FrictionPoint> region_where(const std::function<bool(double, double)>& inside) {
  std::vector<FrictionPoint> r;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const double s = kBox.mu_s_low + (kBox.mu_s_high - kBox.mu_s_low) * i / (kGrid - 1);
      const double m = kBox.mu_r_low + (kBox.mu_r_high - kBox.mu_r_low) * j / (kGrid - 1);
      if (inside(s, m)) r.push_back({s, m});
    }
  return r;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(BandSummary, ABandAlongMuRDeterminesMuSAlone) {
  const auto region = region_where([](double s, double) { return s >= 0.21 && s <= 0.27; });
  const BandSummary b = summarise_band(region, kBox, kGrid);
  EXPECT_EQ(b.points, static_cast<int>(region.size()));
  EXPECT_TRUE(b.mu_s.determined);
  EXPECT_FALSE(b.mu_r.determined);
  EXPECT_GE(b.mu_s.low, 0.21 - 1e-9);
  EXPECT_LE(b.mu_s.high, 0.27 + 1e-9);
  EXPECT_GT(b.mu_r.box_fraction, 0.85);
  EXPECT_NEAR(std::abs(b.direction_mu_r), 1.0, 1e-9);  // the band runs along mu_r
  // At any mu_r the band is the five grid steps 0.2125..0.2625 wide plus one step.
  EXPECT_NEAR(b.mu_s.at_fixed_other, 5 * 0.0125, 1e-9);
  const std::string w = band_in_words(b, kBox, "glass–aluminium");
  EXPECT_TRUE(has(w, "μs glass–aluminium is determined")) << w;
  EXPECT_TRUE(has(w, "μr glass–aluminium is not")) << w;
}

TEST(BandSummary, ABandAlongMuSDeterminesMuRAlone) {
  const auto region = region_where([](double, double r) { return r >= 0.30 && r <= 0.35; });
  const BandSummary b = summarise_band(region, kBox, kGrid);
  EXPECT_FALSE(b.mu_s.determined);
  EXPECT_TRUE(b.mu_r.determined);
  EXPECT_NEAR(std::abs(b.direction_mu_s), 1.0, 1e-9);
  EXPECT_NEAR(b.slope, 0.0, 1e-9);
  EXPECT_TRUE(has(band_in_words(b, kBox, "p–q"), "μr p–q is determined"));
}

TEST(BandSummary, ADiagonalBandDeterminesNeitherAndGivesItsTradeOff) {
  // mu_r = 0.55 - (mu_s - 0.1) within 0.03: mu_r falls by 0.1 per 0.1 of mu_s.
  const auto region =
      region_where([](double s, double r) { return std::abs(r - (0.55 - (s - 0.1))) <= 0.03; });
  const BandSummary b = summarise_band(region, kBox, kGrid);
  EXPECT_FALSE(b.mu_s.determined);
  EXPECT_FALSE(b.mu_r.determined);
  EXPECT_NEAR(b.slope, -1.0, 0.05);
  EXPECT_GT(b.length, 1.0);  // most of the box's diagonal (sqrt 2 box widths)
  EXPECT_LT(b.width, 0.2);
  EXPECT_LT(b.end_low.mu_s, b.end_high.mu_s);
  EXPECT_GT(b.end_low.mu_r, b.end_high.mu_r);
  const std::string w = band_in_words(b, kBox, "p–q");
  EXPECT_TRUE(has(w, "Neither coefficient is determined")) << w;
  EXPECT_TRUE(has(w, "falling by 0.100 per 0.1 of μs")) << w;
}

TEST(BandSummary, ASmallPatchDeterminesBoth) {
  const auto region = region_where(
      [](double s, double r) { return std::hypot((s - 0.35) / 0.5, (r - 0.2) / 0.5) < 0.08; });
  const BandSummary b = summarise_band(region, kBox, kGrid);
  EXPECT_TRUE(b.mu_s.determined);
  EXPECT_TRUE(b.mu_r.determined);
  EXPECT_NEAR(0.5 * (b.mu_s.low + b.mu_s.high), 0.35, 1e-9);
  EXPECT_TRUE(has(band_in_words(b, kBox, "p–q"), "Both coefficients are determined"));
}

TEST(BandSummary, ARegionThatFillsTheBoxIsNoBand) {
  const auto region = region_where([](double s, double r) { return s + r < 1.0; });
  const BandSummary b = summarise_band(region, kBox, kGrid);
  EXPECT_GT(b.width, kFilledWidth);
  EXPECT_TRUE(has(band_in_words(b, kBox, "p–q"), "fill a broad patch"));
  // A corner patch is bounded from below in both.
  const auto corner = region_where([](double s, double r) { return s >= 0.3 && r >= 0.25; });
  const std::string w = band_in_words(summarise_band(corner, kBox, kGrid), kBox, "p–q");
  EXPECT_TRUE(has(w, "the angle bounds them: μs at least 0.300, μr at least 0.250.")) << w;
}

TEST(BandSummary, NoPointSaysSo) {
  const BandSummary b = summarise_band({}, kBox, kGrid);
  EXPECT_EQ(b.points, 0);
  EXPECT_TRUE(has(band_in_words(b, kBox, "p–q"), "No pair of the box"));
}

}  // namespace
}  // namespace repose
