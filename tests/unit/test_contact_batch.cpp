// A batch of contacts evaluated four or eight lanes at a time (both widths the machine runs)
// gives, lane by lane, exactly the numbers of the scalar contact law (same bits), for every rolling
// model and option, for sticking and sliding contacts, springs at the rolling limit, sharply turned
// springs, coincident centres, mixed material pairs and partial groups of lanes.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>

#include "dem/contact/contact_batch.hpp"

using namespace repose;

namespace {

struct Rng {
  std::mt19937_64 gen;
  explicit Rng(unsigned seed) : gen(seed) {}
  double u(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }
  Vec3 vec(double scale) { return {u(-scale, scale), u(-scale, scale), u(-scale, scale)}; }
};

// The same bits (so -0 differs from +0 and NaN never matches).
::testing::AssertionResult same_bits(double a, double b) {
  if (std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " vs " << b;
}

// The lanes both batches share: force and torque on i, the updated history.
void expect_same_force_torque_history(const ContactBatchArrays& b, int m, const ContactResult& res,
                                      const ContactHistory& h) {
  const Vec3 f = b.force_i(m), t = b.torque_i(m);
  const ContactHistory bh = b.history(m);
  EXPECT_TRUE(same_bits(f.x, res.force_i.x));
  EXPECT_TRUE(same_bits(f.y, res.force_i.y));
  EXPECT_TRUE(same_bits(f.z, res.force_i.z));
  EXPECT_TRUE(same_bits(t.x, res.torque_i.x));
  EXPECT_TRUE(same_bits(t.y, res.torque_i.y));
  EXPECT_TRUE(same_bits(t.z, res.torque_i.z));
  EXPECT_TRUE(same_bits(bh.tangential.x, h.tangential.x));
  EXPECT_TRUE(same_bits(bh.tangential.y, h.tangential.y));
  EXPECT_TRUE(same_bits(bh.tangential.z, h.tangential.z));
  EXPECT_TRUE(same_bits(bh.rolling.x, h.rolling.x));
  EXPECT_TRUE(same_bits(bh.rolling.y, h.rolling.y));
  EXPECT_TRUE(same_bits(bh.rolling.z, h.rolling.z));
}

PairParams random_params(Rng& r) {
  PairParams p;
  p.E_eff = r.u(1e7, 1e9);
  p.G_eff = r.u(0.3, 0.45) * p.E_eff;
  p.beta = -r.u(0.05, 0.6);
  p.mu_s = r.u(0.2, 0.8);
  p.mu_r = r.u(0.05, 0.6);
  p.sqrt_st_over_sn = std::sqrt(4.0 * p.G_eff / p.E_eff);
  return p;
}

// History of one of several kinds: zero, a small sticking spring, a spring far past the
// Coulomb limit, or one sharply out of the tangent plane (the exact rescaling branch).
ContactHistory random_history(Rng& r, int kind) {
  ContactHistory h;
  switch (kind % 4) {
    case 0:
      break;
    case 1:
      h.tangential = r.vec(1e-7);
      h.rolling = r.vec(1e-6);
      break;
    case 2:
      h.tangential = r.vec(1e-3);
      h.rolling = r.vec(1.0);
      break;
    default:
      h.tangential = Vec3{0.0, 0.0, r.u(1e-6, 1e-5)} + r.vec(1e-6);
      h.rolling = r.vec(1e-3);
  }
  return h;
}

struct PairInput {
  Vec3 d, dv, wi, wj;
  double Ri, Rj, sm, si;
  PairParams p;
  ContactHistory h;
};

PairInput random_pair(Rng& r, int m) {
  PairInput c;
  c.Ri = r.u(0.004, 0.012);
  c.Rj = r.u(0.004, 0.012);
  const double overlap = r.u(1e-6, 0.02) * std::min(c.Ri, c.Rj);
  Vec3 dir = r.vec(1.0);
  dir *= 1.0 / norm(dir);
  c.d = m % 29 == 5 ? Vec3{} : dir * (c.Ri + c.Rj - overlap);  // now and then coincident
  c.dv = r.vec(m % 3 == 0 ? 2.0 : 1e-3);
  c.wi = r.vec(m % 5 == 0 ? 300.0 : 0.1);
  c.wj = r.vec(0.1);
  c.sm = r.u(50.0, 500.0) * (m % 7 == 0 ? 1.0 : 2.0);  // one frozen partner now and then
  c.si = r.u(1e4, 1e6);
  c.p = random_params(r);
  c.h = random_history(r, m);
  return c;
}

void fill_lane(ContactBatch& b, int m, const PairInput& c) {
  b.set_pair(m, c.d, c.dv, c.wi, c.wj, c.Ri, c.Rj, c.sm, c.si);
  b.set_params(m, c.p);
  b.set_history(m, c.h);
}

// The option sets every test runs through (each flag away from its default once).
std::vector<ContactOptions> option_sets(RollingModel rolling) {
  std::vector<ContactOptions> sets(8);
  for (auto& o : sets) o.rolling = rolling;
  sets[1].damping = DampingModel::none;
  sets[2].tangential_model = TangentialModel::none;
  sets[3].limit_normal_force = true;
  sets[4].tangential.rescale_history = false;
  sets[4].tangential.damping = false;
  sets[5].tangential.coulomb_uses_elastic_fn = true;
  sets[6].rolling_options.use_total_fn = true;
  sets[7].rolling_options.epsd_project_history = false;
  sets[7].rolling_options.epsd_viscosity = 0.7;
  return sets;
}

const RollingModel kModels[] = {RollingModel::none,     RollingModel::cdt,
                                RollingModel::epsd,     RollingModel::epsd2,
                                RollingModel::edem_rvd, RollingModel::edem_standard};
// On an AVX-512 machine `widest` is eight lanes; `four` is the AVX2 or baseline clone.
const SimdWidth kWidths[] = {SimdWidth::widest, SimdWidth::four};

}  // namespace

TEST(ContactBatch, PairLanesMatchTheScalarLawBitForBit) {
  const double dt = 1.5e-5;
  int sliding = 0, rolling_limited = 0, compared = 0;
  for (RollingModel model : kModels) {
    for (const ContactOptions& o : option_sets(model)) {
      Rng r(17 + static_cast<int>(model));
      for (SimdWidth lanes : kWidths) {
        for (int count : {1, 3, 4, 5, 9, 31, ContactBatch::kSize}) {
          std::vector<PairInput> in(count);
          ContactBatch b;
          for (int m = 0; m < count; ++m) fill_lane(b, m, in[m] = random_pair(r, m));
          evaluate_contact_batch(model, b, count, o, dt, lanes);
          for (int m = 0; m < count; ++m) {
            const PairInput& c = in[m];
            double arm_i, arm_j;
            const ContactFrame f =
                pair_contact_frame(c.d, c.dv, c.wi, c.wj, c.Ri, c.Rj, c.sm, c.si, arm_i, arm_j);
            ContactHistory h = c.h;
            const ContactResult res = dispatch_rolling(model, [&]<class R>() {
              return ContactLaw<R>::evaluate(f, arm_i, arm_j, c.p, o, dt, h);
            });
            SCOPED_TRACE(::testing::Message()
                         << "model " << rolling_model_name(model) << ", count " << count
                         << ", lane " << m << ", widest " << (lanes == SimdWidth::widest));
            expect_same_force_torque_history(b, m, res, h);
            EXPECT_TRUE(same_bits(b.tjx[m], res.torque_j.x));
            EXPECT_TRUE(same_bits(b.tjy[m], res.torque_j.y));
            EXPECT_TRUE(same_bits(b.tjz[m], res.torque_j.z));
            EXPECT_TRUE(same_bits(b.overlap[m], f.overlap));
            EXPECT_TRUE(std::isfinite(res.force_i.x) && std::isfinite(res.torque_i.x));
            ++compared;
            // Count the branches taken, so the test shows it covers them.
            const double ft2 = norm2(res.force_i + res.fn * f.n);
            if (o.tangential_model == TangentialModel::mindlin &&
                std::abs(std::sqrt(ft2) - c.p.mu_s * std::abs(res.fn)) < 1e-9 * std::abs(res.fn))
              ++sliding;
            if (model == RollingModel::epsd || model == RollingModel::epsd2) {
              const double fn_el =
                  4.0 / 3.0 * c.p.E_eff * std::sqrt(f.R_eff * f.overlap) * f.overlap;
              const double cap =
                  c.p.mu_r * f.R_eff * (o.rolling_options.use_total_fn ? std::abs(res.fn) : fn_el);
              if (std::abs(norm(h.rolling) - cap) < 1e-9 * cap) ++rolling_limited;
            }
          }
        }
      }
    }
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GT(sliding, 50);  // the Coulomb branch was exercised
  EXPECT_GT(rolling_limited, 50);
}

TEST(ContactBatch, WallLanesMatchTheScalarLawBitForBit) {
  const double dt = 1.5e-5;
  for (RollingModel model : kModels) {
    for (const ContactOptions& o : option_sets(model)) {
      for (SimdWidth lanes : kWidths) {
        Rng r(41 + static_cast<int>(model));
        const int count = 23;
        WallContactBatch b;
        b.wall_velocity = {0.0, 0.0, 0.4};
        struct In {
          Vec3 n, v, w;
          double overlap, R, mass, inv_roll;
          PairParams p;
          ContactHistory h;
        };
        std::vector<In> in(count);
        for (int m = 0; m < count; ++m) {
          In& c = in[m];
          c.n = r.vec(1.0);
          c.n *= 1.0 / norm(c.n);
          c.R = r.u(0.004, 0.012);
          c.overlap = r.u(1e-6, 0.02) * c.R;
          c.v = r.vec(m % 3 == 0 ? 2.0 : 1e-3);
          c.w = r.vec(m % 5 == 0 ? 300.0 : 0.1);
          c.mass = r.u(1e-3, 1e-2);
          c.inv_roll = 1.0 / (1.4 * c.mass * c.R * c.R);
          c.p = random_params(r);
          c.h = random_history(r, m);
          b.set_contact(m, c.n, c.overlap, c.v, c.w, c.R, c.mass, c.inv_roll);
          b.set_params(m, c.p);
          b.set_history(m, c.h);
        }
        evaluate_contact_batch(model, b, count, o, dt, lanes);
        for (int m = 0; m < count; ++m) {
          const In& c = in[m];
          double arm;
          const ContactFrame f = wall_contact_frame(c.n, c.overlap, c.v, c.w, b.wall_velocity, c.R,
                                                    c.mass, c.inv_roll, arm);
          ContactHistory h = c.h;
          const ContactResult res = dispatch_rolling(model, [&]<class R>() {
            return ContactLaw<R>::evaluate(f, arm, 0.0, c.p, o, dt, h);
          });
          SCOPED_TRACE(::testing::Message()
                       << "model " << rolling_model_name(model) << ", lane " << m);
          expect_same_force_torque_history(b, m, res, h);
        }
      }
    }
  }
}
