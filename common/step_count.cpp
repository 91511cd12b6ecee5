#include "common/step_count.h"

#include <cmath>
#include <cstdio>

#include "common/scene.h"

namespace gw {

void check_step_count(const Scene& scene, double duration, double dt, const std::string& dt_key, double dt_natural,
                      const StepBound& bound) {
  const double steps = dt > 0.0 && std::isfinite(dt) ? duration / dt : HUGE_VAL;
  const double n_max = bound.max_steps;
  const char* why = bound.why.c_str();
  if (steps >= 0.5 && steps <= n_max) return;
  char msg[400];
  if (steps < 0.5) {
    std::snprintf(msg, sizeof msg,
                  "%.4g s is below half the time step dt = %.4g s: the run would take no step (allowed: "
                  "%.4g s <= time.duration <= %.4g s)", duration, dt, 0.5 * dt, n_max * dt);
    scene.fail("time.duration", msg);
  }
  if (scene.has(dt_key) && duration / dt_natural <= n_max) {
    std::snprintf(msg, sizeof msg,
                  "dt = %.4g s makes time.duration = %.4g s %.4g steps, more than %s (allowed: %s >= %.4g s)",
                  dt, duration, steps, why, dt_key.c_str(), duration / n_max);
    scene.fail(dt_key, msg);
  }
  std::snprintf(msg, sizeof msg,
                "%.4g s is %.4g steps of dt = %.4g s, more than %s (allowed: %.4g s <= time.duration <= %.4g s)",
                duration, steps, dt, why, 0.5 * dt, n_max * dt);
  scene.fail("time.duration", msg);
}

}  // namespace gw
