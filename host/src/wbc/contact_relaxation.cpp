#include "sf/host/contact_relaxation.h"

namespace sf::host {

bool split_contact_rows(const HqpTask &priority0, const ContactMask &c, HqpTask &hard, HqpTask &contact_motion) {
  if (priority0.eq_rows() != kEomRows + 3 * kNumLegs) return false;
  const int nc = count_contacts(c);
  const int n_vars = static_cast<int>(priority0.a.cols());
  hard.set_rows(kEomRows + 3 * (kNumLegs - nc), priority0.ineq_rows(), n_vars);
  contact_motion.set_rows(3 * nc, 0, n_vars);
  hard.a.topRows(kEomRows) = priority0.a.topRows(kEomRows);
  hard.b.head(kEomRows) = priority0.b.head(kEomRows);
  int hard_row = kEomRows, motion_row = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int src = kEomRows + 3 * leg;  // contact_constraints() writes 3 rows per leg, in leg order
    HqpTask &dst = c[static_cast<size_t>(leg)] ? contact_motion : hard;
    int &row = c[static_cast<size_t>(leg)] ? motion_row : hard_row;
    dst.a.middleRows(row, 3) = priority0.a.middleRows(src, 3);
    dst.b.segment(row, 3) = priority0.b.segment(src, 3);
    row += 3;
  }
  hard.d = priority0.d;
  hard.f = priority0.f;
  return true;
}

}  // namespace sf::host
