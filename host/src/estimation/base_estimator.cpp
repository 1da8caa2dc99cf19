// Contact-aided right-invariant EKF (see base_estimator.h). Indices of the 27-dim error:
// 0 rotation, 3 velocity, 6 position, 9 + 3 i contact point i, 21 gyro bias, 24 accel bias.
#include "sf/host/base_estimator.h"

#include <algorithm>
#include <cmath>

namespace sf::host {
namespace {

constexpr int kR = 0, kV = 3, kP = 6, kD = 9, kBg = 21, kBa = 24;
constexpr int d_index(int leg) { return kD + 3 * leg; }

Eigen::Matrix3d skew(const Eigen::Vector3d &w) {
  Eigen::Matrix3d m;
  m << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return m;
}

Eigen::Matrix3d exp_so3(const Eigen::Vector3d &w) {
  const double th = w.norm();
  const Eigen::Matrix3d k = skew(w);
  if (th < 1e-9) return Eigen::Matrix3d::Identity() + k;
  return Eigen::Matrix3d::Identity() + std::sin(th) / th * k + (1.0 - std::cos(th)) / (th * th) * k * k;
}

// Left Jacobian of SO(3): exp of (w, rho) in SE_K(3) has translation parts J_l(w) rho.
Eigen::Matrix3d left_jacobian(const Eigen::Vector3d &w) {
  const double th = w.norm();
  const Eigen::Matrix3d k = skew(w);
  if (th < 1e-6) return Eigen::Matrix3d::Identity() + 0.5 * k;
  return Eigen::Matrix3d::Identity() + (1.0 - std::cos(th)) / (th * th) * k +
         (th - std::sin(th)) / (th * th * th) * k * k;
}

bool finite(const Eigen::Vector3d &v) { return v.allFinite(); }

}  // namespace

const char *imu_reject_name(ImuReject r) {
  switch (r) {
    case ImuReject::kNone: return "none";
    case ImuReject::kNonFinite: return "non_finite";
    case ImuReject::kSaturated: return "saturated";
    case ImuReject::kDeviceError: return "device_error";
    case ImuReject::kImplausible: return "implausible";
    case ImuReject::kCount: break;
  }
  return "?";
}

BaseEstimator::BaseEstimator(const BaseEstimatorSettings &s) : s_(s) { reset(); }

void BaseEstimator::reset() {
  initialised_ = false;
  have_t_ = false;
  init_n_ = 0;
  init_f_sum_.setZero();
  init_w_sum_.setZero();
  P_.setZero();
  active_.fill(false);
  slipping_.fill(false);
  rejected_run_.fill(0);
  mahal_.fill(0.0);
  for (auto &d : d_) d.setZero();
}

ImuReject BaseEstimator::check(const ImuSample &imu) const {
  if (!finite(imu.gyro_radps) || !finite(imu.accel_mps2)) return ImuReject::kNonFinite;
  if (imu.device_error) return ImuReject::kDeviceError;
  if (imu.saturated) return ImuReject::kSaturated;
  // Beyond any MEMS IMU's range: a corrupted sample that passed the frame checks.
  if (imu.gyro_radps.norm() > 50.0 || imu.accel_mps2.norm() > 2000.0) return ImuReject::kImplausible;
  return ImuReject::kNone;
}

Eigen::Vector3d BaseEstimator::ankle_in_imu(const LegMeasurement &m) const {
  return s_.r_bi.transpose() * (m.ankle_pos_b - s_.p_bi);
}

void BaseEstimator::initialise(const std::array<LegMeasurement, kNumLegs> &legs) {
  const Eigen::Vector3d f = init_f_sum_ / init_n_;
  // Specific force at rest points up in W: R_WI f = |f| e_z. Yaw of the base: zero.
  const Eigen::Vector3d f_b = s_.r_bi * f;
  Eigen::Matrix3d r_wb = Eigen::Quaterniond::FromTwoVectors(f_b, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double yaw = std::atan2(r_wb(1, 0), r_wb(0, 0));
  r_wb = Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * r_wb;
  R_ = r_wb * s_.r_bi;
  p_ = r_wb * s_.p_bi;  // base origin at W's origin
  v_.setZero();
  bg_ = init_w_sum_ / init_n_;
  ba_.setZero();
  P_.setZero();
  const double t2 = s_.init_tilt_sd_rad * s_.init_tilt_sd_rad;
  P_.block<3, 3>(kR, kR).diagonal() << t2, t2, s_.init_yaw_sd_rad * s_.init_yaw_sd_rad;
  P_.block<3, 3>(kV, kV) = Eigen::Matrix3d::Identity() * s_.init_velocity_sd_mps * s_.init_velocity_sd_mps;
  P_.block<3, 3>(kP, kP) = Eigen::Matrix3d::Identity() * s_.init_position_sd_m * s_.init_position_sd_m;
  P_.block<3, 3>(kBg, kBg) = Eigen::Matrix3d::Identity() * s_.init_gyro_bias_sd_radps * s_.init_gyro_bias_sd_radps;
  P_.block<3, 3>(kBa, kBa) = Eigen::Matrix3d::Identity() * s_.init_accel_bias_sd_mps2 * s_.init_accel_bias_sd_mps2;
  initialised_ = true;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegMeasurement &m = legs[static_cast<size_t>(leg)];
    if (m.valid && m.contact) add_contact(leg, ankle_in_imu(m));
  }
}

bool BaseEstimator::propagate(const ImuSample &imu, double t_s, const std::array<LegMeasurement, kNumLegs> &legs) {
  const ImuReject why = check(imu);
  if (why != ImuReject::kNone) {
    ++counters_.imu_rejected[static_cast<size_t>(why)];
    return false;
  }
  if (!initialised_) {
    bool still = std::fabs(imu.accel_mps2.norm() - s_.gravity_mps2) < s_.init_accel_tol_mps2 &&
                 imu.gyro_radps.norm() < s_.init_gyro_tol_radps;
    for (const LegMeasurement &m : legs) still = still && (!m.valid || m.joints_still);
    if (!still) {
      init_n_ = 0;
      init_f_sum_.setZero();
      init_w_sum_.setZero();
      return false;
    }
    init_f_sum_ += imu.accel_mps2;
    init_w_sum_ += imu.gyro_radps;
    if (++init_n_ >= s_.init_samples) {
      initialise(legs);
      last_t_s_ = t_s;
      have_t_ = true;
      last_gyro_ = imu.gyro_radps - bg_;
    }
    return false;
  }
  const double dt = t_s - last_t_s_;
  last_t_s_ = t_s;
  if (!(dt > 0.0) || dt > s_.max_dt_s) {
    // Not integrated: the next sample starts from here. What the gyro and accelerometer did
    // meanwhile is unknown: the attitude and velocity are as uncertain as at initialisation
    // again (the legs and gravity bring them back).
    ++counters_.long_gaps;
    const double gap = std::isfinite(dt) ? std::fabs(dt) : 1e9;
    const double tilt = std::min(s_.init_tilt_sd_rad, gap * s_.gap_rate_sd_radps);
    const double vel = std::min(s_.init_velocity_sd_mps, gap * s_.gap_accel_sd_mps2);
    P_.block<3, 3>(kR, kR).diagonal().array() += tilt * tilt;
    P_.block<3, 3>(kV, kV).diagonal().array() += vel * vel;
    return false;
  }
  const Eigen::Vector3d w = imu.gyro_radps - bg_, a = imu.accel_mps2 - ba_;
  last_gyro_ = w;
  const Eigen::Vector3d g(0.0, 0.0, -s_.gravity_mps2);

  // Error dynamics A (right-invariant, biases in the body frame), sparse: a list of 3x3
  // blocks. Phi = I + A dt (first order at 400 Hz), so Phi P Phi^T = P + M + M^T + M F^T with
  // F = A dt and M = F P, computed block by block (a dense 27^3 product costs 10x more).
  struct Block {
    int row, col;
    Eigen::Matrix3d m;
  };
  std::array<Block, 6 + kNumLegs> F;
  int nf = 0;
  F[static_cast<size_t>(nf++)] = {kV, kR, skew(g) * dt};
  F[static_cast<size_t>(nf++)] = {kP, kV, Eigen::Matrix3d::Identity() * dt};
  F[static_cast<size_t>(nf++)] = {kR, kBg, -R_ * dt};
  F[static_cast<size_t>(nf++)] = {kV, kBg, -skew(v_) * R_ * dt};
  F[static_cast<size_t>(nf++)] = {kV, kBa, -R_ * dt};
  F[static_cast<size_t>(nf++)] = {kP, kBg, -skew(p_) * R_ * dt};
  for (int leg = 0; leg < kNumLegs; ++leg)
    if (active_[static_cast<size_t>(leg)])
      F[static_cast<size_t>(nf++)] = {d_index(leg), kBg, -skew(d_[static_cast<size_t>(leg)]) * R_ * dt};
  Phi_.setZero();  // M = F P
  for (int b = 0; b < nf; ++b) {
    const Block &f = F[static_cast<size_t>(b)];
    Phi_.block<3, kEkfDim>(f.row, 0).noalias() += f.m * P_.block<3, kEkfDim>(f.col, 0);
  }
  A_.setZero();  // M F^T
  for (int b = 0; b < nf; ++b) {
    const Block &f = F[static_cast<size_t>(b)];
    A_.block<kEkfDim, 3>(0, f.row).noalias() += Phi_.block<kEkfDim, 3>(0, f.col) * f.m.transpose();
  }
  P_ += Phi_ + Phi_.transpose() + A_;

  // Process noise: Ad_X blockdiag(Q_g, Q_a, 0, Q_d ...) Ad_X^T + bias walks, times dt
  // (Phi Q Phi^T = Q to first order).
  const double qg = s_.gyro_noise_radps_per_sqrthz * s_.gyro_noise_radps_per_sqrthz * dt;
  const double qa = s_.accel_noise_mps2_per_sqrthz * s_.accel_noise_mps2_per_sqrthz * dt;
  // rotation-driven terms: column block "R" of Ad_X is [R; v^R; p^R; d_i^R]
  std::array<Eigen::Matrix3d, 3 + kNumLegs> rot_col;
  rot_col[0] = R_;
  rot_col[1] = skew(v_) * R_;
  rot_col[2] = skew(p_) * R_;
  int blocks[3 + kNumLegs] = {kR, kV, kP, -1, -1, -1, -1};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!active_[static_cast<size_t>(leg)]) continue;
    rot_col[static_cast<size_t>(3 + leg)] = skew(d_[static_cast<size_t>(leg)]) * R_;
    blocks[3 + leg] = d_index(leg);
  }
  for (int i = 0; i < 3 + kNumLegs; ++i) {
    if (blocks[i] < 0) continue;
    for (int j = 0; j < 3 + kNumLegs; ++j) {
      if (blocks[j] < 0) continue;
      P_.block<3, 3>(blocks[i], blocks[j]).noalias() +=
          qg * rot_col[static_cast<size_t>(i)] * rot_col[static_cast<size_t>(j)].transpose();
    }
  }
  P_.block<3, 3>(kV, kV).diagonal().array() += qa;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!active_[static_cast<size_t>(leg)]) continue;
    const double n =
        slipping_[static_cast<size_t>(leg)] ? s_.slip_contact_noise_mps_per_sqrthz : s_.contact_noise_mps_per_sqrthz;
    P_.block<3, 3>(d_index(leg), d_index(leg)).diagonal().array() += n * n * dt;
  }
  P_.block<3, 3>(kBg, kBg).diagonal().array() += s_.gyro_bias_rw_radps_per_sqrts * s_.gyro_bias_rw_radps_per_sqrts * dt;
  P_.block<3, 3>(kBa, kBa).diagonal().array() += s_.accel_bias_rw_mps2_per_sqrts * s_.accel_bias_rw_mps2_per_sqrts * dt;
  P_ = 0.5 * (P_ + P_.transpose()).eval();

  // Mean: strapdown integration on SE_2(3); contact points stay put.
  const Eigen::Vector3d acc_w = R_ * a + g;
  p_ += v_ * dt + 0.5 * acc_w * dt * dt;
  v_ += acc_w * dt;
  R_ = R_ * exp_so3(w * dt);
  ++counters_.propagations;
  return true;
}

