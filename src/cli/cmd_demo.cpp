// `repose demo`: pellets dropped into a steel cylinder; prints progress and the final
// kinetic energy. The engine's own demo until the pile test exists.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include "cli/arg_parsing.hpp"
#include "cli/commands.hpp"
#include "scenes/scenes.hpp"

namespace repose::cli {

void register_demo(CLI::App& app) {
  auto o = std::make_shared<DemoDropOptions>();
  auto sim_time = std::make_shared<double>(2.0);
  CLI::App* c = app.add_subcommand(
      "demo", "Drop pellets into a steel cylinder and let them settle (engine demo)");
  c->add_option("--count", o->count, "number of pellets (d 10 mm)")->capture_default_str();
  c->add_option("--time", *sim_time, "simulated time (s), more than 0")
      ->check(finite_in(1e-9, 1e4))
      ->capture_default_str();
  c->add_option("--restitution", o->restitution, "pellet-pellet restitution e")
      ->capture_default_str();
  c->add_option("--mu-s", o->mu_s, "pellet-pellet static friction")->capture_default_str();
  c->add_option("--mu-r", o->mu_r, "pellet-pellet rolling friction")->capture_default_str();
  c->add_option("--rolling", o->rolling,
                "rolling model: epsd, epsd2, cdt, edem_rvd, edem_standard, none")
      ->capture_default_str();
  c->add_option("--rolling-limiter", o->rolling_limiter,
                "moment limiter of the constant-torque models: none, stop")
      ->capture_default_str();
  c->add_option("--time-step", o->time_step, "time step (s); 0 = automatic")
      ->check(finite_in(0.0, 1.0))
      ->capture_default_str();
  c->add_option("--threads", o->threads, "OpenMP threads")->capture_default_str();
  c->add_option("--seed", o->seed, "random seed of the lattice jitter")->capture_default_str();
  c->callback([o, sim_time]() {
    World world = make_demo_drop(*o);
    world.prepare();
    for (const auto& w : world.warnings()) std::printf("warning: %s\n", w.c_str());
    std::printf("demo: %d pellets into a steel cylinder (ID 0.10 m), dt = %.3g s, rolling %s\n",
                world.particles().size(), world.dt(),
                rolling_model_name(world.settings().contact.rolling));
    const long steps = std::max(1L, static_cast<long>(*sim_time / world.dt() + 0.5));
    const long report = std::max(1L, steps / 10);
    const auto t0 = std::chrono::steady_clock::now();
    for (long s = 1; s <= steps; ++s) {
      world.step();
      if (s % report == 0) {
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf(
            "t = %6.3f s  kinetic energy %.4e J  max speed %.3e m/s  contacts %ld  "
            "max overlap %.2f %% R  (%.1f s wall)\n",
            world.time(), world.kinetic_energy(), world.max_speed(),
            world.last_stats().contacts + world.last_stats().wall_contacts,
            world.last_stats().max_overlap_ratio * 100, wall);
      }
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("final kinetic energy %.6e J after %ld steps; %.3e particle-steps/s\n",
                world.kinetic_energy(), steps, world.particles().size() * steps / wall);
  });
}

}  // namespace repose::cli
