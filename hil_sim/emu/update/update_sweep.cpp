// sf_update_sweep: power cuts at many points of a firmware update of one emulated foot, and a
// check after each that the foot boots a valid image (old or new) and can be updated again.
//
//   sf_update_sweep --old lf.img --new lf_new.img --stuck lf_erased.img --cuts 1000 [--json out.json]
//
// --old: the factory image the foot starts from (tools/flash); --new: a factory image of the
// new release (its application slot is what the host sends); --stuck: the old image with its
// application slot erased (the foot starts in its bootloader, which serves on the bus).
// Phases, each its share of the cuts at evenly spread points: transfer (cut at the Nth flash
// operation of the staging writes), install (journal erase, request, the bootloader's swap),
// first boot (a cut at a virtual time from the new image's start to its confirmation), revert
// (a new image that never confirms and keeps being reset: the cut at the Nth operation of the
// trials and the swap back), bootloader (the update of the stuck foot by its bootloader: the
// Nth operation of its transfer, install, first boot and confirmation). The power comes back
// 20 ms after the cut. Bricked: no heartbeat within 20 s after the flow, neither of a valid
// image nor of the bootloader (which still takes an update). Then the foot must take a full
// update again. Prints a summary line per phase and JSON.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "sf/emu/foot_mcu.hpp"
#include "update_host.hpp"

using sf::emu::FootMcu;
using sf::emu::update::Heartbeat;
using sf::emu::update::Result;
using sf::emu::update::UpdateHost;

