// Checkpoints of a small test on a particle base: a run resumed from a checkpoint taken in
// any of its five phases, on one thread or two, ends with the uninterrupted run's final
// state and figures to the last bit; taking checkpoints changes nothing; a stop request
// writes a last checkpoint and throws Interrupted; a state that does not fit is refused. A
// base spread by a run of other friction, taken from the spread-base cache, ends as the run's
// own spreading would have.
#include <gtest/gtest.h>

#include <csignal>
#include <cstring>
#include <map>

#include "dem/errors.hpp"
#include "io/scenario_toml.hpp"
#include "pile/base_spread_cache.hpp"
#include "pile/protocol.hpp"
#include "pile/scenario_keys.hpp"
#include "pile/stop_token.hpp"
#include "study/parallel_runs.hpp"

namespace repose {
namespace {

Scenario small_test_on_a_base() {
  // Short phases: the test is about the state, not the pile (most end on their time).
  return load_scenario(
      "P-Steel",
      {"sample.count=120", "container.kind=cylinder", "container.inner_diameter=0.06",
       "container.height=0.30", "base.kind=\"particles\"", "base.material=\"pellet\"",
       "base.diameter=0.010", "base.radius=0.05", "protocol.base_settle_time=0.12",
       "protocol.settle_time=0.1", "protocol.final_time=0.1", "protocol.lift_max_time=0.15"});
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expect_same_run(const PileResult& a, const PileResult& b) {
  EXPECT_TRUE(same_bits(a.final_state.position, b.final_state.position));
  EXPECT_TRUE(same_bits(a.final_state.velocity, b.final_state.velocity));
  EXPECT_TRUE(same_bits(a.final_state.omega, b.final_state.omega));
  EXPECT_TRUE(same_bits(a.final_state.id, b.final_state.id));
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.neighbour_builds, b.neighbour_builds);
  EXPECT_EQ(std::memcmp(&a.measurement.angle_mean, &b.measurement.angle_mean, sizeof(double)), 0)
      << a.measurement.angle_mean << " vs " << b.measurement.angle_mean;
  EXPECT_EQ(a.settled_height, b.settled_height);
  EXPECT_EQ(a.base_particles, b.base_particles);
  EXPECT_EQ(a.warnings, b.warnings);
  ASSERT_EQ(a.phases.size(), b.phases.size());
  for (std::size_t k = 0; k < a.phases.size(); ++k) {
    EXPECT_EQ(a.phases[k].name, b.phases[k].name);
    EXPECT_EQ(a.phases[k].steps, b.phases[k].steps) << a.phases[k].name;
    EXPECT_EQ(a.phases[k].simulated_seconds, b.phases[k].simulated_seconds);
    EXPECT_EQ(a.phases[k].at_rest, b.phases[k].at_rest);
  }
}

// The states taken every `every`-th batch of steps, the first of each phase kept.
std::map<std::string, std::string> first_state_per_phase(const Scenario& s, int every,
                                                         PileResult* result) {
  std::map<std::string, std::string> states;
  int batches = 0;
  RunOptions o;
  o.checkpoint_due = [&] { return ++batches % every == 0; };
  o.write_checkpoint = [&](const std::string& state) {
    states.emplace(checkpoint_place(state).phase, state);
  };
  *result = simulate_pile(s, o);
  return states;
}

TEST(Checkpoint, ResumedFromAnyPhaseOnAnyThreadCountEndsBitForBitAsUninterrupted) {
  const Scenario s = small_test_on_a_base();
  const PileResult plain = simulate_pile(s);
  PileResult with_checkpoints;
  const auto states = first_state_per_phase(s, 7, &with_checkpoints);
  expect_same_run(plain, with_checkpoints);  // taking them changes nothing
  ASSERT_EQ(states.size(), 5u) << "a checkpoint in each phase";
  int threads = 1;
  for (const auto& [phase, state] : states) {
    SCOPED_TRACE("resumed in phase '" + phase + "' on " + std::to_string(threads) + " threads");
    const CheckpointPlace at = checkpoint_place(state);
    EXPECT_GT(at.steps, 0);
    RunOptions o;
    o.threads = threads;
    o.resume_state = &state;
    const PileResult resumed = simulate_pile(s, o);
    expect_same_run(plain, resumed);
    threads = 3 - threads;
  }
}

TEST(Checkpoint, AStopRequestWritesALastCheckpointAndThrowsInterrupted) {
  const Scenario s = small_test_on_a_base();
  std::string last;
  int batches = 0;
  StopToken stop;
  RunOptions o;
  o.stop = &stop;
  o.checkpoint_due = [&] {
    if (++batches == 40) stop.request(SIGTERM);
    return false;  // only the stop writes one
  };
  o.write_checkpoint = [&](const std::string& state) { last = state; };
  try {
    simulate_pile(s, o);
    ADD_FAILURE() << "the run went on after the stop request";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.signal(), SIGTERM);
    EXPECT_NE(std::string(e.what()).find("stopped by SIGTERM"), std::string::npos) << e.what();
  }
  ASSERT_FALSE(last.empty());
  RunOptions resume;
  resume.resume_state = &last;
  expect_same_run(simulate_pile(s), simulate_pile(s, resume));
}

TEST(Checkpoint, AStateThatDoesNotFitTheScenarioIsRefused) {
  const Scenario s = small_test_on_a_base();
  PileResult r;
  const auto states = first_state_per_phase(s, 7, &r);
  const std::string& settle = states.at("settle");
  RunOptions o;
  o.resume_state = &settle;
  // Another sample: other particles than the saved world's.
  Scenario other = s;
  other.sample.count = 100;
  EXPECT_THROW(simulate_pile(other, o), StateError);
  // A base state given to a test on the steel plate.
  const std::string& base = states.at("base");
  Scenario steel = load_scenario("P-Steel", {"sample.count=120"});
  o.resume_state = &base;
  EXPECT_THROW(simulate_pile(steel, o), StateError);
  // Cut short.
  const std::string cut = settle.substr(0, settle.size() / 2);
  o.resume_state = &cut;
  EXPECT_THROW(simulate_pile(s, o), StateError);
  EXPECT_THROW(checkpoint_place("not a state"), StateError);
}

TEST(Checkpoint, ABaseSpreadByARunOfOtherFrictionEndsBitForBitAsItsOwnSpreading) {
  const Scenario a = small_test_on_a_base();
  Scenario b = a;  // other friction of the base's own pair and of the sample's
  set_scenario_number(b, "pairs.pellet-pellet.mu_s", 0.3);
  set_scenario_number(b, "pairs.pellet-pellet.mu_r", 0.1);
  const PileResult plain_a = simulate_pile(a);
  const PileResult plain_b = simulate_pile(b);
  BaseSpreadCache cache;
  RunOptions o;
  o.base_spreads = &cache;
  o.base_spread_key = "the scenario without friction";
  const PileResult first = simulate_pile(a, o);
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_FALSE(first.phases.front().reused);
  expect_same_run(plain_a, first);  // keeping its base changes nothing
  const PileResult second = simulate_pile(b, o);
  EXPECT_TRUE(second.phases.front().reused);
  EXPECT_EQ(second.phases.front().steps, plain_b.phases.front().steps);
  expect_same_run(plain_b, second);
  EXPECT_EQ(second.max_overlap_ratio, plain_b.max_overlap_ratio);
}

TEST(Checkpoint, RunsInParallelShareASpreadBaseOnlyWhereOnlyFrictionDiffers) {
  Scenario a = small_test_on_a_base();
  set_scenario_number(a, "base.radius", 0.0502);  // a scenario no other test runs
  Scenario b = a;
  set_scenario_number(b, "pairs.pellet-pellet.mu_s", 0.3);
  Scenario c = b;
  c.seed = 7;  // another seed spreads another base
  const std::vector<RunOutcome> runs = run_in_parallel({a, b, c}, 1);
  ASSERT_TRUE(runs[0].ok && runs[1].ok && runs[2].ok);
  EXPECT_FALSE(runs[0].result.phases.front().reused);
  EXPECT_TRUE(runs[1].result.phases.front().reused);
  EXPECT_FALSE(runs[2].result.phases.front().reused);
  expect_same_run(simulate_pile(b), runs[1].result);
}

}  // namespace
}  // namespace repose
