#include <cstdint>

#include "sf/emu/foot_mcu.hpp"
#include "sf/emu/mcu_fault.hpp"

namespace sf::emu {

void apply_mcu_fault(FootMcu &mcu, McuFault f, double value, bool on) {
  switch (f) {
    case McuFault::reset:
      if (on) mcu.inject_reset();
      return;
    case McuFault::power_loss: mcu.set_power(!on); return;
    case McuFault::sole_who_am_i:
    case McuFault::shank_who_am_i: {
      const Imu imu = f == McuFault::sole_who_am_i ? Imu::sole : Imu::shank;
      if (on) {
        mcu.inject_imu_wrong_id(imu, static_cast<uint8_t>(value));
      } else {
        mcu.clear_imu_wrong_id(imu);
      }
      return;
    }
    case McuFault::sole_stuck: mcu.inject_imu_stuck(Imu::sole, on); return;
    case McuFault::shank_stuck: mcu.inject_imu_stuck(Imu::shank, on); return;
    case McuFault::sole_saturated: mcu.inject_imu_saturation(Imu::sole, on); return;
    case McuFault::shank_saturated: mcu.inject_imu_saturation(Imu::shank, on); return;
    case McuFault::adc_stuck: mcu.inject_adc_stuck(on); return;
    case McuFault::adc_saturated: mcu.inject_adc_saturation(on); return;
    case McuFault::spi1_ber: mcu.inject_spi_bit_errors(SpiBus::spi1_imus, on ? value : 0.0); return;
    case McuFault::spi2_ber: mcu.inject_spi_bit_errors(SpiBus::spi2_adc, on ? value : 0.0); return;
    case McuFault::adc_crc: mcu.inject_adc_crc_errors(on ? value : 0.0); return;
  }
}

}  // namespace sf::emu
