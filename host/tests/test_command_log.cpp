// footd's command log (host_commands.csv): header, one row per record with the WBC's numbers
// in fixed point, nan where nothing was commanded, the file named when it cannot be written,
// and the configuration key's default on the bench.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "sf/host/command_log.h"
#include "sf/host/footd_config.h"
#include "sf/host/wbc_tasks.h"

namespace sf::host {
namespace {

class NullLink : public CanLink {
 public:
  bool send(const CanFrame &) override { return true; }
  RecvStatus receive(CanFrame &, int) override { return RecvStatus::kTimeout; }
  const LinkStats &stats() const override { return stats_; }
  std::string describe() const override { return "null"; }

 private:
  LinkStats stats_;
};

std::vector<std::vector<std::string>> read_csv(const std::string &path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    std::string f;
    while (std::getline(s, f, ',')) fields.push_back(f);
    rows.push_back(fields);
  }
  return rows;
}

std::string temp_path(const char *name) { return (testing::TempDir() + "/" + std::to_string(getpid()) + "_" + name); }

TEST(CommandLog, RowsCarryTheCommandInFixedPointAndNanWhenNothingWasCommanded) {
  RobotModel model(load_robot_params(default_robot_params_path(), default_share_dir()));
  VectorV v = VectorV::Zero();
  model.update(model.standing_configuration(0.6, -1.2), v);
  NullLink link;
  FootDriver feet(link, FootDriverSettings{});
  ContactInput contacts;
  WbcOutput out;
  out.gamma = 0.25;
  out.plane_status = PlaneFitStatus::kFitted;
  out.plane_normal_w = Eigen::Vector3d(0.1, -0.2, 0.97);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    out.x.segment<3>(lambda_index(leg)) = Eigen::Vector3d(-12.3456, 0.0004, 130.0 + leg);
    contacts.sensed_normal_valid[static_cast<size_t>(leg)] = leg != 3;
    // The sole turned 30 deg about x; the WBC's (low-passed) normal lags it.
    contacts.sensed_q_wf[static_cast<size_t>(leg)] =
        Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 6.0, Eigen::Vector3d::UnitX()));
    contacts.sensed_normal_w[static_cast<size_t>(leg)] = Eigen::Vector3d(0.0, -0.2, 0.98);
  }
  // A real solve for the HQP's columns: standing, the reference where the robot is.
  WholeBodyController wbc(model, WbcSettings{});
  WbcReference ref;
  ref.com_pos_w = model.com_w() + Eigen::Vector3d(0.0, 0.0, 0.01);
  ref.base_quat_wb = Eigen::Quaterniond(model.r_wb());
  WbcOutput solved;
  ASSERT_TRUE(wbc.solve(ContactInput{}, ref, solved));
  std::array<double, kNumJoints> torque_nm{};
  torque_nm[4] = -33.333;
  const std::string path = temp_path("commands.csv");
  {
    CommandLog log(path);
    log.record(0.0025, 1, false, true, ControllerMode::kStandard, contacts, ref, out, wbc.hqp(), torque_nm, model,
               feet);
    log.record(2.5, 1000, true, true, ControllerMode::kTerrainAware, contacts, ref, out, wbc.hqp(), torque_nm, model,
               feet);
  }
  const auto rows = read_csv(path);
  ASSERT_EQ(rows.size(), 3u);
  const auto &h = rows[0];
  ASSERT_EQ(h.size(), 13u + 4u * 17u + 12u + 3u * 4u + 2u + 4u * 4u);
  for (const auto &r : rows) EXPECT_EQ(r.size(), h.size());
  auto col = [&](const std::string &name) {
    for (size_t k = 0; k < h.size(); ++k) {
      if (h[k] == name) return k;
    }
    ADD_FAILURE() << "no column " << name;
    return size_t{0};
  };
  // Settle: no WBC, so no normals used, no commanded force, no plane.
  EXPECT_EQ(rows[1][col("phase")], "settle");
  EXPECT_EQ(rows[1][col("mode")], "standard");
  EXPECT_EQ(rows[1][col("LF_cmd_fz_n")], "nan");
  EXPECT_EQ(rows[1][col("plane_status")], "none");
  EXPECT_EQ(rows[1][col("t_s")], "0.0025");
  EXPECT_EQ(rows[1][col("hqp1_phase")], "none");
  EXPECT_EQ(rows[1][col("com_ref_z_m")], "nan");
  // WBC tick: forces at 3 decimals (correctly rounded, sign kept), unit vectors at 5.
  const auto &r = rows[2];
  EXPECT_EQ(r[col("tick")], "1000");
  EXPECT_EQ(r[col("phase")], "wbc");
  EXPECT_EQ(r[col("mode")], "terrain_aware");
  EXPECT_EQ(r[col("gamma")], "0.250");
  EXPECT_EQ(r[col("plane_status")], "fitted");
  EXPECT_EQ(r[col("plane_ny")], "-0.20000");
  EXPECT_EQ(r[col("LF_cmd_fx_n")], "-12.346");
  EXPECT_EQ(r[col("LF_cmd_fy_n")], "0.000");
  EXPECT_EQ(r[col("RH_cmd_fz_n")], "133.000");
  EXPECT_EQ(r[col("LF_sensed_nz")], "0.86603");  // the sole's own normal, not the WBC's
  EXPECT_EQ(r[col("LF_sensed_ny")], "-0.50000");
  EXPECT_EQ(r[col("RH_sensed_valid")], "0");
  EXPECT_EQ(r[col("RH_sensed_nx")], "nan");
  EXPECT_EQ(r[col("LF_meas_fz_n")], "nan");  // the (null-link) foot never sent a wrench
  const double ankle_z = std::stod(r[col("LF_pz_m")]);
  EXPECT_NEAR(ankle_z, model.leg(0).ankle_pos_w.z(), 1e-5);
  // The WBC's view: reference 1 cm above the CoM, the level reports, the torques sent.
  EXPECT_NEAR(std::stod(r[col("com_ref_z_m")]) - std::stod(r[col("com_z_m")]), 0.01, 1e-5);
  EXPECT_EQ(r[col("att_err_y_rad")], "0.00000");
  EXPECT_EQ(r[col("hqp0_phase")], "exact");
  EXPECT_EQ(r[col("hqp1_rank")], "6");               // CoM and base angular rows, four contacts
  EXPECT_EQ(r[col("contact_motion_relaxed")], "0");  // strict priority 0 met exactly
  EXPECT_EQ(r[col("contact_motion_residual_sq")], "nan");
  EXPECT_EQ(r[col("LF_load_bound_n")], "nan");  // standing: no bound (inf)
  EXPECT_EQ(r[col("RF_HFE_tau_nm")], "-33.33");
  EXPECT_EQ(r[col("RF_HAA_tau_nm")], "0.00");
  std::remove(path.c_str());
}

