// How the grains still moving at the end of a pile test move, step by step (physics.md 3.5):
// runs the scenario on one thread, keeps every free grain's spin and velocity over the last
// --steps steps of the final phase, and prints for the grains faster than the rest speed at
// the end, and for all free grains: how often the spin turns by more than 90 degrees from one
// step to the next (a sign-flip limit cycle flips every step or two), how steady the spin and
// the velocity are over the window (|mean| / mean of the magnitude: 1 for a steady roll or
// creep, near 0 for a back-and-forth), and the median speed and spin.
//
//   build/spin-probe SCENARIO [--set key=value]... [--steps 400]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "dem/errors.hpp"
#include "io/scenario_toml.hpp"
#include "pile/protocol.hpp"

namespace {

using repose::Vec3;

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Window {
  int steps = 0, filled = 0, next = 0;
  std::vector<Vec3> spin, velocity;  // [slot * grains + id]
};

void report(const char* what, const std::vector<int>& grains, const Window& w, int n) {
  std::vector<double> flips, spin_steady, vel_steady, speed, spin;
  const int k = std::min(w.filled, w.steps);
  for (int g : grains) {
    Vec3 sum_w, sum_v;
    double abs_w = 0, abs_v = 0;
    int flip = 0;
    for (int s = 0; s < k; ++s) {
      const int slot = (w.next - k + s + w.steps) % w.steps;
      const Vec3 om = w.spin[slot * n + g], v = w.velocity[slot * n + g];
      sum_w += om;
      sum_v += v;
      abs_w += norm(om);
      abs_v += norm(v);
      if (s > 0) {
        const int prev = (slot - 1 + w.steps) % w.steps;
        if (dot(om, w.spin[prev * n + g]) < 0) ++flip;
      }
    }
    flips.push_back(flip / double(std::max(1, k - 1)));
    spin_steady.push_back(abs_w > 0 ? norm(sum_w) / abs_w : NAN);
    vel_steady.push_back(abs_v > 0 ? norm(sum_v) / abs_v : NAN);
    speed.push_back(abs_v / k);
    spin.push_back(abs_w / k);
  }
  std::printf(
      "%-28s %5zu grains: spin flips per step %.3f, spin steadiness %.3f, velocity steadiness "
      "%.3f, speed %.3g m/s, spin %.3g rad/s (medians over %d steps)\n",
      what, grains.size(), median(flips), median(spin_steady), median(vel_steady), median(speed),
      median(spin), k);
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc < 2) {
    std::fprintf(stderr, "usage: spin-probe SCENARIO [--set key=value]... [--steps 400]\n");
    return 2;
  }
  std::vector<std::string> sets;
  Window w;
  w.steps = 400;
  for (int a = 2; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--set" && a + 1 < argc)
      sets.push_back(argv[++a]);
    else if (arg == "--steps" && a + 1 < argc)
      w.steps = std::max(2, std::atoi(argv[++a]));
    else
      throw repose::InputError("spin-probe: unknown argument '" + arg + "'");
  }
  repose::Scenario s = repose::load_scenario(argv[1], sets);
  if (!(s.time_step > 0))
    throw repose::InputError("spin-probe: the scenario needs a fixed time_step");
  s.output.vtk_interval = s.time_step;  // a frame, so a call, every step
  int n = 0;
  long subnormal_spins = 0, tiny_spins = 0, spin_components = 0;  // over the final phase
  repose::RunOptions o;
  o.frame = [&](const repose::World& world, const std::string& phase) {
    if (phase != "final") return;
    const repose::Particles& p = world.particles();
    if (n == 0) {
      n = p.size();
      w.spin.assign(std::size_t(w.steps) * n, Vec3{});
      w.velocity.assign(std::size_t(w.steps) * n, Vec3{});
    }
    for (int i = 0; i < p.size(); ++i) {
      w.spin[std::size_t(w.next) * n + p.id[i]] = p.omega[i];
      w.velocity[std::size_t(w.next) * n + p.id[i]] = p.velocity[i];
    }
    w.next = (w.next + 1) % w.steps;
    ++w.filled;
    for (int i = 0; i < p.size(); ++i)
      for (double c : {p.omega[i].x, p.omega[i].y, p.omega[i].z}) {
        subnormal_spins += c != 0.0 && std::fabs(c) < 2.2250738585072014e-308;
        tiny_spins += c != 0.0 && std::fabs(c) < 1e-200;
      }
    spin_components += 3L * p.size();
  };
  const repose::PileResult r = repose::simulate_pile(s, o);
  std::vector<int> moving, free_grains;
  const repose::Particles& p = r.final_state;
  for (int i = 0; i < p.size(); ++i) {
    if (p.frozen[i]) continue;
    free_grains.push_back(p.id[i]);
    if (norm(p.velocity[i]) > s.protocol.rest_speed) moving.push_back(p.id[i]);
  }
  const auto& final_phase = r.phases.back();
  std::printf("%s: final phase %.3f s, %s; angle %.2f deg\n", s.name.c_str(),
              final_phase.simulated_seconds, final_phase.at_rest ? "at rest" : "on its limit",
              r.measurement.angle_mean);
  std::printf(
      "spin components over the final phase: %ld, of them subnormal %ld, below 1e-200 %ld\n",
      spin_components, subnormal_spins, tiny_spins);
  report("faster than the rest speed", moving, w, n);
  report("all free grains", free_grains, w, n);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "spin-probe: %s\n", e.what());
  return 2;
}
