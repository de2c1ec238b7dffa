// The study that repose reproduces (docs/study.md), as data: its materials, its pair
// coefficients, its seven test groups with their lab angles, and its protocol settings.
// This is the one copy: scenario defaults, presets (checked by a test), scenes, tests and
// the generated tables of docs/study.md all take their values from here. The engine
// (src/dem/) knows materials and pairs, never the study.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "dem/material.hpp"

namespace repose::study {

// A material of the study with its sample diameter (m; 0 for steel, which only forms walls).
struct StudyMaterial {
  Material material;
  double diameter = 0.0;
};

// A pair of the study's table: the values it keeps when it is not the group's varied pair.
struct StudyPair {
  std::string a, b;
  PairCoefficients coefficients;
  bool varied_only = false;  // the study gives only its restitution (pellet-coke)
};

// A test group: a pile of one material on a base (a steel plate or a glued particle layer),
// with the pair the study varies in it and the lab's angle (mean of ten repeats).
struct Group {
  std::string name;                // e.g. "P-Steel", also the preset's name
  std::string pile;                // sample material
  std::string base;                // "steel" (a plate) or the glued layer's material
  std::string varied_a, varied_b;  // the varied pair: pile material and base material
  double lab_angle = 0.0;          // degrees
  double lab_relative_std = 0.0;   // standard deviation over the mean, of the ten repeats
  bool particle_base() const { return base != "steel"; }
};

// The study's protocol and contact model (EDEM's Hertz-Mindlin no slip with RVD rolling
// friction). The presets keep epsd rolling: under edem_rvd sinter and coke piles do not come
// to rest (docs/physics.md, 3.5).
constexpr double kTimeStep = 1.5e-5;               // s
constexpr double kLiftSpeed = 0.4;                 // m/s, along +z
constexpr const char* kRollingModel = "edem_rvd";  // contact.rolling

// The study's lifting-speed study: one group, its varied pair fixed, speeds in m/s.
constexpr const char* kSpeedStudyGroup = "P-Steel";
constexpr double kSpeedStudyMuS = 0.55, kSpeedStudyMuR = 0.6;
constexpr const char* kSpeedStudySpeeds = "0.1:0.7:0.1";
// Its friction sweep, per group: FROM:TO:STEP of the varied pair.
constexpr const char* kSweepMuS = "0.1:0.6:0.1";
constexpr const char* kSweepMuR = "0.05:0.55:0.1";

const std::vector<StudyMaterial>& materials();  // pellet, sinter, coke, steel
const std::vector<StudyPair>& pairs();          // the seven pairs of the study
const std::vector<Group>& groups();             // P-P, S-S, C-C, P-C, P-Steel, S-Steel, C-Steel

// Lookups; nullptr when the study has no such entry. A pair is found in either order.
const StudyMaterial* find_material(std::string_view name);
const StudyPair* find_pair(std::string_view a, std::string_view b);
const Group* find_group(std::string_view name);

Material pellet();
Material sinter();
Material coke();
Material steel();

// A table of the four materials and every pair of the study, plus three pairs the study never
// needs (pellet-sinter, sinter-coke, steel-steel), so that any two of them can meet in demos,
// benchmarks and tests.
MaterialTable table();

// The tables of docs/study.md (groups, materials, pairs), in markdown; a ctest checks that
// the page holds exactly this.
std::string markdown_tables();

}  // namespace repose::study
