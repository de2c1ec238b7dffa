// The sample in its container and the set-up in the domain: the inner volumes, and the
// bounds of the checks on either side (a sample at 64 % of the container fits, one particle
// more does not; a funnel's top at 10 m fits, a millimetre higher does not).
#include "pile/container_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "io/scenario_toml.hpp"
#include "support/expect_error.hpp"

namespace repose {
namespace {

using testing::expect_input_error;

TEST(ContainerFit, InnerVolumesOfCylinderAndFunnel) {
  ContainerSpec c;
  c.inner_diameter = 0.2;
  c.height = 0.5;
  EXPECT_NEAR(container_inner_volume(c), M_PI * 0.01 * 0.5, 1e-15);
  c.kind = "funnel";
  c.top_diameter = 0.4;
  c.outlet_diameter = 0.2;
  c.cone_height = 0.3;
  c.neck_height = 0.1;
  // Neck pi r^2 h and frustum pi h (R^2 + R r + r^2) / 3 with r = 0.1, R = 0.2.
  EXPECT_NEAR(container_inner_volume(c), M_PI * 0.01 * 0.1 + M_PI * 0.3 * 0.07 / 3, 1e-15);
}

// The cylinder of P-Steel with the count that fills it to the densest random packing.
TEST(ContainerFit, SampleFitsUpToTheDensestRandomPacking) {
  Scenario s = load_scenario("P-Steel");
  const double room = container_inner_volume(s.container);
  const double particle = M_PI / 6 * std::pow(s.sample.diameter, 3);
  const int most = static_cast<int>(std::floor(kDensestRandomPacking * room / particle));
  s.sample.count = most;
  EXPECT_NO_THROW(validate_scenario(s));
  s.sample.count = most + 1;
  expect_input_error([&] { validate_scenario(s); },
                     {"'sample.count' = " + std::to_string(most + 1), "cannot fit in the container",
                      "'container.inner_diameter' = 0.164 m", "'container.height' = 0.14 m",
                      "(about " + std::to_string(most) + " particles)"});
}

TEST(ContainerFit, FunnelTopMayReachTheDomainTopButNotPassIt) {
  Scenario s = load_scenario("P-Steel", {"container.kind=\"funnel\"", "container.top_diameter=2",
                                         "container.outlet_diameter=0.05",
                                         "container.cone_height=0.5", "container.neck_height=0.5"});
  s.container.outlet_gap = 9.0;  // top at exactly 10 m; the sample sits in the neck and cone
  EXPECT_NO_THROW(validate_scenario(s));
  s.container.outlet_gap = 9.001;
  expect_input_error([&] { validate_scenario(s); },
                     {"'container.outlet_gap' = 9.001 m", "'container.neck_height' = 0.5 m",
                      "'container.cone_height' = 0.5 m", "top at 10.001 m",
                      "allowed outlet_gap + neck_height + cone_height <= 10 m"});
}

// A cylinder on a particle base: the layer's thickness counts.
TEST(ContainerFit, CylinderOnAParticleBaseCountsTheLayer) {
  const std::vector<std::string> base{"base.kind=\"particles\"", "base.material=\"pellet\""};
  auto with_height = [&](const std::string& h) {
    std::vector<std::string> o = base;
    o.push_back("container.height=" + h);
    return o;
  };
  EXPECT_NO_THROW(load_scenario("P-Steel", with_height("9.99")));
  expect_input_error([&] { load_scenario("P-Steel", with_height("9.995")); },
                     {"'container.height' = 9.995 m", "on a particle base about 0.01 m thick",
                      "allowed height <= 9.99 m"});
}

// The loose column rises above the rim of a full container: its top decides.
TEST(ContainerFit, LooseColumnMustStayBelowTheDomainTop) {
  Scenario s = load_scenario("P-Steel", {"container.height=9.9", "container.inner_diameter=0.03"});
  s.sample.count = 5000;  // fits in the tall tube, but at 0.3 its column is ~28 m high
  expect_input_error([&] { validate_scenario(s); },
                     {"'sample.count' = 5000", "inserted loose (solid fraction 0.3)",
                      "above the simulation domain's top (10 m)"});
  s.sample.count = 800;  // about 4.5 m of loose column
  EXPECT_NO_THROW(validate_scenario(s));
}

}  // namespace
}  // namespace repose
