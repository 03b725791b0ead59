// Random 1D springs for the equivalence programs of chapters 1 to 3 (see equivalence.h).
#pragma once

#include "equivalence.h"
#include "spring_1d.h"

namespace wb::equivalence {

/// A spring of mass 0.2 to 5 and stiffness 0.2 to 50.
inline Spring1D spring(Draw& d) { return Spring1D(d.uniform(0.2, 5), d.uniform(0.2, 50)); }

inline std::string text(const Spring1D& s) {
  return "m = " + std::to_string(s.m) + ", k = " + std::to_string(s.k);
}

/// A state (q, v), each of either sign and magnitude up to 2; its text is "(q, v)".
inline State1D state(Draw& d) { return State1D{d.either_sign(0, 2), d.either_sign(0, 2)}; }

inline std::string text(const State1D& y) {
  return "(" + std::to_string(y.q) + ", " + std::to_string(y.v) + ")";
}

inline Numbers& operator<<(Numbers& out, const State1D& y) { return out << y.q << y.v; }

}  // namespace wb::equivalence
