// A deflected, moving state of n modes for the state-to-state tests.
#pragma once

#include <flexarm/arm_state.hpp>

namespace flexarm::testing {

/// theta = 0.1 rad, theta' = 0.4 rad/s, delta_i = 2e-3 / (1 + i^2), delta_i' = 0.05 / (1 + i): every mode vibrating.
inline ArmState<double> vibrating_state(int n) {
  auto state = ArmState<double>::rest(0.1, n);
  state.angle_rate = 0.4;
  for (int i = 0; i < n; ++i) {
    state.deflection(i) = 2e-3 / (1 + i * i);
    state.deflection_rate(i) = 0.05 / (1 + i);
  }
  return state;
}

}  // namespace flexarm::testing
