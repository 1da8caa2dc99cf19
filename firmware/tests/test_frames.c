/* Frames against the protocol's golden vectors (protocol/vectors/vectors.json): every
 * foot -> host vector is re-packed by the firmware from its physical values and must come
 * out byte for byte; every host -> foot vector must decode to its values. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "foot/frames.h"
#include "sf_protocol_msgtable.h"
#include "sf/frame.h"
#include "test_helpers.h"
#include "vectors.h"

static double val(const vec_frame_t *f, const char *name) {
  for (size_t i = 0; i < f->value_count; ++i) {
    if (strcmp(f->values[i].signal, name) == 0) return f->values[i].value;
  }
  fail_msg("vector of 0x%03X has no signal %s", (unsigned)f->id, name);
  return 0;
}

static double scale_of(uint32_t id, const char *name) {
  const sf_msg_info_t *info = sf_msg_find(id);
  assert_non_null(info);
  for (unsigned i = 0; i < info->signal_count; ++i) {
    if (strcmp(info->signals[i].name, name) == 0) return info->signals[i].scale;
  }
  fail_msg("DBC message 0x%03X has no signal %s", (unsigned)id, name);
  return 1;
}

static int16_t raw_of(const vec_frame_t *f, const char *name) {
  return (int16_t)lround(val(f, name) / scale_of(f->id, name));
}

static bool starts_with(const char *s, const char *prefix) { return strncmp(s, prefix, strlen(prefix)) == 0; }

static void pack_vector(const vec_case_t *c, const vec_frame_t *f, foot_can_frame *out) {
  uint8_t node = (uint8_t)(f->id & 0xFu);
  uint8_t counter = (uint8_t)val(f, "E2eCounter");
  bool ok = false;
  if (starts_with(c->name, "FootState_")) {
    foot_state_msg m = {0};
    const char *sq[4] = {"SoleQuat_W", "SoleQuat_X", "SoleQuat_Y", "SoleQuat_Z"};
    const char *hq[4] = {"ShankQuat_W", "ShankQuat_X", "ShankQuat_Y", "ShankQuat_Z"};
    const char *fo[3] = {"Force_X", "Force_Y", "Force_Z"}, *to[3] = {"Torque_X", "Torque_Y", "Torque_Z"};
    m.sample_time_us = (uint32_t)val(f, "SampleTime_us");
    for (int i = 0; i < 4; ++i) {
      m.sole_q[i] = (float)val(f, sq[i]);
      m.shank_q[i] = (float)val(f, hq[i]);
    }
    for (int i = 0; i < 3; ++i) {
      m.force_n[i] = (float)val(f, fo[i]);
      m.torque_nm[i] = (float)val(f, to[i]);
    }
    m.contact = (uint8_t)val(f, "Contact");
    m.contact_hint = (uint8_t)val(f, "ContactHint");
    m.orientation_valid = val(f, "OrientationValid") != 0;
    m.shank_valid = val(f, "ShankValid") != 0;
    m.wrench_valid = val(f, "WrenchValid") != 0;
    m.accel_accepted = val(f, "AccelAccepted") != 0;
    m.saturated_fxy = val(f, "Saturated_Fxy") != 0;
    m.saturated_fz = val(f, "Saturated_Fz") != 0;
    m.saturated_torque = val(f, "Saturated_Torque") != 0;
    m.fault_imu_sole = val(f, "Fault_ImuSole") != 0;
    m.fault_imu_shank = val(f, "Fault_ImuShank") != 0;
    m.fault_adc = val(f, "Fault_Adc") != 0;
    m.fault_config = val(f, "Fault_Config") != 0;
    m.fault_can = val(f, "Fault_Can") != 0;
    m.adc_samples = (uint8_t)val(f, "AdcSamples");
    ok = foot_frames_pack_state(node, counter, &m, out);
  } else if (starts_with(c->name, "RawImu_")) {
    foot_raw_imu_msg m = {0};
    const char *axes[3] = {"X", "Y", "Z"};
    char name[32];
    m.sample_time_us = (uint32_t)val(f, "SampleTime_us");
    for (int i = 0; i < 3; ++i) {
      snprintf(name, sizeof name, "SoleAccel_%s", axes[i]);
      m.sole_accel[i] = raw_of(f, name);
      snprintf(name, sizeof name, "ShankAccel_%s", axes[i]);
      m.shank_accel[i] = raw_of(f, name);
      snprintf(name, sizeof name, "SoleGyro_%s", axes[i]);
      m.sole_gyro[i] = raw_of(f, name);
      snprintf(name, sizeof name, "ShankGyro_%s", axes[i]);
      m.shank_gyro[i] = raw_of(f, name);
    }
    m.sole_temp_c = (float)val(f, "SoleTemp");
    m.shank_temp_c = (float)val(f, "ShankTemp");
    ok = foot_frames_pack_raw_imu(node, counter, &m, out);
  } else if (starts_with(c->name, "RawAdc_")) {
    foot_raw_adc_msg m = {0};
    const char *b[6] = {"Bridge0", "Bridge1", "Bridge2", "Bridge3", "Bridge4", "Bridge5"};
    m.sample_time_us = (uint32_t)val(f, "SampleTime_us");
    for (int i = 0; i < 6; ++i) m.bridge[i] = (int32_t)val(f, b[i]);
    m.status = (uint16_t)val(f, "AdcStatus");
    ok = foot_frames_pack_raw_adc(node, counter, &m, out);
  } else if (starts_with(c->name, "Heartbeat_")) {
    foot_heartbeat_msg m = {(uint8_t)val(f, "FwVersionMajor"),
                            (uint8_t)val(f, "FwVersionMinor"),
                            (uint8_t)val(f, "FwVersionPatch"),
                            (uint8_t)val(f, "NodeId"),
                            (uint8_t)val(f, "Mode"),
                            (uint32_t)val(f, "Uptime_ms"),
                            (uint16_t)val(f, "TickCyclesMean"),
                            (uint16_t)val(f, "TickCyclesMax"),
                            (uint16_t)val(f, "ImuSoleFaults"),
                            (uint16_t)val(f, "ImuShankFaults"),
                            (uint16_t)val(f, "AdcCrcErrors"),
                            (uint16_t)val(f, "AdcStatusErrors"),
                            (uint16_t)val(f, "CanRxLost"),
                            (uint16_t)val(f, "CanTxDropped"),
                            (uint16_t)val(f, "Reinits"),
                            (uint8_t)val(f, "Reboots"),
                            val(f, "ConfigValid") != 0,
                            val(f, "ImuSoleOk") != 0,
                            val(f, "ImuShankOk") != 0,
                            val(f, "AdcOk") != 0,
                            (uint16_t)val(f, "StateRate_hz"),
                            (uint8_t)val(f, "LastCommand"),
                            (uint8_t)val(f, "LastCommandStatus"),
                            (uint8_t)val(f, "CommandsRefused"),
                            val(f, "ConfigPageB") != 0,
                            (uint32_t)val(f, "BuildId"),
                            (uint8_t)val(f, "ImagePhase")};
    ok = foot_frames_pack_heartbeat(node, counter, &m, out);
  } else if (starts_with(c->name, "ParamReply_")) {
    foot_param_reply_msg m = {(uint8_t)val(f, "Op"), (uint16_t)val(f, "ParamId"), (float)val(f, "Value"),
                              (uint8_t)val(f, "Status")};
    ok = foot_frames_pack_param_reply(node, counter, &m, out);
  } else if (starts_with(c->name, "FwUpdateStatus_")) {
    foot_fw_status_msg m = {(uint8_t)val(f, "State"), (uint32_t)val(f, "NextOffset"), (uint8_t)val(f, "Error")};
    ok = foot_frames_pack_fw_status(node, counter, &m, out);
  } else {
    fail_msg("no packer for %s", c->name);
  }
  assert_true(ok);
}

static const char *const foot_to_host[] = {"FootState_", "RawImu_",     "RawAdc_",
                                           "Heartbeat_", "ParamReply_", "FwUpdateStatus_"};

static void test_foot_to_host_vectors_byte_exact(void **state) {
  (void)state;
  unsigned checked = 0;
  for (size_t ci = 0; ci < VEC_CASE_COUNT; ++ci) {
    const vec_case_t *c = &vec_cases[ci];
    bool ours = false;
    for (size_t k = 0; k < sizeof foot_to_host / sizeof foot_to_host[0]; ++k) {
      ours = ours || starts_with(c->name, foot_to_host[k]);
    }
    if (!ours) continue;
    const vec_frame_t *f = &c->frames[0];
    foot_can_frame out;
    memset(&out, 0, sizeof out);
    pack_vector(c, f, &out);
    if (out.id != f->id || out.len != f->len || memcmp(out.data, f->data, f->len) != 0) {
      fail_msg("%s: firmware frame differs from the golden vector", c->name);
    }
    checked++;
  }
  /* six messages x four nodes, the cases of added signals, the update cases (trial heartbeat,
   * seven refusals, installing) */
  assert_int_equal(checked, 24 + 6 + 1 + 7 + 1);
}

