// Averages over views (see image_summary.hpp).
#include "measure/image/image_summary.hpp"

#include <cmath>
#include <limits>

#include "dem/errors.hpp"
#include "numerics/mean_std.hpp"

namespace repose {
namespace {

// The mean of the finite values added; its sum and count are kept so that the two flanks can
// be pooled (left sum + right sum, not a mean of means).
struct Mean {
  double sum = 0;
  int n = 0;
  void add(double v) {
    if (!std::isfinite(v)) return;
    sum += v;
    ++n;
  }
  double mean() const { return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN(); }
};

}  // namespace

ImageSummary summarize_views(const std::vector<PileImageMeasurement>& views) {
  if (views.empty()) throw InputError("image summary: no views");
  Mean ll, lr, gl, gr;
  std::vector<double> head;  // each view's mean of its two flank lines
  Mean a, b, c, d, rms;
  double va = 0, vb = 0, vc = 0, vd = 0;
  for (const auto& m : views) {
    ll.add(m.line.angles.left);
    lr.add(m.line.angles.right);
    gl.add(m.gaussian.left);
    gr.add(m.gaussian.right);
    head.push_back(m.line.angles.mean);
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
  s.std_deg = mean_std(head).std;  // over the views with a line angle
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
