// The simulated world: particles, walls, materials and settings, advanced by step().
// One step is velocity Verlet (physics.md E24): half kick, drift, move walls, update
// neighbour lists when needed, compute contact forces and gravity, half kick.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "dem/contact/contact_law.hpp"
#include "dem/finish_pass.hpp"
#include "dem/material.hpp"
#include "dem/neighbours.hpp"
#include "dem/particles.hpp"
#include "dem/row_partition.hpp"
#include "dem/state_stream.hpp"
#include "dem/timestep.hpp"
#include "dem/walls/wall.hpp"

namespace repose {

// The knobs that change how fast the engine runs, never a bit of its results.
struct EngineTuning {
  // Threads' shares of the work to start from (empty: equal), and whether the split then
  // follows their measured speed (RowPartition).
  std::vector<double> thread_shares;
  bool balance_threads = true;
  // Software prefetch in the pair pass from this many particles on: beds beyond the
  // last-level cache gain by it, smaller ones lose (contact_forces.cpp).
  int prefetch_from_rows = 1 << 16;
  // The width of the contact batches and of the force pass's finish (sum, kick, drift).
  SimdWidth simd_width = SimdWidth::widest;
};

struct WorldSettings {
  double time_step = 0.0;  // s; 0 = automatic (TimeStepLimits::recommended)
  Vec3 gravity{0.0, 0.0, -9.81};
  double skin = 0.0;  // Verlet skin (m); 0 = 0.4 x the largest particle radius (measured best)
  int threads = 1;
  // A particle leaving this box stops the run (a blow-up guard); default: no limit.
  Vec3 domain_min{-1e3, -1e3, -1e3}, domain_max{1e3, 1e3, 1e3};
  ContactOptions contact;
  double time_step_fraction = 0.2;     // automatic step: this fraction of the Rayleigh time
  double impact_speed = 2.0;           // design impact speed for the Hertz time-step bound
  double max_rayleigh_fraction = 1.0;  // a fixed step above this fraction of T_R is refused
  // Reorder the particle arrays by space every this many neighbour-list builds (0: never).
  // Rows then move: use Particles::id to follow a particle.
  int sort_interval = 0;
  EngineTuning tuning;
};

// Particle-wall candidate list of one wall: for each candidate particle, a run of
// features (triangles of a mesh; a single feature -1 for analytic walls) with history.
struct WallCandidates {
  std::vector<int> particle;  // ascending
  std::vector<int> offset{0};
  std::vector<int> feature;
  std::vector<ContactHistory> history;
  Vec3 displacement_at_build;
  bool built = false;
};

struct StepStats {
  long contacts = 0;  // particle-particle contacts with overlap > 0
  long wall_contacts = 0;
  double max_overlap_ratio = 0;  // max delta / R_min over all contacts
};

class World {
 public:
  World(MaterialTable materials, WorldSettings settings);

  Particles& particles() { return particles_; }
  const Particles& particles() const { return particles_; }
  const MaterialTable& materials() const { return materials_; }
  const WorldSettings& settings() const { return settings_; }

  int add_wall(Wall w);
  void remove_wall(int i);
  // Changes the contact model between steps (e.g. a frictionless settling stage).
  void set_contact_options(const ContactOptions& c) { settings_.contact = c; }
  // Glues particle i in place: it stops, and from now on only feels forces (a rough base).
  void freeze_particle(int i);
  Wall& wall(int i) { return walls_[i]; }
  const Wall& wall(int i) const { return walls_[i]; }
  int wall_count() const { return static_cast<int>(walls_.size()); }

  // Changes the number of OpenMP threads; the state is kept. Results are bit-identical for
  // any thread count: every particle's forces are summed in the same order (RowPartition).
  void set_threads(int threads);
  int threads() const { return threads_; }
  const RowPartition& partition() const { return partition_; }