static void check_decoded(const vec_case_t *c, const vec_frame_t *f, uint8_t node) {
  foot_frames_rx rx;
  memset(&rx, 0, sizeof rx);
  foot_can_frame in = {f->id, f->len, {0}};
  memcpy(in.data, f->data, f->len);
  foot_rx_msg m;
  foot_rx_status st = foot_frames_decode(&rx, node, &in, &m);
  if (strcmp(f->expect, "range") == 0) {
    assert_int_equal(st, FOOT_RX_BAD_RANGE);
    return;
  }
  if (st != FOOT_RX_OK) fail_msg("%s: decode status %d for node %u", c->name, st, node);
  if (starts_with(c->name, "TimeSync")) {
    assert_true(m.u.host_time_us == (uint64_t)val(f, "HostTime_us"));
  } else if (starts_with(c->name, "ContactHint")) {
    const char *names[4] = {"Hint_LF", "Hint_RF", "Hint_LH", "Hint_RH"};
    assert_int_equal(m.u.hint, (int)val(f, names[node - 1]));
  } else if (starts_with(c->name, "FootCommand_")) {
    assert_int_equal(m.u.command.command, (int)val(f, "Command"));
    assert_int_equal(m.u.command.mode, (int)val(f, "Mode"));
    assert_int_equal(m.u.command.state_rate_hz, (int)val(f, "StateRate_hz"));
    assert_int_equal(m.u.command.raw_rate_hz, (int)val(f, "RawRate_hz"));
  } else if (starts_with(c->name, "ParamRequest_")) {
    assert_int_equal(m.u.param.op, (int)val(f, "Op"));
    assert_int_equal(m.u.param.param_id, (int)val(f, "ParamId"));
    assert_near(m.u.param.value, (float)val(f, "Value"), 0);
  } else if (starts_with(c->name, "FwUpdateControl_")) {
    assert_int_equal(m.u.fw_control.op, (int)val(f, "Op"));
    assert_true(m.u.fw_control.image_size == (uint32_t)val(f, "ImageSize"));
    assert_true(m.u.fw_control.image_crc32 == (uint32_t)val(f, "ImageCrc32"));
    assert_int_equal(m.u.fw_control.allow_downgrade, val(f, "AllowDowngrade") != 0);
  } else if (starts_with(c->name, "FwUpdateData_")) {
    assert_true(m.u.fw_data.offset == (uint32_t)val(f, "Offset"));
    assert_int_equal(m.u.fw_data.length, (int)val(f, "Length"));
    assert_memory_equal(m.u.fw_data.data, f->data + 8, 48); /* Data0..5 from byte 8 */
  }
}

