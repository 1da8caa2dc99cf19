// Standing controller: from the state it starts in, it moves the CoM to the commanded height
// above the footholds with a minimum-jerk profile, keeping the start pose's CoM x, y and
// roll/pitch (the shanks then barely turn, which the passive ankles' +-25 deg need), and
// then holds the commanded base pose (CoM offset from the footholds' centre, height,
// roll/pitch/yaw) whenever a new one is given. Every foot is meant to be in
// stance; the WBC keeps a foot in contact fixed (no contact motion). A foot the sensors see
// in the air (e.g. dropped onto uneven ground) gets a swing reference that lowers it
// vertically above its foothold until it touches down (paper Sec. II-C, after [30]); its
// foothold is then re-captured where it landed.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sf/host/robot_model.h"
#include "sf/host/wbc.h"

namespace sf::host {

struct StandingSettings {
  double height_m = 0.46;  // CoM above the mean foothold (ankle centre) height
  double stand_up_duration_s = 2.0;
  // Settle phase before the WBC takes over (footd): the joints are held at their initial
  // angles by a joint PD until every foot has touched down and settle_min_s has passed.
  // Like the drives' own position mode on a real robot being lowered to the ground.
  double settle_kp_nm_per_rad = 300.0;
  double settle_kd_nms_per_rad = 8.0;
  double settle_min_s = 0.5;
  double settle_max_s = 3.0;  // then the WBC starts with whatever contacts there are
};

struct BasePoseCommand {
  Eigen::Vector2d com_offset_xy_m = Eigen::Vector2d::Zero();  // from the footholds' centre
  double height_m = 0.46;
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_offset_rad = 0.0;  // yaw relative to start
};

class StandingController {
 public:
  explicit StandingController(const StandingSettings &s);

  // Captures the footholds, CoM and base orientation of the model's current state.
  void start(const RobotModel &model, double t_s);
  bool started() const { return started_; }
  // A new pose to move to (minimum jerk over stand_up_duration_s from the current target).
  void command(const BasePoseCommand &pose, double t_s);
  WbcReference reference(double t_s) const;
  // The same, with touchdown references for the feet not in contact; re-captures the
  // footholds of feet that have just landed.
  WbcReference reference(double t_s, const RobotModel &model, const ContactMask &in_contact);
  ContactMask desired_contacts() const { return {true, true, true, true}; }
  bool settled(double t_s) const { return started_ && t_s >= t0_ + s_.stand_up_duration_s; }

 private:
  struct Pose {
    Eigen::Vector3d com;
    Eigen::Quaterniond quat;
  };
  Pose target_of(const BasePoseCommand &c) const;

  StandingSettings s_;
  bool started_ = false;
  double t0_ = 0.0;
  Pose from_, to_;
  Eigen::Vector3d foothold_centre_ = Eigen::Vector3d::Zero();
  double start_yaw_ = 0.0;
  std::array<Eigen::Vector3d, kNumLegs> footholds_{};
  ContactMask last_contact_{true, true, true, true};
  static constexpr double kTouchdownSpeed_mps = 0.15;
  static constexpr double kTouchdownLead_m = 0.02;  // target below the foot, so PD pulls down
};

}  // namespace sf::host