namespace {

constexpr uint32_t kSlot = 0x8000, kDescSize = kSlot + 0x40 + 0x10, kDescBuild = kSlot + 0x40 + 0x18;

uint32_t le32(const std::vector<uint8_t> &b, uint32_t at) {
  return b[at] | (b[at + 1] << 8) | (b[at + 2] << 16) | (static_cast<uint32_t>(b[at + 3]) << 24);
}

struct Release {
  std::vector<uint8_t> app;
  uint32_t build_id = 0;
};

Release release_of(const std::string &image_path) {
  std::ifstream in(image_path, std::ios::binary);
  std::vector<uint8_t> img((std::istreambuf_iterator<char>(in)), {});
  if (img.size() != 512 * 1024) throw std::runtime_error(image_path + ": not a 512 KiB flash image");
  const uint32_t size = le32(img, kDescSize);
  if (size == 0 || size > 224 * 1024) throw std::runtime_error(image_path + ": no application descriptor");
  return {std::vector<uint8_t>(img.begin() + kSlot, img.begin() + kSlot + size), le32(img, kDescBuild)};
}

FootMcu::Options options(uint64_t seed) {
  FootMcu::Options o;
  o.seed = seed;
  o.persist_flash = false;
  o.report_unmodelled = false;
  return o;
}

// Marks along a reference run (no cut): flash operation counts and virtual times.
struct Marks {
  uint64_t ops_begin = 0, ops_verified = 0, ops_install = 0, ops_new_up = 0, ops_trials = 0, ops_reverted = 0;
  uint64_t ops_boot_begin = 0, ops_boot_confirmed = 0;  // the update of the stuck foot
  double t_new_up = 0, t_confirmed = 0;
  double update_s = 0;       // virtual time of the uncut update, begin to confirmed
  double boot_update_s = 0;  // ... of the stuck foot, by its bootloader
};

enum class Phase { transfer, install, first_boot, revert, bootloader };
const char *phase_name(Phase p) {
  static const char *names[] = {"transfer", "install", "first_boot", "revert", "bootloader"};
  return names[static_cast<int>(p)];
}

struct Cut {
  Phase phase;
  uint64_t op = 0;  // cut at this flash operation (0: by time)
  double t_s = 0;   // ... or at this virtual time
};

struct Outcome {
  bool cut_happened = false, bricked = false, updatable = false, ran_new = false, in_bootloader = false;
  Result again = Result::ok;
  uint32_t again_error = 0;
  int phase_after = -1;
  const char *stage = "";
};

// The revert flow: the new image never confirms (its sole IMU is dead) and is reset every
// 1.5 s, as a watchdog would; the bootloader swaps the old one back after three trials.
bool run_revert(UpdateHost &host, FootMcu &mcu, const Release &next, Marks *marks) {
  mcu.inject_imu_wrong_id(sf::emu::Imu::sole, 0x70);
  if (host.update(next.app, next.build_id, false) != Result::ok) return false;
  if (marks) marks->ops_trials = mcu.flash_operations();
  for (int i = 0; i < 8; ++i) {
    host.step_ms(1500);
    mcu.inject_reset();
    if (host.wait_heartbeat(6.0, [](const Heartbeat &h) { return h.phase == 5; })) {
      if (marks) marks->ops_reverted = mcu.flash_operations();
      return true;
    }
  }
  return false;
}

constexpr int kInBootloader = static_cast<int>(sf::proto::ImagePhase::kBootloader);

Marks reference(const std::string &old_path, const std::string &stuck_path, const Release &next) {
  Marks m;
  {
    FootMcu mcu(old_path, options(1));
    UpdateHost host(mcu);
    host.step_ms(300);
    m.ops_begin = mcu.flash_operations();
    const double begin_s = host.now_s();
    if (host.update(next.app, next.build_id) != Result::ok) throw std::runtime_error("reference update failed");
    m.t_confirmed = host.now_s();
    m.update_s = m.t_confirmed - begin_s;
    m.ops_new_up = mcu.flash_operations();
    m.ops_install = m.ops_begin + (next.app.size() + 7) / 8 + (next.app.size() + 2047) / 2048;
    m.ops_verified = m.ops_install;
    m.t_new_up = m.t_confirmed - 0.3;
  }
  {
    FootMcu mcu(old_path, options(1));
    UpdateHost host(mcu);
    host.step_ms(300);
    if (!run_revert(host, mcu, next, &m)) throw std::runtime_error("reference revert failed");
  }
  {
    FootMcu mcu(stuck_path, options(1));
    UpdateHost host(mcu);
    host.step_ms(300);
    if (host.heartbeat().phase != kInBootloader)
      throw std::runtime_error(stuck_path + ": the foot is not in its bootloader");
    m.ops_boot_begin = mcu.flash_operations();
    const double begin_s = host.now_s();
    if (host.update(next.app, next.build_id) != Result::ok)
      throw std::runtime_error("reference update from the bootloader failed");
    m.ops_boot_confirmed = mcu.flash_operations();
    m.boot_update_s = host.now_s() - begin_s;
  }
  return m;
}

Outcome run_cut(const std::string &old_path, const std::string &stuck_path, const Release &next, const Cut &cut,
                uint64_t seed) {
  FootMcu mcu(cut.phase == Phase::bootloader ? stuck_path : old_path, options(seed));
  UpdateHost host(mcu);
  Outcome out;
  double off_since = -1;
  host.on_step = [&](UpdateHost &h) {
    if (cut.op == 0 && !out.cut_happened && h.now_s() >= cut.t_s) mcu.set_power(false);
    if (!mcu.powered()) {
      out.cut_happened = true;
      if (off_since < 0) off_since = h.now_s();
      if (h.now_s() - off_since >= 0.020) mcu.set_power(true);
    }
  };
  if (cut.op != 0) mcu.cut_power_at_flash_operation(cut.op);
  host.step_ms(300);
  if (cut.phase == Phase::revert) {
    run_revert(host, mcu, next, nullptr);
    for (int i = 0; i < 6 && host.heartbeat().phase == 2; ++i) {  // still trying the new one
      mcu.inject_reset();
      host.wait_heartbeat(6.0, [](const Heartbeat &) { return true; });
    }
    mcu.clear_imu_wrong_id(sf::emu::Imu::sole);
  } else {
    (void)host.update(next.app, next.build_id);
  }
  if (!host.wait_heartbeat(20.0, [](const Heartbeat &h) { return h.phase >= 0; })) {
    out.bricked = true;
    return out;
  }
  out.ran_new = host.heartbeat().build_id == next.build_id && host.heartbeat().phase != kInBootloader;
  out.in_bootloader = host.heartbeat().phase == kInBootloader;
  out.phase_after = host.heartbeat().phase;
  if (cut.phase == Phase::revert) mcu.inject_reset();  // the sensor fault gone: a clean start
  out.again = host.update(next.app, next.build_id);
  out.again_error = host.last_error();
  out.stage = host.stage();
  out.updatable = out.again == Result::ok;
  return out;
}

std::vector<Cut> plan(const Marks &m, unsigned total) {
  std::vector<Cut> cuts;
  const unsigned per = std::max(1u, total / 5);
  auto spread = [&](Phase p, uint64_t lo, uint64_t hi, unsigned n) {
    for (unsigned i = 0; i < n; ++i) cuts.push_back({p, lo + (hi - lo) * (2 * i + 1) / (2 * n), 0});
  };
  spread(Phase::transfer, m.ops_begin + 1, m.ops_verified, per);
  spread(Phase::install, m.ops_install, m.ops_new_up, per);
  for (unsigned i = 0; i < per; ++i) {
    const double t = m.t_new_up - 2.5 + (m.t_confirmed - m.t_new_up + 2.5) * (i + 0.5) / per;
    cuts.push_back({Phase::first_boot, 0, t});
  }
  spread(Phase::revert, m.ops_trials, m.ops_reverted, total - 4 * per);
  spread(Phase::bootloader, m.ops_boot_begin + 1, m.ops_boot_confirmed, per);
  return cuts;
}

}  // namespace