static void test_host_to_foot_vectors_decode(void **state) {
  (void)state;
  static const char *const broadcast[] = {"TimeSync", "ContactHint", "FootCommand_ALL"};
  static const char *const addressed[] = {"FootCommand_", "ParamRequest_", "FwUpdateControl_", "FwUpdateData_",
                                          "error/range_float_nan"};
  unsigned checked = 0;
  for (size_t ci = 0; ci < VEC_CASE_COUNT; ++ci) {
    const vec_case_t *c = &vec_cases[ci];
    const vec_frame_t *f = &c->frames[0];
    bool all = false, one = false;
    for (size_t k = 0; k < 3; ++k) all = all || starts_with(c->name, broadcast[k]);
    for (size_t k = 0; k < 5 && !all; ++k) one = one || starts_with(c->name, addressed[k]);
    if (all) {
      for (uint8_t node = 1; node <= 4; ++node) check_decoded(c, f, node);
    } else if (one) {
      check_decoded(c, f, (uint8_t)(f->id & 0xFu));
    } else {
      continue;
    }
    checked++;
  }
  assert_int_equal(checked, 3 + 4 * 4 + 1 + 3); /* + install, confirm, begin allowing a downgrade */
}

static void test_frames_of_other_nodes_are_not_mine(void **state) {
  (void)state;
  foot_frames_rx rx;
  memset(&rx, 0, sizeof rx);
  for (size_t ci = 0; ci < VEC_CASE_COUNT; ++ci) {
    const vec_frame_t *f = &vec_cases[ci].frames[0];
    if (!starts_with(vec_cases[ci].name, "ParamRequest_RF")) continue;
    foot_can_frame in = {f->id, f->len, {0}};
    memcpy(in.data, f->data, f->len);
    foot_rx_msg m;
    assert_int_equal(foot_frames_decode(&rx, 1, &in, &m), FOOT_RX_NOT_MINE);
    assert_int_equal(foot_frames_decode(&rx, 2, &in, &m), FOOT_RX_OK);
    assert_int_equal(foot_frames_decode(&rx, 2, &in, &m), FOOT_RX_REPEATED);
    in.data[5] ^= 0x01u;
    assert_int_equal(foot_frames_decode(&rx, 2, &in, &m), FOOT_RX_BAD_CRC);
    in.len = 12;
    assert_int_equal(foot_frames_decode(&rx, 2, &in, &m), FOOT_RX_BAD_LENGTH);
    return;
  }
  fail_msg("no ParamRequest_RF vector");
}

