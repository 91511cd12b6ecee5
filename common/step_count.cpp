#include "common/step_count.h"

#include <cmath>
#include <cstdio>

#include "common/scene.h"

namespace gw {

void check_step_count(const Scene& scene, double duration, double dt, const std::string& dt_key, double dt_natural) {
  const double steps = duration / dt;
  if (steps >= 0.5 && steps <= kMaxSteps) return;
  char msg[320];
  if (steps < 0.5) {
    std::snprintf(msg, sizeof msg,
                  "%.4g s is below half the time step dt = %.4g s: the run would take no step (allowed: "
                  "%.4g s <= time.duration <= %.4g s)", duration, dt, 0.5 * dt, kMaxSteps * dt);
    scene.fail("time.duration", msg);
  }
  if (scene.has(dt_key) && duration / dt_natural <= kMaxSteps) {
    std::snprintf(msg, sizeof msg,
                  "dt = %.4g s makes time.duration = %.4g s %.4g steps, more than 2^40 (allowed: %s >= %.4g s)",
                  dt, duration, steps, dt_key.c_str(), duration / kMaxSteps);
    scene.fail(dt_key, msg);
  }
  std::snprintf(msg, sizeof msg,
                "%.4g s is %.4g steps of dt = %.4g s, more than 2^40 (allowed: %.4g s <= time.duration <= %.4g s)",
                duration, steps, dt, 0.5 * dt, kMaxSteps * dt);
  scene.fail("time.duration", msg);
}

}  // namespace gw