int main(int argc, char **argv) {
  std::string old_path, new_path, stuck_path, json_path;
  unsigned total = 1000;
  bool verbose = false;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--old")
      old_path = v;
    else if (a == "--new")
      new_path = v;
    else if (a == "--stuck")
      stuck_path = v;
    else if (a == "--cuts")
      total = static_cast<unsigned>(std::stoul(v));
    else if (a == "--json")
      json_path = v;
    else if (a == "--verbose")
      verbose = v == "1";
    else {
      std::fprintf(stderr, "sf_update_sweep: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (old_path.empty() || new_path.empty() || stuck_path.empty() || total < 5) {
    std::fprintf(stderr,
                 "usage: sf_update_sweep --old OLD.img --new NEW.img --stuck ERASED.img [--cuts N>=5] [--json FILE]\n");
    return 2;
  }
  try {
    const Release next = release_of(new_path);
    const Marks marks = reference(old_path, stuck_path, next);
    std::map<Phase, std::map<std::string, unsigned>> table;
    unsigned bricked = 0, cuts_made = 0, not_updatable = 0;
    uint64_t seed = 100;
    const char *only = std::getenv("SF_SWEEP_ONLY");  // debugging: run the cut of this index only
    unsigned index = 0;
    for (const Cut &cut : plan(marks, total)) {
      if (only && std::stoul(only) != index++) continue;
      const Outcome o = run_cut(old_path, stuck_path, next, cut, ++seed);
      if (verbose || (o.cut_happened && (o.bricked || !o.updatable))) {
        std::printf("cut %-10s op %llu t %.3f s: %s, then %s (phase %d), update again: %s (error %u, at %s)\n",
                    phase_name(cut.phase), static_cast<unsigned long long>(cut.op), cut.t_s,
                    o.cut_happened ? "cut" : "no cut",
                    o.bricked         ? "bricked"
                    : o.ran_new       ? "new"
                    : o.in_bootloader ? "bootloader"
                                      : "old",
                    o.phase_after, sf::emu::update::result_name(o.again), o.again_error, o.stage);
      }
      auto &row = table[cut.phase];
      row["cuts"] += o.cut_happened;
      row["bricked"] += o.bricked;
      row["ran_new"] += !o.bricked && o.ran_new;
      row["ran_old"] += !o.bricked && !o.ran_new && !o.in_bootloader;
      row["in_bootloader"] += !o.bricked && o.in_bootloader;
      row["updatable"] += o.updatable;
      cuts_made += o.cut_happened;
      bricked += o.bricked;
      not_updatable += !o.bricked && !o.updatable;
    }
    std::string json = "{\"cuts\": " + std::to_string(cuts_made) + ", \"bricked\": " + std::to_string(bricked) +
                       ", \"not_updatable\": " + std::to_string(not_updatable) +
                       ", \"update_s\": " + std::to_string(marks.update_s) +
                       ", \"boot_update_s\": " + std::to_string(marks.boot_update_s) + ", \"phases\": {";
    bool first = true;
    for (const auto &[phase, row] : table) {
      std::printf(
          "sf_update_sweep: %-10s cuts %4u  ran old %4u  ran new %4u  in bootloader %4u  "
          "updatable again %4u  bricked %u\n",
          phase_name(phase), row.at("cuts"), row.at("ran_old"), row.at("ran_new"), row.at("in_bootloader"),
          row.at("updatable"), row.at("bricked"));
      json += std::string(first ? "" : ", ") + "\"" + phase_name(phase) + "\": {";
      bool f2 = true;
      for (const auto &[k, v] : row)
        json += std::string(f2 ? "" : ", ") + "\"" + k + "\": " + std::to_string(v), f2 = false;
      json += "}";
      first = false;
    }
    json += "}}";
    std::printf("sf_update_sweep: %u cuts, %u bricked, %u not updatable again\n%s\n", cuts_made, bricked, not_updatable,
                json.c_str());
    if (!json_path.empty()) std::ofstream(json_path) << json << "\n";
    return bricked == 0 && not_updatable == 0 ? 0 : 1;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "sf_update_sweep: error: %s\n", e.what());
    return 2;
  }
}
