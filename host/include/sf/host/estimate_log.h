// What footd estimated, one CSV row per control tick (host_estimate.csv next to the command
// log): the base estimate (in the estimator's W: origin and yaw zero at initialisation), its
// uncertainty, and per leg both contact variants and the filter's use of the leg. The bench's
// truth is compared with it offline (tools/sf_analysis/estimation.py), never in footd.
// Columns: t_s, tick, initialised, imu_lost, base_{x,y,z}_m, base_q{w,x,y,z},
// base_v{x,y,z}_mps, base_w{x,y,z}_radps, yaw_sd_rad, pos_sd_m, then per leg <L>_:
// fs_p_contact, fs_p_slip, fs_state, ko_p_contact, ko_p_slip, ko_state (fs: with the foot's
// force sensing, ko: kinematics/dynamics only; state 0 swing, 1 stance, 2 slip),
// in_filter, mahalanobis.
#pragma once

#include <string>

#include "sf/host/csv_writer.h"
#include "sf/host/state_estimation.h"

namespace sf::host {

class EstimateLog {
 public:
  explicit EstimateLog(const std::string &path);
  void record(double t_s, uint32_t tick, const StateEstimation &est);
  void flush() { csv_.flush(); }

 private:
  CsvBlockWriter csv_;
};

}  // namespace sf::host