  // Checks the inputs (pairs defined, time step safe), builds the lists and computes the
  // first forces. Called by the first step(); call it early to see errors and warnings.
  void prepare();
  void step() { advance(false); }
  // `steps` steps, the same numbers as calling step() as often. Faster: between two steps
  // of one run the closing half kick of one and the opening half kick and drift of the
  // next are one pass over the particles (E24 is unchanged, only its passes are fused).
  void run(long steps) {
    for (long s = 0; s < steps; ++s) advance(s + 1 < steps);
  }
  // Puts the particle rows in cell order now (step() does it every sort_interval builds)
  // and renumbers every list that refers to them; contacts keep their history.
  void sort_particles();

  double time() const { return time_; }
  long step_count() const { return steps_; }
  // Particle-particle plus particle-wall contacts summed over every force pass so far.
  long contact_evaluations() const { return contact_evaluations_; }
  double dt() const { return dt_; }
  const TimeStepLimits& time_step_limits() const { return limits_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  const StepStats& last_stats() const { return stats_; }
  const NeighbourList& neighbours() const { return neighbours_; }
  const WallCandidates& wall_candidates(int w) const { return wall_lists_[w]; }

  // The state between two steps (particles, the walls' motion, both kinds of list with their
  // contact history, clock and counters), for a checkpoint (world_state.cpp). load_state
  // expects a world made the same way (materials, settings, the same walls in the same
  // order) and continues bit for bit as the saved world would have, for any thread count.
  void save_state(StateWriter& out) const;
  void load_state(StateReader& in);

  // Heap bytes the engine holds for this world: particle arrays, lists with their history,
  // per-thread buffers (what memory per particle is made of; libraries not counted).
  std::size_t memory_bytes() const;

  // Diagnostics over moving (non-frozen) particles.
  double kinetic_energy() const;  // translational + rotational (J)
  double max_speed() const;       // largest |v| (m/s)

 private:
  MaterialTable materials_;
  WorldSettings settings_;
  Particles particles_;
  std::vector<Wall> walls_;
  std::vector<WallCandidates> wall_lists_;
  NeighbourList neighbours_;
  std::vector<PairParams> pair_params_;  // [mi * nmat + mj]
  int threads_ = 1;
  double dt_ = 0, time_ = 0;
  long steps_ = 0;
  bool prepared_ = false;
  TimeStepLimits limits_;
  std::vector<std::string> warnings_;
  StepStats stats_;
  // Contact forces and torques summed per particle, each row by its owner thread; zero
  // between force passes (the final sum clears them).
  std::vector<Vec3> force_sum_, torque_sum_;
  // With the moment limiter: the rolling part of torque_sum_ and the sum of the contacts'
  // rolling caps, summed in the same order and cleared by the limiter (empty without it).
  // Side by side, so that adding a contact's share touches one cache line, not two.
  struct RollingSum {
    Vec3 torque;
    double cap = 0.0;
  };
  std::vector<RollingSum> rolling_sum_;
  bool limiting() const { return settings_.contact.rolling_limiter != RollingLimiter::none; }
  // The moment limiter on the summed torques of the runs' rows (rolling_limiter.hpp).
  void limit_rolling_rows(const std::pair<int, int>* runs, int run_count);
  // Force of each wall summed per block of RowPartition::kAlign rows, [wall][block], then
  // over the blocks in order: a total that does not depend on the split either.
  std::vector<Vec3> wall_block_force_;
  int wall_blocks() const {
    return (particles_.size() + RowPartition::kAlign - 1) / RowPartition::kAlign;
  }
  // Per-thread tallies of one force computation: integer counts and maxima, so the order
  // they are combined in does not matter.
  struct alignas(64) ThreadTotals {  // one cache line or more per thread
    long contacts = 0, wall_contacts = 0;
    double max_overlap_ratio = 0;
    void reset() {
      contacts = wall_contacts = 0;
      max_overlap_ratio = 0;
    }
  };
  // What the opening half of a step found: the first particle out of the domain or no
  // longer finite, and the largest squared displacement since the last list build.
  struct alignas(64) DriftTally {  // one cache line per thread
    int bad = std::numeric_limits<int>::max();
    double max_d2 = 0.0;
  };
  // Rows of the runs [first, second) in one pass: with kSum the summed contact forces plus gravity
  // (stored into Particles only without kDrift: a drift continues the run, and nothing reads
  // them before the next pass); with kKick the closing half kick by kick_h; with kDrift the
  // opening half kick and drift (E24), with the blow-up guard and the displacement check (into
  // d). Frozen particles have zero inverse mass and stay put.
  template <bool kSum, bool kKick, bool kDrift>
  void integrate_rows(const std::pair<int, int>* runs, int run_count, double kick_h, DriftTally& d);
  // The opening half kick and drift of rows [begin, end).
  void drift_rows(int begin, int end, DriftTally& d);
  void collect_drift();  // thread_drift_ into drift_tally_
  // The opening half of the next step was already done by the last force pass.
  bool drifted_ = false;
  DriftTally drift_tally_;  // of the opening half done by the last force pass
  std::vector<DriftTally> thread_drift_;
  long contact_evaluations_ = 0;
  // One step; with drift_next, the force pass also does the next step's opening half.
  void advance(bool drift_next);
  std::vector<ThreadTotals> thread_totals_;
  // Particle rows [begin(t), end(t)) belong to thread t: their pair-list rows, their wall
  // contacts, their drift and their force sum. One owner per row keeps a particle's state
  // in one core's cache; the other core only reads the rows its pairs reach.
  RowPartition partition_;
  // Thread t's ghost pairs read the history from ghost_history_[2 t + ghost_parity_] while
  // their owners write the new one into the other copy (no barrier between the two).
  std::vector<std::vector<ContactHistory>> ghost_history_;
  int ghost_parity_ = 0;
  void fill_ghost_history();  // after a new split: the copies the next pass reads
  // Thread t's part: the history of the ghost pairs it owns, for the next pass.
  void copy_ghost_history(int t);
  // Busy seconds of each thread in the force passes since the last rebalance.
  struct alignas(64) ThreadBusy {
    double seconds = 0.0;
  };
  std::vector<ThreadBusy> thread_busy_;
  int passes_since_balance_ = 0;
  void split_particles();
  void rebalance_threads();

  const PairParams& params(int mi, int mj) const {
    return pair_params_[mi * materials_.size() + mj];
  }
  void build_pair_params();
  // Rebuilds the neighbour and wall lists when needed; max_displacement2 < 0: compute it.
  void update_lists(bool force_rebuild, double max_displacement2 = -1.0);
  void rebuild_wall_candidates(int w);
  void renumber_wall_candidates(int w, const std::vector<int>& new_index);
  long builds_at_last_sort_ = 0;
  // Forces and torques of the current state; with kick_h > 0 also the half kick by them,
  // and with drift_next then the next step's opening half (into drift_tally_).
  void compute_forces(double kick_h = 0.0, bool drift_next = false);
  // Pairs of thread t's rows: history, and forces on its rows and on partners it owns (the
  // other partners' owners add theirs as ghost pairs).
  void compute_pair_forces(int t, ThreadTotals& acc);
  // Thread t's ghost pairs: their forces on t's particles, from the history copies.
  void compute_ghost_pairs(int t);
  // The summed force plus gravity (into Particles unless drift_next), the closing half kick,
  // and with drift_next the next step's opening half, for the given runs of thread t's rows.
  void finish_rows(const std::vector<std::pair<int, int>>& runs, int t, double kick_h,
                   bool drift_next);
  void compute_wall_forces(int w, int thread, ThreadTotals& acc);
  void report_bad_particle(int i) const;
  // The clock, counters and time-step figures of the state, listed once for save_state and
  // load_state (Stream: StateWriter with a const World, or StateReader; world_state.cpp).
  template <class Stream, class Self>
  static void clock_fields(Stream& io, Self& self);
};

}  // namespace repose
