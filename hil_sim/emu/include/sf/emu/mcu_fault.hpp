// The faults an emulated foot can be given, by name: one vocabulary for the bench's scenario
// files and sf_emu_run's --fault option. Each is switched on and, where it has a duration,
// off again; the MCU's own models do the rest (sensor register maps, SPI, the power rail).
#pragma once

#include <optional>
#include <string>

namespace sf::emu {

class FootMcu;

enum class McuFault {
  reset,          // nRST pulse (instant)
  power_loss,     // the foot's supply is cut; restored = power-on from flash
  sole_who_am_i,  // WHO_AM_I reads `value` (an ID, e.g. 0x70) from then on
  shank_who_am_i,
  sole_stuck,  // data registers freeze
  shank_stuck,
  sole_saturated,  // accel and gyro at + full scale
  shank_saturated,
  adc_stuck,      // conversions repeat the last codes
  adc_saturated,  // all bridges at + full scale (the F/T range)
  spi1_ber,       // MISO bit flips on the IMU bus, `value` per bit
  spi2_ber,       // ... on the ADC bus
  adc_crc,        // the ADC's output CRC corrupted, `value` per frame
};

std::optional<McuFault> mcu_fault_from_name(const std::string &name);
const char *mcu_fault_name(McuFault f);
// Every name, comma-separated (for error messages).
std::string mcu_fault_names();
// The fault needs a value (an ID or a probability) and its range; false for the others.
bool mcu_fault_needs_value(McuFault f, double *lo = nullptr, double *hi = nullptr);
// An instant fault has no end (reset).
bool mcu_fault_is_instant(McuFault f);
// Switches the fault on (with its value) or off.
void apply_mcu_fault(FootMcu &mcu, McuFault f, double value, bool on);

}  // namespace sf::emu