/* Regression (issue 18, RX fuzz target review): a ParamRequest Value outside the DBC's +-3.4e38 (infinite or
 * FLT_MAX) passed the range check (only NaN was refused) and came back in the ParamReply of an
 * unknown parameter, which the host's decoder rejects. */
static void test_param_value_outside_the_dbc_range_is_refused(void **state) {
  (void)state;
  const float values[4] = {INFINITY, -INFINITY, 3.4028235e38f, 3.3e38f};
  const foot_rx_status want[4] = {FOOT_RX_BAD_RANGE, FOOT_RX_BAD_RANGE, FOOT_RX_BAD_RANGE, FOOT_RX_OK};
  for (int k = 0; k < 4; ++k) {
    foot_frames_rx rx;
    memset(&rx, 0, sizeof rx);
    double v[SF_MSG_MAX_SIGNALS] = {0, 0, 1 /* Op set */, 0x7777 /* unknown ID */, (double)values[k]};
    foot_can_frame in = {0x081u, 0, {0}};
    const int len = sf_frame_encode(in.id, v, 0u, in.data, sizeof in.data);
    assert_int_equal(len, 16);
    in.len = (uint8_t)len;
    foot_rx_msg m;
    assert_int_equal(foot_frames_decode(&rx, 1, &in, &m), want[k]);
  }
}

static void test_state_saturates_instead_of_wrapping(void **state) {
  (void)state;
  foot_state_msg m = {0};
  m.force_n[2] = 5000.0f; /* beyond the DBC range of 1300 N */
  m.torque_nm[0] = -99.0f;
  m.sole_q[0] = 1.0f;
  foot_can_frame out;
  assert_true(foot_frames_pack_state(3, 0, &m, &out));
  assert_int_equal(out.id, 0x23);
  assert_int_equal(out.len, 48);
  int16_t fz = (int16_t)(out.data[27] | (out.data[28] << 8));
  int16_t tx = (int16_t)(out.data[29] | (out.data[30] << 8));
  assert_int_equal(fz, 32500);  /* 1300 N / 0.04 */
  assert_int_equal(tx, -20000); /* -20 Nm / 0.001 */
  assert_false(foot_frames_pack_state(5, 0, &m, &out));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_foot_to_host_vectors_byte_exact),
      cmocka_unit_test(test_host_to_foot_vectors_decode),
      cmocka_unit_test(test_frames_of_other_nodes_are_not_mine),
      cmocka_unit_test(test_state_saturates_instead_of_wrapping),
      cmocka_unit_test(test_param_value_outside_the_dbc_range_is_refused),
  };
  return cmocka_run_group_tests_name("firmware_frames", tests, NULL, NULL);
}
