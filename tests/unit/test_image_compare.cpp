// The bell comparison: same bells agree, the +-1 degree band holds bells within a degree and
// not beyond, and the JSON readers find the bells of result.json and photo.json or say which
// field is missing.
#include <gtest/gtest.h>

#include <cmath>

#include "measure/image/bell_compare.hpp"
#include "support/expect_error.hpp"

namespace repose {
namespace {

// A bell of height a whose inflection-slope angle is theta.
BellCurve bell_with_angle(double a, double theta_deg) {
  BellCurve b;
  b.a = a;
  b.c = a / (std::tan(theta_deg * M_PI / 180) * std::sqrt(std::exp(1.0)));
  b.gaussian_angle_deg = theta_deg;
  b.angle_deg = theta_deg - 3;
  b.source = "test";
  return b;
}

TEST(ImageCompare, SameBellsAgreeAndTheBandHoldsBellsWithinADegree) {
  const BellCurve lab = bell_with_angle(60, 25);
  const BellComparison same = compare_bells(lab, lab);
  EXPECT_NEAR(same.rms_difference, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(same.inside_band_fraction, 1.0);
  EXPECT_NEAR(same.angle_difference, 0.0, 1e-12);
  // The band's widths are the bells of 26 and 24 degrees.
  EXPECT_NEAR(same.band_c_steep, bell_with_angle(60, 26).c, 1e-9);
  EXPECT_NEAR(same.band_c_flat, bell_with_angle(60, 24).c, 1e-9);
  for (std::size_t k = 0; k < same.x.size(); ++k) {
    EXPECT_LE(same.band_low[k], same.lab[k] + 1e-12);
    EXPECT_GE(same.band_high[k], same.lab[k] - 1e-12);
  }
  const BellComparison near = compare_bells(bell_with_angle(60, 25.6), lab);
  EXPECT_DOUBLE_EQ(near.inside_band_fraction, 1.0);
  EXPECT_NEAR(near.gaussian_angle_difference, 0.6, 1e-12);
  const BellComparison far = compare_bells(bell_with_angle(60, 27.5), lab);
  EXPECT_LT(far.inside_band_fraction, 0.1);
  EXPECT_GT(far.rms_difference, near.rms_difference);
  // The RMS difference of two bells of the same c and heights 60 and 50 is 10 mm at the
  // centre and less elsewhere.
  BellCurve lower = lab;
  lower.a = 50;
  const BellComparison h = compare_bells(lower, lab);
  EXPECT_NEAR(h.max_difference, 10.0, 1e-9);
  EXPECT_LT(h.rms_difference, 10.0);
  EXPECT_GT(h.rms_difference, 1.0);
}

TEST(ImageCompare, ReadsBothFilesAndNamesWhatIsMissing) {
  const nlohmann::json result = {
      {"image",
       {{"angle", {{"mean", 24.0}, {"gaussian", {{"mean", 28.0}}}}},
        {"gaussian", {{"+x", {{"a", 40.0}, {"c", 50.0}}}, {"-x", {{"a", 44.0}, {"c", 54.0}}}}}}}};
  const BellCurve sim = bell_from_result_json(result, "run/result.json");
  EXPECT_DOUBLE_EQ(sim.a, 42.0);
  EXPECT_DOUBLE_EQ(sim.c, 52.0);
  EXPECT_DOUBLE_EQ(sim.angle_deg, 24.0);
  EXPECT_DOUBLE_EQ(sim.gaussian_angle_deg, 28.0);
  const nlohmann::json photo = {{"angle", {{"mean", 23.0}, {"gaussian", {{"mean", 26.0}}}}},
                                {"gaussian", {{"a", 70.0}, {"c", 90.0}, {"d", 0.0}}}};
  EXPECT_DOUBLE_EQ(bell_from_photo_json(photo, "photo.json").c, 90.0);
  testing::expect_input_error(
      [] {
        bell_from_result_json({{"angle", 1}}, "old/result.json");
      },
      {"old/result.json", "image"});
  nlohmann::json no_c = photo;
  no_c["gaussian"].erase("c");
  testing::expect_input_error([&] { bell_from_photo_json(no_c, "p.json"); },
                              {"p.json", "gaussian.c"});
  BellCurve flat = sim;
  flat.c = 0;
  testing::expect_input_error([&] { compare_bells(flat, sim); }, {"c > 0"});
  // Values no lab pile has are refused, naming the file and the range (they once gave a
  // NaN RMS difference and an angle difference of 414 degrees with exit 0).
  BellCurve huge = sim;
  huge.source = "lab/photo.json";
  huge.c = 1e300;
  testing::expect_input_error([&] { compare_bells(sim, huge); },
                              {"lab/photo.json", "width c", "allowed range"});
  BellCurve steep = sim;
  steep.angle_deg = -400;
  testing::expect_input_error([&] { compare_bells(steep, sim); }, {"angle = -400 deg", "[0, 90]"});
  BellCurve nan_offset = sim;
  nan_offset.d = std::nan("");
  testing::expect_input_error([&] { compare_bells(sim, nan_offset); }, {"offset d"});
}

}  // namespace
}  // namespace repose
