// The flank rule (measure/flank_rule.hpp) on exact profiles and on rough synthetic piles
// (tests/support/rough_piles.hpp) whose flank angle is known, beside the height band it
// replaces and beside an oracle: a least-squares line through exactly the bins that lie on
// the straight flank, which no rule can beat on average without knowing the truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "measure/flank_rule.hpp"
#include "measure/image/run_silhouettes.hpp"
#include "measure/profile_angle.hpp"
#include "numerics/line_fit.hpp"
#include "support/record.hpp"
#include "support/rough_piles.hpp"

namespace repose {
namespace {

using testing::PileTop;
using testing::RoughPile;
using testing::RoughPileSurface;

constexpr double kD = 0.010;

double degrees(double slope) {
  return std::atan(std::fabs(slope)) * 180.0 / M_PI;
}

TEST(FlankRule, LeavesOutTheFlatTopAndTheToe) {
  // A plateau at 4 d out to r = 2 d, a 30-degree flank, a one-grain toe beyond it.
  const double slope = std::tan(30 * M_PI / 180);
  std::vector<double> r, h;
  for (double x = 0; x <= 14 * kD; x += 0.25 * kD) {
    r.push_back(x);
    h.push_back(std::max(std::min(4 * kD, 4 * kD + slope * (2 * kD - x)), 1.0 * kD));
  }
  const FlankFit f = fit_flank_line(r, h, 4 * kD, flank_rule_for_diameter(kD));
  ASSERT_TRUE(f.valid) << f.why_invalid;
  EXPECT_NEAR(f.angle_deg, 30.0, 1e-9);
  EXPECT_GE(f.r_min, 2 * kD - 1e-12);    // nothing of the plateau
  EXPECT_LT(f.h_at(f.r_max), 1.5 * kD);  // down to the toe cut
  // The height band (0.8 d to 3.2 d here) on the same profile takes in the toe.
  const FlankFit band = fit_flank(r, h, 4 * kD, {FlankMethod::band, {}, 0.2, 0.8});
  EXPECT_LT(band.angle_deg, 29.0);
}

TEST(FlankRule, TooFewPointsSaySo) {
  const std::vector<double> r{0.01, 0.02}, h{0.03, 0.02};
  const FlankFit f = fit_flank_line(r, h, 0.04, flank_rule_for_diameter(kD));
  EXPECT_FALSE(f.valid);
  EXPECT_TRUE(std::isnan(f.angle_deg));
  EXPECT_NE(f.why_invalid.find("2 point(s)"), std::string::npos) << f.why_invalid;
  EXPECT_EQ(flank_rule_problem({0.01, 0, 0, 3}), "window residual must be in (0, inf)");
  EXPECT_EQ(flank_rule_problem(flank_rule_for_diameter(kD)), "");
}

// Errors over one set of rough piles: per pile the headline's, per direction the worst.
struct SetErrors {
  std::vector<double> headline, oracle_headline, four, cone;
  double worst_direction = 0, worst_oracle_direction = 0;
  int directions = 0, directions_within_2 = 0;
  double bias() const { return mean(headline); }
  static int beyond(const std::vector<double>& v, double limit) {
    int n = 0;
    for (double e : v) n += std::fabs(e) > limit;
    return n;
  }
  double rms() const { return root_mean_square(headline); }
  static double mean(const std::vector<double>& v) {
    double s = 0;
    for (double e : v) s += e;
    return s / static_cast<double>(v.size());
  }
  static double root_mean_square(const std::vector<double>& v) {
    double s = 0;
    for (double e : v) s += e * e;
    return std::sqrt(s / static_cast<double>(v.size()));
  }
};

// The piles of one height: 15-40 degrees, flat and rounded tops, four realisations each.
SetErrors measure_rough_piles(double height_d, FlankMethod method) {
  SetErrors out;
  for (double alpha : {15.0, 20.0, 25.0, 30.0, 35.0, 40.0})
    for (PileTop top : {PileTop::flat, PileTop::rounded})
      for (unsigned seed = 1; seed <= 4; ++seed) {
        RoughPileSurface surface;
        const PileSample pile = testing::rough_pile({alpha, height_d, top, seed}, &surface);
        ProfileOptions o;
        o.method = method;
        const PileMeasurement m = measure_pile(pile, o);
        out.headline.push_back(m.angle_mean - alpha);
        out.four.push_back(m.four_mean - alpha);
        out.cone.push_back(m.cone_angle_deg - alpha);
        double oracle_sum = 0;
        for (const DirectionProfile& p : m.directions) {
          const double e = p.valid ? std::fabs(p.angle_deg - alpha) : 90.0;
          out.worst_direction = std::max(out.worst_direction, e);
          ++out.directions;
          out.directions_within_2 += e <= 2.0;
          std::vector<double> r, h;
          for (std::size_t k = 0; k < p.r.size(); ++k)
            if (p.r[k] > surface.flank_start() && surface.at(p.r[k]) > 1.2 * kD) {
              r.push_back(p.r[k]);
              h.push_back(p.h[k]);
            }
          const LineFit line = fit_line(r, h);
          const double oracle = line.valid ? degrees(line.slope) : 0.0;
          out.worst_oracle_direction =
              std::max(out.worst_oracle_direction, std::fabs(oracle - alpha));
          oracle_sum += oracle;
        }
        out.oracle_headline.push_back(oracle_sum / static_cast<double>(m.directions.size()) -
                                      alpha);
      }
  return out;
}

void record(const char* name, double height_d, const SetErrors& e) {
  const std::string set = std::string(name) + " H=" + std::to_string(int(height_d)) + "d";
  testing::append_row("rough piles " + set, "headline bias (deg)", "0", e.bias(),
                      testing::table_number("rms %.2f", e.rms()));
  std::printf(
      "%s: headline bias %+.2f rms %.2f (oracle %+.2f rms %.2f); worst direction "
      "%.2f (oracle %.2f); %d of %d directions within 2 deg; four directions %+.2f rms %.2f; "
      "cone fit %+.2f rms %.2f; headlines more than 1 deg off: %d (oracle %d) of %zu\n",
      set.c_str(), e.bias(), e.rms(), SetErrors::mean(e.oracle_headline),
      SetErrors::root_mean_square(e.oracle_headline), e.worst_direction, e.worst_oracle_direction,
      e.directions_within_2, e.directions, SetErrors::mean(e.four),
      SetErrors::root_mean_square(e.four), SetErrors::mean(e.cone),
      SetErrors::root_mean_square(e.cone), SetErrors::beyond(e.headline, 1.0),
      SetErrors::beyond(e.oracle_headline, 1.0), e.headline.size());
}

// Piles of 6 and 8 diameters, the presets' range: the headline (eight directions) is unbiased
// to 0.5 degrees and as precise as the oracle's; the band rule is biased low.
TEST(FlankRule, RoughPilesGiveTheirFlankAngle) {
  for (double height : {6.0, 8.0}) {
    SCOPED_TRACE("H = " + std::to_string(height) + " d");
    const SetErrors ruler = measure_rough_piles(height, FlankMethod::ruler);
    const SetErrors band = measure_rough_piles(height, FlankMethod::band);
    record("ruler", height, ruler);
    record("band", height, band);
    EXPECT_LT(std::fabs(ruler.bias()), 0.5);
    EXPECT_LE(ruler.rms(), SetErrors::root_mean_square(ruler.oracle_headline));
    EXPECT_LE(ruler.worst_direction, ruler.worst_oracle_direction);
    for (double e : ruler.headline) EXPECT_LT(std::fabs(e), height >= 8 ? 1.0 : 1.5);
    EXPECT_LT(band.bias(), ruler.bias() - 0.5);
  }
}

// Piles of 4 diameters leave 2-3 d of flank between toe and top: even the oracle scatters
// by about 3 degrees there. Recorded, and the rule must still beat the band.
TEST(FlankRule, LowPilesAreRecordedWithTheirLimit) {
  const SetErrors ruler = measure_rough_piles(4, FlankMethod::ruler);
  const SetErrors band = measure_rough_piles(4, FlankMethod::band);
  record("ruler", 4, ruler);
  record("band", 4, band);
  EXPECT_LT(ruler.rms(), band.rms());
  EXPECT_GT(SetErrors::root_mean_square(ruler.oracle_headline), 1.0);  // the limit is the data's
}

// The silhouettes' line fit sees the envelope over the whole depth of the pile; its rough
// tops lift the lower flank, so its bias stays below the profile's. The ruler rule still
// halves the band's error on piles with a monolayer toe.
TEST(FlankRule, SilhouettesOfRoughPiles) {
  for (double height : {6.0, 8.0}) {
    std::vector<double> ruler, band, bell;
    for (double alpha : {15.0, 25.0, 35.0})
      for (PileTop top : {PileTop::flat, PileTop::rounded})
        for (unsigned seed = 1; seed <= 2; ++seed) {
          const PileSample pile = testing::rough_pile({alpha, height, top, seed});
          for (FlankMethod method : {FlankMethod::ruler, FlankMethod::band}) {
            SilhouetteSetOptions so;
            so.method = method;
            const std::vector<SilhouetteView> views = measure_silhouettes(pile, so);
            (method == FlankMethod::ruler ? ruler : band)
                .push_back(headline_silhouette_angle(views) - alpha);
            if (method == FlankMethod::ruler)
              bell.push_back(summarize_silhouettes(views).gaussian.mean - alpha);
          }
        }
    const double ruler_bias = SetErrors::mean(ruler), band_bias = SetErrors::mean(band);
    testing::append_row("rough piles silhouettes H=" + std::to_string(int(height)) + "d",
                        "ruler bias (deg)", "0", ruler_bias,
                        testing::table_number("band %+.2f", band_bias));
    std::printf(
        "silhouettes H=%.0fd: ruler bias %+.2f rms %.2f, band bias %+.2f rms %.2f, "
        "bell inflection bias %+.2f rms %.2f\n",
        height, ruler_bias, SetErrors::root_mean_square(ruler), band_bias,
        SetErrors::root_mean_square(band), SetErrors::mean(bell),
        SetErrors::root_mean_square(bell));
    EXPECT_LT(std::fabs(ruler_bias), 2.0);
    EXPECT_LT(SetErrors::root_mean_square(ruler), SetErrors::root_mean_square(band));
  }
}

}  // namespace
}  // namespace repose
