#include "sf/host/estimate_log.h"

namespace sf::host {
namespace {

std::string header() {
  std::string h =
      "t_s,tick,initialised,imu_lost,base_x_m,base_y_m,base_z_m,base_qw,base_qx,base_qy,base_qz,"
      "base_vx_mps,base_vy_mps,base_vz_mps,base_wx_radps,base_wy_radps,base_wz_radps,yaw_sd_rad,pos_sd_m";
  for (const char *l : kLegNames) {
    for (const char *c : {"fs_p_contact", "fs_p_slip", "fs_state", "ko_p_contact", "ko_p_slip", "ko_state", "in_filter",
                          "mahalanobis"}) {
      h += std::string(",") + l + "_" + c;
    }
  }
  return h + "\n";
}

}  // namespace

EstimateLog::EstimateLog(const std::string &path) : csv_(path, header(), "estimate log") {}

void EstimateLog::record(double t_s, uint32_t tick, const StateEstimation &est) {
  const BaseEstimator &f = est.filter();
  const BaseEstimate e = f.estimate();
  csv_.num(t_s, 4);
  csv_.num(static_cast<double>(tick), 0);
  csv_.text(f.initialised() ? "1" : "0");
  csv_.text(est.imu_lost() ? "1" : "0");
  for (int k = 0; k < 3; ++k) csv_.num(e.pos_w[k], 6);
  csv_.num(e.quat_wb.w(), 6);
  csv_.num(e.quat_wb.x(), 6);
  csv_.num(e.quat_wb.y(), 6);
  csv_.num(e.quat_wb.z(), 6);
  for (int k = 0; k < 3; ++k) csv_.num(e.linvel_w[k], 5);
  for (int k = 0; k < 3; ++k) csv_.num(e.angvel_b[k], 5);
  csv_.num(f.yaw_sd_rad(), 6);
  csv_.num(f.position_sd_m(), 6);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (ContactVariant v : {ContactVariant::kFootSensor, ContactVariant::kKinematicsOnly}) {
      const LegContact &c = est.contact(v, leg);
      csv_.num(c.p_contact, 4);
      csv_.num(c.p_slip, 4);
      csv_.num(static_cast<double>(c.state), 0);
    }
    csv_.text(f.contact_active(leg) ? "1" : "0");
    csv_.num(f.last_mahalanobis(leg), 3);
  }
  csv_.end_row();
}

}  // namespace sf::host
