#include <gtest/gtest.h>

#include <filesystem>

#include "scenario.hpp"

namespace sf::bench {
namespace {

std::string error_of(const std::string &yaml) {
  try {
    parse_scenario(yaml, "t.yaml");
  } catch (const ScenarioError &e) {
    return e.what();
  }
  return "";
}

const char *kGood = R"(
name: v
seed: 3
duration_s: 2
terrain: {type: v_planks, direction: roll, slopes_deg: [30, 19], friction: 0.7}
start: {posture: {bend_rad: 0.6, haa_left_rad: 0.2, haa_right_rad: 0.4}}
controller: {mode: host, kp_nm_per_rad: 200, host_timeout_s: 3}
robot_bus: {base_noise: {position_m: 0.001}}
faults:
  - {bus: foot, kind: drop, id: 0x021, probability: 0.5, start_s: 1, end_s: 2}
)";

TEST(Scenario, ParsesEveryKey) {
  const Scenario s = parse_scenario(kGood, "t.yaml");
  EXPECT_EQ(s.name, "v");
  EXPECT_EQ(s.seed, 3u);
  EXPECT_EQ(s.terrain.type, sf::world::TerrainType::v_planks);
  EXPECT_EQ(s.terrain.direction, sf::world::SlopeDirection::roll);
  EXPECT_DOUBLE_EQ(s.terrain.slope_b_deg, 19.0);
  EXPECT_DOUBLE_EQ(s.terrain.friction, 0.7);
  EXPECT_EQ(s.mode, ControllerMode::host);
  EXPECT_DOUBLE_EQ(s.gains.kp_nm_per_rad, 200.0);
  EXPECT_DOUBLE_EQ(s.base_noise.position_m, 0.001);
  ASSERT_EQ(s.faults.size(), 1u);
  EXPECT_EQ(s.faults[0].fault.id, 0x021u);
  EXPECT_EQ(s.faults[0].fault.start_ns, 1'000'000'000u);
  EXPECT_DOUBLE_EQ(s.start.joints_rad[0], 0.2);   // LF HAA abducted
  EXPECT_DOUBLE_EQ(s.start.joints_rad[3], -0.4);  // RF HAA mirrored
}

// A key given twice is an error naming the key and both lines (yaml-cpp kept the first).
TEST(Scenario, DuplicateKeysAreRefused) {
  EXPECT_EQ(error_of("name: a\nduration_s: 1\nterrain: {type: flat}\nduration_s: 2\n"),
            "scenario t.yaml: key 'duration_s': given twice, on lines 2 and 4");
  EXPECT_EQ(error_of("name: a\nduration_s: 1\nterrain:\n  type: flat\n  friction: 0.5\n"
                     "  friction: 0.9\n"),
            "scenario t.yaml: key 'terrain.friction': given twice, on lines 5 and 6");
}

// Regression (fuzzing, issue 18): a null or non-scalar key, or a map as the name, escaped
// as a bare yaml-cpp conversion error instead of a ScenarioError naming the file and key.
TEST(Scenario, OddYamlShapesAreScenarioErrors) {
  EXPECT_EQ(error_of("name: a\nduration_s: 1\nterrain: {type: flat, &x : 3}\n"),
            "scenario t.yaml: key 'terrain': keys must be plain names (found a key that is a "
            "list, map or null)");
  EXPECT_EQ(error_of("name: {a: 1}\nduration_s: 1\nterrain: {type: flat}\n"),
            "scenario t.yaml: key 'name': expected a string");
  EXPECT_EQ(error_of("? [a, b]\n: 1\n"),
            "scenario t.yaml: key '': keys must be plain names (found a key that is a list, map "
            "or null)");
}

TEST(Scenario, ErrorsNameTheKeyAndTheProblem) {
  EXPECT_EQ(error_of("name: a\nduration_s: 1\nterrain: {type: lava}\n"),
            "scenario t.yaml: key 'terrain.type': 'lava' is not one of: blocks, flat, "
            "sewer_tube, stones, v_planks, variable_pitch");
  EXPECT_NE(error_of("name: a\nduration_s: -1\nterrain: {type: flat}\n").find("key 'duration_s': value -1 is outside"),
            std::string::npos);
  EXPECT_NE(
      error_of("name: a\nduration_s: 1\nterrain: {type: flat, slope: 3}\n").find("key 'terrain.slope': unknown key"),
      std::string::npos);
  EXPECT_NE(error_of("name: a\nduration_s: 1\nterrain: {type: flat, slopes_deg: [1, 2]}\n")
                .find("key 'terrain.slopes_deg': only applies to terrain v_planks"),
            std::string::npos);
  EXPECT_NE(error_of("name: a\nduration_s: 1\nterrain: {type: v_planks, slopes_deg: [30]}\n")
                .find("key 'terrain.slopes_deg': expected a list of 2 numbers"),
            std::string::npos);
  EXPECT_NE(error_of("name: a\nterrain: {type: flat}\n").find("key 'duration_s': missing"), std::string::npos);
  EXPECT_NE(
      error_of("name: a\nduration_s: x\nterrain: {type: flat}\n").find("key 'duration_s': expected a number, got 'x'"),
      std::string::npos);
  EXPECT_NE(error_of("name: a\nduration_s: 1\nterrain: {type: flat}\n"
                     "faults: [{bus: can2, kind: drop}]\n")
                .find("key 'faults[0].bus'"),
            std::string::npos);
  EXPECT_NE(error_of("name: a\nduration_s: 1\nterrain: {type: flat\n").find("not valid YAML"), std::string::npos);
}

TEST(Scenario, FaultsNameABusOrAFoot) {
  const Scenario s = parse_scenario(R"(
name: f
duration_s: 5
terrain: {type: flat}
faults:
  - {bus: foot, kind: corrupt, id: 0x03F, count: 1, start_s: 3}
  - {bus: foot, kind: drop, id: 0x001, id_mask: 0x00F, start_s: 3, end_s: 3.05}
  - {bus: foot, kind: delay, delay_s: 0.01, start_s: 1, end_s: 2}
  - {bus: foot, kind: bus_off, start_s: 3, end_s: 3.1}
  - {foot: LF, kind: reset, start_s: 3}
  - {foot: all, kind: adc_crc, value: 0.01, start_s: 2}
  - {foot: RH, kind: sole_who_am_i, value: 0x70}
  - {foot: LH, kind: power_loss, start_s: 3, end_s: 3.2}
)",
                                    "t.yaml");
  ASSERT_EQ(s.faults.size(), 4u);
  EXPECT_EQ(s.faults[0].fault.kind, sf::bus::FaultKind::corrupt);
  EXPECT_EQ(s.faults[0].fault.max_frames, 1u);
  EXPECT_EQ(s.faults[0].fault.end_ns, UINT64_MAX);
  EXPECT_EQ(s.faults[1].fault.id_mask, 0x00Fu);
  EXPECT_EQ(s.faults[1].fault.end_ns, 3'050'000'000u);
  EXPECT_EQ(s.faults[2].fault.delay_ns, 10'000'000u);
  EXPECT_EQ(s.faults[3].fault.kind, sf::bus::FaultKind::bus_off);
  ASSERT_EQ(s.foot_faults.size(), 4u);
  EXPECT_EQ(s.foot_faults[0].leg, 0);
  EXPECT_EQ(s.foot_faults[0].kind, sf::emu::McuFault::reset);
  EXPECT_EQ(s.foot_faults[1].leg, -1);
  EXPECT_DOUBLE_EQ(s.foot_faults[1].value, 0.01);
  EXPECT_DOUBLE_EQ(s.foot_faults[2].value, 0x70);
  EXPECT_EQ(s.foot_faults[2].start_ns, 0u);
  EXPECT_EQ(s.foot_faults[3].kind, sf::emu::McuFault::power_loss);
  EXPECT_EQ(s.foot_faults[3].end_ns, 3'200'000'000u);
}

TEST(Scenario, BadFaultsNameTheKey) {
  const std::string head = "name: a\nduration_s: 1\nterrain: {type: flat}\nfaults:\n";
  EXPECT_NE(error_of(head + "  - {kind: drop}\n").find("key 'faults[0]': needs exactly one of 'bus' and 'foot'"),
            std::string::npos);
  EXPECT_NE(error_of(head + "  - {bus: foot, foot: LF, kind: drop}\n").find("needs exactly one"), std::string::npos);
  EXPECT_NE(error_of(head + "  - {foot: LF, kind: melt}\n").find("key 'faults[0].kind': unknown foot fault 'melt'"),
            std::string::npos);
  EXPECT_NE(error_of(head + "  - {foot: LF, kind: adc_crc}\n").find("key 'faults[0].value': missing"),
            std::string::npos);
  EXPECT_NE(
      error_of(head + "  - {foot: LF, kind: adc_crc, value: 2}\n").find("key 'faults[0].value': value 2 is outside"),
      std::string::npos);
  EXPECT_NE(error_of(head + "  - {foot: LF, kind: reset, end_s: 2}\n").find("is instant: no end_s"), std::string::npos);
  EXPECT_NE(error_of(head + "  - {foot: LF, kind: sole_stuck, value: 1}\n").find("takes no value"), std::string::npos);
  EXPECT_NE(error_of(head + "  - {bus: foot, kind: delay}\n").find("key 'faults[0].delay_s': missing"),
            std::string::npos);
  EXPECT_NE(error_of(head + "  - {bus: foot, kind: bus_off, id: 3}\n").find("bus_off takes the whole bus"),
            std::string::npos);
  EXPECT_NE(error_of(head + "  - {foot: XX, kind: reset}\n").find("key 'faults[0].foot'"), std::string::npos);
  EXPECT_NE(error_of(head + "  - {bus: foot, kind: drop, start_s: 2, end_s: 1}\n").find("must be after start_s"),
            std::string::npos);
}

TEST(Scenario, BlocksSideIsLeftOrFront) {
  const char *front = "name: b\nduration_s: 1\nterrain: {type: blocks, side: front}\n";
  EXPECT_EQ(parse_scenario(front, "t.yaml").terrain.block_side, sf::world::BlockSide::front);
  EXPECT_EQ(parse_scenario("name: b\nduration_s: 1\nterrain: {type: blocks}\n", "t.yaml").terrain.block_side,
            sf::world::BlockSide::left);
  EXPECT_EQ(error_of("name: b\nduration_s: 1\nterrain: {type: blocks, side: back}\n"),
            "scenario t.yaml: key 'terrain.side': 'back' is not one of: front, left");
  EXPECT_NE(error_of("name: b\nduration_s: 1\nterrain: {type: flat, side: left}\n")
                .find("key 'terrain.side': only applies to terrain blocks"),
            std::string::npos);
}

TEST(Scenario, EveryShippedScenarioIsValid) {
  int count = 0;
  for (const auto &entry : std::filesystem::directory_iterator("hil_sim/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(load_scenario(entry.path().string())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 6);
}

}  // namespace
}  // namespace sf::bench
