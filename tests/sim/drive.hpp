#pragma once
// The drive the lazy-sensor tests give an eager and a lazy simulator alike.

#include "sim/simulator.hpp"

namespace ob::test {

//! 30 steps of `dt` seconds at 0.8 m/s, turning at 0.4 rad/s from the 16th step on; each step's
//! output goes to `on_step(SimOutput&)`.
template <class OnStep>
void driveTurningHalfWay(sim::Simulator& sim, double dt, OnStep on_step) {
  msgs::Twist cmd;
  cmd.linear.x = 0.8;
  for (int i = 0; i < 30; ++i) {
    if (i == 15) cmd.angular.z = 0.4;
    sim.setCommand(cmd);
    sim::SimOutput out = sim.step(msgs::Duration::fromSeconds(dt));
    on_step(out);
  }
}

}  // namespace ob::test
