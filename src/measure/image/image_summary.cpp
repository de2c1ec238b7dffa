// Averages over views (see image_summary.hpp).
#include "measure/image/image_summary.hpp"

#include <cmath>
#include <limits>

#include "dem/errors.hpp"

namespace repose {
namespace {

struct Mean {
  double sum = 0, sq = 0;
  int n = 0;
  void add(double v) {
    if (!std::isfinite(v)) return;
    sum += v;
    sq += v * v;
    ++n;
  }
  double mean() const { return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN(); }
  double std() const {
    if (n < 2) return std::numeric_limits<double>::quiet_NaN();
    return std::sqrt(std::max(0.0, (sq - sum * sum / n) / (n - 1)));
  }
};

}  // namespace

ImageSummary summarize_views(const std::vector<PileImageMeasurement>& views) {
  if (views.empty()) throw InputError("image summary: no views");
  Mean ll, lr, gl, gr, head;
  Mean a, b, c, d, rms;
  double va = 0, vb = 0, vc = 0, vd = 0;
  for (const auto& m : views) {
    ll.add(m.line.angles.left);
    lr.add(m.line.angles.right);
    gl.add(m.gaussian.left);
    gr.add(m.gaussian.right);
    head.add(m.line.angles.mean);
    a.add(m.bell.a);
    b.add(m.bell.b);
    c.add(m.bell.c);
    d.add(m.bell.d);
    rms.add(m.bell.rms);
    va += m.bell.se_a * m.bell.se_a;
    vb += m.bell.se_b * m.bell.se_b;
    vc += m.bell.se_c * m.bell.se_c;
    vd += m.bell.se_d * m.bell.se_d;
  }
  ImageSummary s;
  s.views = static_cast<int>(views.size());
  auto both = [](const Mean& l, const Mean& r) {
    Mean all = l;
    all.sum += r.sum;
    all.n += r.n;
    return FlankAngles{l.mean(), r.mean(), all.mean()};
  };
  s.line = both(ll, lr);
  s.gaussian = both(gl, gr);
  s.headline = s.line;
  s.std_deg = head.std();
  const double n = s.views;
  s.bell.a = a.mean();
  s.bell.b = b.mean();
  s.bell.c = c.mean();
  s.bell.d = d.mean();
  s.bell.rms = rms.mean();
  s.bell.se_a = std::sqrt(va) / n;
  s.bell.se_b = std::sqrt(vb) / n;
  s.bell.se_c = std::sqrt(vc) / n;
  s.bell.se_d = std::sqrt(vd) / n;
  s.bell.with_offset = views.front().bell.with_offset;
  s.bell.converged = true;
  for (const auto& m : views) s.bell.converged = s.bell.converged && m.bell.converged;
  return s;
}

}  // namespace repose
