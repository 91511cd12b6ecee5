#pragma once
/// \file step_count.h
/// The check shared by the time-stepping tools that a scene's duration and time step make a run of at
/// least one step and at most a bound (kMaxSteps, or a tool's tighter one): a duration below dt/2, a step
/// so small or a duration so long that the count overflows or the run would not end in any useful time
/// would otherwise run zero steps and report success, or run for ever.
#include <string>

namespace gw {

class Scene;

/// The largest number of steps a run may take (2^40, also time.n_steps' bound: far beyond any run
/// that finishes).
constexpr double kMaxSteps = 1099511627776.0;

/// The most steps a run may take, and what the bound stands for in a message (e.g. "2^40").
struct StepBound {
  double max_steps = kMaxSteps;
  std::string why = "2^40";
};

/// Throws gw::InputError naming the scene's file, the key to change and the allowed range unless
/// duration / dt (both [s]) lies in [1/2, bound.max_steps] (a dt that is not positive and finite is
/// too many steps). Too few steps blame time.duration; too many blame `dt_key` when the scene sets it
/// and the duration would fit at `dt_natural` (the step the tool picks by itself, e.g. t_c/50 or the
/// CFL limit [s]), else time.duration.
void check_step_count(const Scene& scene, double duration, double dt, const std::string& dt_key, double dt_natural,
                      const StepBound& bound = {});

}  // namespace gw
