// host/backend: how far each hex's scaled Jacobian can have moved since it was last computed,
// from how far its nodes moved since. A quality sweep (the mesh's inverted count and min Js after
// every block of Laplacian passes) then computes again only the hexes whose bound lets them be the
// minimum or inverted, and gets the stats that computing every hex would give, to the bit: a plain
// pass moves every node a little, so change lists say "all", but nearly every hex stays far above
// the minimum.
//
// Why the bound holds. A corner's Js is det[u1, u2, u3] of the unit vectors of its three edges,
// clamped to [-1, 1] (which only shrinks a change). Moving an edge from a to b moves its unit
// vector by at most 2 |b - a| / |a|. The determinant is linear in each unit vector, and at most 1
// in size for unit vectors, so the corner's Js moves by at most the sum of the three. An edge's
// ends each moved at most D, the longest path (summed |dx| + |dy| + |dz|, at least its length) of
// the hex's nodes, so |dJs| <= 3 * 2 * 2D / L, with L the hex's shortest edge when its Js was
// computed. The hex's Js, the minimum over corners, moves no more than its corners. kSlack covers
// the rounding of Js itself (a few ulps of 1) and of the sums.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

extern "C" {
#include "common/hex_topology.h"
}

namespace hexsmooth {

class JsBounds {
 public:
  static constexpr double kPerDrift = 12.5;  // 12 with room for rounding
  static constexpr double kSlack = 1e-12;

  JsBounds(int32_t nodes, int32_t hexes)
      : drift_(size_t(nodes), 0.0), bound_(size_t(hexes), 0.0), shortest_(size_t(hexes), 0.0) {}

  // Node n moved by (dx, dy, dz); lost(n): by an unknown amount (a ghost took its owner's place).
  void moved(int32_t n, double dx, double dy, double dz) {
    drift_[n] += std::fabs(dx) + std::fabs(dy) + std::fabs(dz);
  }
  void lost(int32_t n) { drift_[n] = HUGE_VAL; }

  // Hex h's Js was just computed, at these node positions.
  void computed(int32_t h, const double* x, const double* y, const double* z,
                const int32_t* hex_nodes) {
    bound_[h] = 0.0, shortest_[h] = shortest_edge(x, y, z, hex_nodes + HS_HEX_CORNERS * h);
  }

  // Takes the drift of hex h's nodes since the last take into its bound (every hex must take it
  // before forget_drift).
  void take_drift(int32_t h, const int32_t* hex_nodes) {
    // Without branches (a maximum of eight random drifts mispredicts): std::max is one maxsd.
    double d = 0.0;
    bool nan = false;
    for (int a = 0; a < HS_HEX_CORNERS; ++a) {
      const double di = drift_[hex_nodes[HS_HEX_CORNERS * h + a]];
      d = std::max(d, di), nan |= di != di;
    }
    if (nan) d = HUGE_VAL;  // a NaN position: the hex is computed again
    if (d != 0.0) bound_[h] += shortest_[h] > 0.0 ? kPerDrift * d / shortest_[h] : HUGE_VAL;
  }
  void forget_drift(int32_t n) { drift_[n] = 0.0; }
  void forget_all_drift() { std::fill(drift_.begin(), drift_.end(), 0.0); }

  // Whether hex h's Js is the one at the current positions (nothing moved since).
  bool exact(int32_t h) const { return bound_[h] == 0.0; }

  // The least and most the Js of a hex can be now, given `js` from when it was computed.
  double low(int32_t h, double js) const { return js - bound_[h] - kSlack; }
  double high(int32_t h, double js) const { return js + bound_[h] + kSlack; }

 private:
  static double shortest_edge(const double* x, const double* y, const double* z,
                              const int32_t* corners) {
    double m2 = HUGE_VAL;
    for (int e = 0; e < HS_HEX_EDGES; ++e) {
      const int32_t p = corners[hs_hex_edges[e][0]], q = corners[hs_hex_edges[e][1]];
      const double dx = x[q] - x[p], dy = y[q] - y[p], dz = z[q] - z[p];
      const double e2 = dx * dx + dy * dy + dz * dz;
      m2 = std::min(m2, e2);  // one minsd (std::fmin is a library call, a branch mispredicts)
    }
    return std::sqrt(m2);
  }

  std::vector<double> drift_;     // per node, since the last forget_drift
  std::vector<double> bound_;     // per hex, since its Js was computed
  std::vector<double> shortest_;  // per hex, its shortest edge then
};

}  // namespace hexsmooth
