// Golden vectors, C++ side: the host's view of protocol/vectors/vectors.json, read at run
// time with nlohmann::json and checked through the same generated codecs the host links.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sf/frame.h"

namespace {

std::vector<uint8_t> from_hex(const std::string &hex) {
  std::vector<uint8_t> out;
  for (size_t i = 0; i + 1 < hex.size(); i += 2) {
    out.push_back(static_cast<uint8_t>(std::stoul(hex.substr(i, 2), nullptr, 16)));
  }
  return out;
}

nlohmann::json load_vectors() {
  std::ifstream in(SF_VECTORS_JSON);
  if (!in) {
    throw std::runtime_error("cannot open " SF_VECTORS_JSON);
  }
  return nlohmann::json::parse(in);
}

class VectorCase : public ::testing::TestWithParam<nlohmann::json> {};

TEST_P(VectorCase, DecodesAndReencodesByteForByte) {
  const auto &vc = GetParam();
  sf_frame_rx_t rx;
  std::memset(&rx, 0, sizeof rx);
  for (const auto &fr : vc["frames"]) {
    const auto data = from_hex(fr["data"].get<std::string>());
    const uint32_t id = fr["id"].get<uint32_t>();
    const sf_msg_info_t *msg = nullptr;
    double values[SF_MSG_MAX_SIGNALS];
    const auto status = sf_frame_decode(&rx, id, data.data(), data.size(), &msg, values, nullptr);
    ASSERT_EQ(std::string(sf_frame_status_name(status)), fr["expect"].get<std::string>());
    if (status != SF_FRAME_OK) {
      continue;
    }
    ASSERT_EQ(fr["values"].size(), msg->signal_count);
    for (size_t i = 0; i < msg->signal_count; ++i) {
      const double want = fr["values"].at(msg->signals[i].name).get<double>();
      EXPECT_NEAR(values[i], want, 1e-9 * std::fmax(1.0, std::fabs(want))) << msg->signals[i].name;
    }
    uint8_t out[64];
    const int len = sf_frame_encode(id, values, static_cast<uint8_t>(values[0]), out, sizeof out);
    ASSERT_EQ(len, static_cast<int>(data.size()));
    EXPECT_EQ(std::memcmp(out, data.data(), data.size()), 0);
  }
}

std::vector<nlohmann::json> all_cases() {
  std::vector<nlohmann::json> cases;
  const nlohmann::json doc = load_vectors();
  for (const auto &c : doc.at("cases")) {
    cases.push_back(c);
  }
  return cases;
}

std::string case_name(const ::testing::TestParamInfo<nlohmann::json> &info) {
  std::string name = info.param["name"].get<std::string>();
  for (auto &ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) {
      ch = '_';
    }
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Golden, VectorCase, ::testing::ValuesIn(all_cases()), case_name);

}  // namespace