TEST(CommandLog, AnUnwritableFileIsNamed) {
  try {
    CommandLog log("/nonexistent/dir/host_commands.csv");
    FAIL() << "no error";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/host_commands.csv"), std::string::npos);
  }
}

TEST(CommandLog, OnTheBenchTheLogGoesIntoTheRunFolderUnlessTurnedOff) {
  const std::string dir = temp_path("cfg");
  auto write = [&](const std::string &text) {
    const std::string path = dir + ".yaml";
    std::ofstream(path) << text;
    return load_footd_config(path);
  };
  EXPECT_EQ(write("links: {bench_dir: /run/x}\n").command_log_file, "/run/x/host_commands.csv");
  EXPECT_EQ(write("links: {bench_dir: /run/x}\nlog: {command_file: \"\"}\n").command_log_file, "");
  EXPECT_EQ(write("links: {bench_dir: /run/x}\nlog: {command_file: /tmp/c.csv}\n").command_log_file, "/tmp/c.csv");
  EXPECT_EQ(write("links: {foot_bus: {type: socketcan, interface: can0}, robot_bus: {type: socketcan, "
                  "interface: can1}}\n")
                .command_log_file,
            "");
  std::remove((dir + ".yaml").c_str());
}

}  // namespace
}  // namespace sf::host