void BaseEstimator::add_contact(int leg, const Eigen::Vector3d &y_i) {
  const size_t i = static_cast<size_t>(leg);
  const int di = d_index(leg);
  d_[i] = p_ + R_ * y_i;
  // xi_d = xi_p (+ R n): copy the position's rows and columns, add the kinematics noise.
  P_.block<3, kEkfDim>(di, 0) = P_.block<3, kEkfDim>(kP, 0);
  P_.block<kEkfDim, 3>(0, di) = P_.block<kEkfDim, 3>(0, kP);
  P_.block<3, 3>(di, di) =
      P_.block<3, 3>(kP, kP) + Eigen::Matrix3d::Identity() * s_.kinematics_noise_m * s_.kinematics_noise_m;
  active_[i] = true;
  rejected_run_[i] = 0;
  ++counters_.contacts_added;
}

void BaseEstimator::remove_contact(int leg) {
  const size_t i = static_cast<size_t>(leg);
  const int di = d_index(leg);
  P_.block<3, kEkfDim>(di, 0).setZero();
  P_.block<kEkfDim, 3>(0, di).setZero();
  active_[i] = false;
  ++counters_.contacts_removed;
}

void BaseEstimator::apply_correction(const EkfVector &delta) {
  // X <- exp(-delta) X (the error is X_hat = exp(xi) X), biases b <- b - delta_b.
  const Eigen::Vector3d phi = -delta.segment<3>(kR);
  const Eigen::Matrix3d dR = exp_so3(phi), jl = left_jacobian(phi);
  R_ = dR * R_;
  v_ = dR * v_ - jl * delta.segment<3>(kV);
  p_ = dR * p_ - jl * delta.segment<3>(kP);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!active_[static_cast<size_t>(leg)]) continue;
    d_[static_cast<size_t>(leg)] = dR * d_[static_cast<size_t>(leg)] - jl * delta.segment<3>(d_index(leg));
  }
  bg_ -= delta.segment<3>(kBg);
  ba_ -= delta.segment<3>(kBa);
  // Keep R a rotation despite round-off.
  const Eigen::Quaterniond q(R_);
  R_ = q.normalized().toRotationMatrix();
}

