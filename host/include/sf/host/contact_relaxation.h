// What the WBC does on a tick where Table II's priority 0 cannot be met exactly.
//
// Priority 0 holds the floating-base dynamics, the stance feet's no-motion rows, the swing
// legs' lambda = 0 and every inequality (torque limits, friction pyramids, load bounds, joint
// limits). When those conflict (a stance foot sliding or caught on a stone edge, so stopping
// it needs more than the drives or the friction cone allow) the strict HQP's slack phase
// trades all of them against each other with equal weights: measured on the walk sweep, the
// dynamics rows then missed by up to 2e4 and the torque rows by ~1e3 Nm, the torques were
// not the robot's, and 12 of 13 falls followed such ticks.
//
// The relaxed hierarchy keeps what is physics or hardware hard and lets only the stance feet's
// kinematic wish give:
//   0a  floating-base EoM, lambda = 0 in swing, every inequality of priority 0
//   0b  stance feet's no-motion rows (least squares in what 0a leaves)
//   1, 2 as in Table II
// It is solved only on the ticks where the strict priority 0 needed slack (or failed), only
// with `controller.relax_contact_motion` (off by default), and used only where 0a is met
// exactly. Measured with it on, walk sweep (4 terrain walks x 2 controllers x seeds 1-6): 20 of
// 48 walked (strict: 21); mean time to a fall or the end 11.05 s (strict 11.31 s); one fall
// became a walk (blocks, standard, seed 2), two walks falls (V planks, standard, seed 2;
// blocks, standard, seed 5). The slack ticks go with the falls but do not cause them: giving
// the robot consistent torques on them does not keep it up.
#pragma once

#include "sf/host/hqp.h"
#include "sf/host/wbc_tasks.h"

namespace sf::host {

constexpr int kEomRows = 6;  // floating_base_eom()'s rows, the first of priority 0

// Splits priority 0 as written by WholeBodyController (floating_base_eom(), then
// contact_constraints()' 3 rows per leg in leg order, then the inequalities) into level 0a
// (`hard`) and level 0b (`contact_motion`). false (nothing split) when priority 0 has not that
// layout's kEomRows + 3 kNumLegs equality rows. No heap allocation.
bool split_contact_rows(const HqpTask &priority0, const ContactMask &c, HqpTask &hard, HqpTask &contact_motion);

}  // namespace sf::host
