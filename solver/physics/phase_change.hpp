// The static/mobile phase change of bed sediment (the paper's section 3.1): a static
// particle that yields becomes mobile; a mobile particle that has been unyielded and
// slower than rest_speed for rest_time becomes static again (deposition; the wait keeps
// marginal particles from switching back and forth every step). Other phases never
// change.
#pragma once

#include "config/case_config.hpp"
#include "core/types.hpp"

namespace df {

struct PhaseChange {
  Real rest_speed2 = 1e-4;  // squared rest speed
  Real rest_time = 0.05;

  explicit PhaseChange(const PhaseChangeConfig& c) : rest_speed2(c.rest_speed * c.rest_speed), rest_time(c.rest_time) {}

  // The phase after a step of dt; `at_rest` is the time a mobile particle has been at
  // rest and unyielded, updated here (a static one's is its own business: 0, or with the
  // stress criterion the time overloaded, physics/erosion_by_stress.hpp; reset when it goes).
  Phase next(Phase now, bool yielded, Real speed2, Real dt, Real& at_rest) const {
    if (now == Phase::SedimentStatic) {
      if (!yielded) return now;
      at_rest = 0;
      return Phase::SedimentMobile;
    }
    if (now != Phase::SedimentMobile) return now;
    at_rest = !yielded && speed2 <= rest_speed2 ? at_rest + dt : 0;
    if (at_rest == 0 || at_rest < rest_time) return now;  // moving or yielded: stays (rest_time 0 too)
    at_rest = 0;
    return Phase::SedimentStatic;
  }
};

}  // namespace df
