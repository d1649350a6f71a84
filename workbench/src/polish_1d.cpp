#include "deckhand/workbench/polish_1d.hpp"

#include <algorithm>

namespace deckhand::workbench {

Polish1dPoint polish_1d(const ResidualAt& f, const Polish1dOptions& o, Polish1dPoint best) {
  Eigen::VectorXd r;
  double dir = 1.0;  // the side tried first: the one that last paid
  for (double h = std::max(o.start_step, o.min_step); best.evaluations < o.max_evaluations && h >= o.min_step;) {
    bool moved = false;
    for (const double side : {dir, -dir}) {
      const double v = std::clamp(best.x + side * h, o.lower, o.upper);
      if (v == best.x || best.evaluations >= o.max_evaluations) continue;
      ++best.evaluations;
      if (!f(v, r)) continue;
      const double c = r.squaredNorm();
      if (c < best.rss) {
        best.x = v;
        best.rss = c;
        best.residual = r;
        dir = side;
        moved = true;
        break;
      }
    }
    if (!moved) h *= 0.5;
  }
  return best;
}

}  // namespace deckhand::workbench
