// What footd commanded, one CSV row per control tick: the contact set, the normals the WBC
// used, the commanded and the measured contact forces, the plane fit. The run's renderer
// (hil_sim/render) and MCAP exporter (tools/export_mcap) draw Fig. 6 from it; the columns
// are documented in host/README.md ("Command log").
//
// Cost in the 400 Hz loop: numbers are formatted as fixed-point integers into a fixed buffer
// that is written out in 64 KiB blocks (no heap, no stdio, one write() per ~100 ticks).
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <string>

#include "sf/host/csv_writer.h"
#include "sf/host/foot_driver.h"
#include "sf/host/robot_model.h"
#include "sf/host/wbc.h"

namespace sf::host {

class CommandLog {
 public:
  // Creates (truncates) the file and writes the header; throws std::runtime_error naming the
  // file when it cannot be written.
  explicit CommandLog(const std::string &path);
  CommandLog(const CommandLog &) = delete;
  CommandLog &operator=(const CommandLog &) = delete;

  // One row. wbc_active: the WBC ran this tick (false while the joints are held at start);
  // commanded forces are NaN when it did not run or its solve failed. torque_nm: what was sent
  // to the drives (after the command guard).
  void record(double t_s, uint32_t tick, bool wbc_active, bool solve_ok, ControllerMode mode,
              const ContactInput &contacts, const WbcReference &ref, const WbcOutput &out, const HierarchicalQp &hqp,
              const std::array<double, kNumJoints> &torque_nm, const RobotModel &model, const FootDriver &feet);
  void flush() { csv_.flush(); }
  const std::string &path() const { return csv_.path(); }

 private:
  CsvBlockWriter csv_;
};

}  // namespace sf::host
