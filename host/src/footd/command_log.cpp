#include "sf/host/command_log.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "sf/host/wbc_tasks.h"

namespace sf::host {
namespace {

constexpr int kLoggedLevels = 3;  // Table II's priorities

const char *plane_status_name(PlaneFitStatus s) {
  switch (s) {
    case PlaneFitStatus::kFitted: return "fitted";
    case PlaneFitStatus::kHeldTooFewPoints: return "held_too_few_points";
    case PlaneFitStatus::kHeldDegenerate: return "held_degenerate";
  }
  return "unknown";
}

std::string header() {
  std::string h =
      "t_s,tick,phase,solve_ok,mode,gamma,plane_status,plane_nx,plane_ny,plane_nz,"
      "plane_cx_m,plane_cy_m,plane_cz_m";
  for (const char *l : kLegNames) {
    const std::string p = std::string(",") + l + "_";
    for (const char *c :
         {"contact", "sensed_valid", "sensed_nx", "sensed_ny", "sensed_nz", "used_nx", "used_ny", "used_nz", "cmd_fx_n",
          "cmd_fy_n", "cmd_fz_n", "meas_fx_n", "meas_fy_n", "meas_fz_n", "px_m", "py_m", "pz_m"}) {
      h += p + c;
    }
  }
  // The WBC's view of the base and its solve (for diagnosing the controller offline).
  for (const char *c : {"com_ref_x_m", "com_ref_y_m", "com_ref_z_m", "com_x_m", "com_y_m", "com_z_m", "com_vel_x_mps",
                        "com_vel_y_mps", "com_vel_z_mps", "att_err_x_rad", "att_err_y_rad", "att_err_z_rad"}) {
    h += std::string(",") + c;
  }
  for (int p = 0; p < kLoggedLevels; ++p) {
    for (const char *c : {"phase", "rank", "residual_sq", "slack_sq"}) h += ",hqp" + std::to_string(p) + "_" + c;
  }
  h += ",contact_motion_relaxed,contact_motion_residual_sq";
  for (const char *l : kLegNames) {
    h += std::string(",") + l + "_load_bound_n";
    for (const char *j : kJointNames) h += std::string(",") + l + "_" + j + "_tau_nm";
  }
  h += "\n";
  return h;
}

}  // namespace

CommandLog::CommandLog(const std::string &path) : csv_(path, header(), "command log") {}

void CommandLog::record(double t_s, uint32_t tick, bool wbc_active, bool solve_ok, ControllerMode mode,
                        const ContactInput &contacts, const WbcReference &ref, const WbcOutput &out,
                        const HierarchicalQp &hqp, const std::array<double, kNumJoints> &torque_nm,
                        const RobotModel &model, const FootDriver &feet) {
  const double nan = std::nan("");
  const bool commanded = wbc_active && solve_ok;
  csv_.num(t_s, 4);
  csv_.num(static_cast<double>(tick), 0);
  csv_.text(wbc_active ? "wbc" : "settle");
  csv_.text(solve_ok ? "1" : "0");
  csv_.text(controller_mode_name(mode));
  csv_.num(wbc_active ? out.gamma : nan, 3);
  csv_.text(wbc_active ? plane_status_name(out.plane_status) : "none");
  for (int k = 0; k < 3; ++k) csv_.num(wbc_active ? out.plane_normal_w[k] : nan, 5);
  for (int k = 0; k < 3; ++k) csv_.num(wbc_active ? out.plane_centroid_w[k] : nan, 5);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const size_t i = static_cast<size_t>(leg);
    const FootState &f = feet.foot(leg);
    const bool sensed = wbc_active && contacts.sensed_normal_valid[i];
    csv_.text(contacts.in_contact[i] ? "1" : "0");
    csv_.text(sensed ? "1" : "0");
    // The sole's own normal (the WBC's, in used_n*, is low-passed over the stance).
    const Eigen::Vector3d sole_n_w = contacts.sensed_q_wf[i] * Eigen::Vector3d::UnitZ();
    for (int k = 0; k < 3; ++k) csv_.num(sensed ? sole_n_w[k] : nan, 5);
    for (int k = 0; k < 3; ++k) csv_.num(wbc_active ? out.frames[i].n[k] : nan, 5);
    for (int k = 0; k < 3; ++k) csv_.num(commanded ? out.x[lambda_index(leg) + k] : nan, 3);
    // The foot's measured force (at the ankle centre, in F) in W through the same corrected
    // sole orientation the sensed normal came from.
    const bool measured = sensed && f.wrench_usable();
    const Eigen::Vector3d meas_w =
        measured ? Eigen::Vector3d(contacts.sensed_q_wf[i] * f.force_n) : Eigen::Vector3d::Constant(nan);
    for (int k = 0; k < 3; ++k) csv_.num(meas_w[k], 3);
    for (int k = 0; k < 3; ++k) csv_.num(model.leg(leg).ankle_pos_w[k], 5);
  }
  for (int k = 0; k < 3; ++k) csv_.num(wbc_active ? ref.com_pos_w[k] : nan, 5);
  for (int k = 0; k < 3; ++k) csv_.num(model.com_w()[k], 5);
  for (int k = 0; k < 3; ++k) csv_.num(model.com_vel_w()[k], 4);
  const Eigen::Vector3d att_err = attitude_error_w(ref.base_quat_wb, model);
  for (int k = 0; k < 3; ++k) csv_.num(wbc_active ? att_err[k] : nan, 5);
  for (int p = 0; p < kLoggedLevels; ++p) {
    const bool solved = wbc_active && p < hqp.num_levels() && hqp.report(p).ok;
    const HqpLevelReport &r = hqp.report(std::min(p, hqp.num_levels() - 1));
    csv_.text(!solved ? "none" : (r.phase == HqpPhase::kExact ? "exact" : "slack"));
    csv_.num(solved ? r.rank : nan, 0);
    csv_.num(solved ? r.eq_residual_sq : nan, 4);
    csv_.num(solved ? r.slack_sq : nan, 4);
  }
  const bool relaxed = commanded && out.contact_motion_relaxed;
  csv_.text(relaxed ? "1" : "0");
  csv_.num(relaxed ? out.contact_motion_residual_sq : nan, 4);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const size_t i = static_cast<size_t>(leg);
    csv_.num(wbc_active && contacts.in_contact[i] ? contacts.max_normal_force_n[i] : nan, 1);
    for (int j = 0; j < kJointsPerLeg; ++j) csv_.num(torque_nm[static_cast<size_t>(leg * kJointsPerLeg + j)], 2);
  }
  csv_.end_row();
}

}  // namespace sf::host
