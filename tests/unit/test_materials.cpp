// Bad material and pair values are refused with the key's name and the allowed range.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dem/errors.hpp"
#include "dem/material.hpp"
#include "study/study_data.hpp"
#include "support/expect_error.hpp"

namespace repose {
namespace {

using testing::expect_input_error;

TEST(Materials, RejectsNonPhysicalMaterialValues) {
  MaterialTable t;
  expect_input_error(
      [&] {
        t.add({"pellet", -1.0, 2.5e7, 0.25});
      },
      {"materials.pellet.density", "(0, inf)"});
  expect_input_error(
      [&] {
        t.add({"pellet", 2284, 0.0, 0.25});
      },
      {"materials.pellet.youngs_modulus", "(0, inf)"});
  expect_input_error(
      [&] {
        t.add({"pellet", 2284, 2.5e7, 0.5});
      },
      {"materials.pellet.poisson_ratio", "(-1, 0.5)"});
  expect_input_error(
      [&] {
        t.add({"pellet", 2284, 2.5e7, NAN});
      },
      {"materials.pellet.poisson_ratio"});
  EXPECT_EQ(t.size(), 0);
}

TEST(Materials, RejectsNonPhysicalPairValues) {
  MaterialTable t = study::table();
  expect_input_error(
      [&] {
        t.set_pair("pellet", "steel", {1.2, 0.3, 0.1});
      },
      {"pairs.pellet-steel.restitution", "(0, 1]"});
  expect_input_error(
      [&] {
        t.set_pair("pellet", "steel", {0.0, 0.3, 0.1});
      },
      {"pairs.pellet-steel.restitution"});
  expect_input_error(
      [&] {
        t.set_pair("pellet", "steel", {0.5, -0.1, 0.1});
      },
      {"pairs.pellet-steel.mu_s", "[0, inf)"});
  expect_input_error(
      [&] {
        t.set_pair("pellet", "steel", {0.5, 0.3, -0.2});
      },
      {"pairs.pellet-steel.mu_r", "[0, inf)"});
  // A refused value leaves the previous one in place.
  EXPECT_DOUBLE_EQ(t.pair(t.id("pellet"), t.id("steel")).mu_s,
                   study::find_pair("pellet", "steel")->coefficients.mu_s);
}

TEST(Materials, PairTableIsSymmetricAndComplete) {
  MaterialTable t = study::table();
  const int p = t.id("pellet"), s = t.id("steel");
  EXPECT_DOUBLE_EQ(t.pair(p, s).restitution, 0.62);
  EXPECT_DOUBLE_EQ(t.pair(s, p).restitution, 0.62);
  t.set_pair("steel", "pellet", {0.5, 0.45, 0.2});
  EXPECT_DOUBLE_EQ(t.pair(p, s).mu_s, 0.45);
  expect_input_error([&] { t.id("gravel"); }, {"unknown material 'gravel'"});
  MaterialTable u;
  u.add(study::pellet());
  u.add(study::steel());
  expect_input_error([&] { u.pair(0, 1); }, {"pairs.pellet-steel", "not defined"});
  expect_input_error([&] { u.add(study::pellet()); }, {"defined twice"});
}

}  // namespace
}  // namespace repose