void BaseEstimator::correct(const std::array<LegMeasurement, kNumLegs> &legs) {
  if (!initialised_) return;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const size_t i = static_cast<size_t>(leg);
    const LegMeasurement &m = legs[i];
    const bool want = m.valid && m.contact;
    mahal_[i] = 0.0;
    if (!want) {
      if (active_[i]) remove_contact(leg);
      continue;
    }
    const Eigen::Vector3d y = ankle_in_imu(m);
    slipping_[i] = m.slipping;
    if (!active_[i]) {
      add_contact(leg, y);
      continue;
    }
    const int di = d_index(leg);
    const Eigen::Vector3d z = R_ * y - d_[i] + p_;
    const double kin = s_.kinematics_noise_m * (m.slipping ? s_.slip_kinematics_factor : 1.0);
    const Eigen::Matrix<double, kEkfDim, 3> pht = P_.block<kEkfDim, 3>(0, kP) - P_.block<kEkfDim, 3>(0, di);
    const Eigen::Matrix3d S = pht.block<3, 3>(kP, 0) - pht.block<3, 3>(di, 0) + Eigen::Matrix3d::Identity() * kin * kin;
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(S);
    mahal_[i] = z.dot(ldlt.solve(z));
    if (!(mahal_[i] <= s_.chi2_gate)) {
      ++counters_.gated;
      if (++rejected_run_[i] >= s_.reanchor_after) {
        // The foot has moved for good (a slip that ended elsewhere): anchor it anew.
        remove_contact(leg);
        add_contact(leg, y);
        ++counters_.reanchored;
      }
      continue;
    }
    rejected_run_[i] = 0;
    const Eigen::Matrix<double, kEkfDim, 3> K = ldlt.solve(pht.transpose()).transpose();
    const EkfVector delta = K * z;
    P_.noalias() -= K * pht.transpose();
    P_ = 0.5 * (P_ + P_.transpose()).eval();
    apply_correction(delta);
    ++counters_.updates;
  }
}

BaseEstimate BaseEstimator::estimate() const {
  BaseEstimate e;
  const Eigen::Matrix3d r_wb = R_ * s_.r_bi.transpose();
  e.quat_wb = Eigen::Quaterniond(r_wb).normalized();
  e.pos_w = p_ - r_wb * s_.p_bi;
  const Eigen::Vector3d omega_w = R_ * last_gyro_;
  e.linvel_w = v_ - omega_w.cross(r_wb * s_.p_bi);
  e.angvel_b = s_.r_bi * last_gyro_;
  e.gyro_bias = bg_;
  e.accel_bias = ba_;
  return e;
}

double BaseEstimator::yaw_sd_rad() const { return std::sqrt(std::max(0.0, P_(kR + 2, kR + 2))); }
double BaseEstimator::tilt_sd_rad() const { return std::sqrt(std::max({0.0, P_(kR, kR), P_(kR + 1, kR + 1)})); }
double BaseEstimator::position_sd_m() const { return std::sqrt(std::max(0.0, P_.block<3, 3>(kP, kP).trace())); }

}  // namespace sf::host
