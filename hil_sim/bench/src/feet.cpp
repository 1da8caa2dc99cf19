#include "feet.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "sf/protocol.hpp"

namespace sf::bench {
namespace {

namespace proto = sf::proto;

const char *leg_name(int leg) { return proto::kFeetNames[static_cast<size_t>(leg)]; }

std::vector<std::string> bench_images(const std::string &image_dir) {
  std::vector<std::string> images;
  for (int l = 0; l < proto::kNumFeet; ++l) {
    const auto path = std::filesystem::path(image_dir) / (std::string(leg_name(l)) + ".img");
    if (!std::filesystem::exists(path))
      throw std::runtime_error("feet: no image " + path.string() +
                               " (flash it: tools/flash build/firmware/foot.elf --image " + path.string() + " --node " +
                               leg_name(l) + ")");
    images.push_back(path.string());
  }
  return images;
}

sf::emu::FootMcu::Options bench_options() {
  sf::emu::FootMcu::Options options;
  options.persist_flash = false;
  return options;
}

}  // namespace

Feet::Feet(sf::bus::SimBus &bus, const std::vector<std::string> &images, uint64_t seed,
           sf::emu::FootMcu::Options options, unsigned threads)
    : bus_(bus), pool_(threads) {
  if (images.empty() || images.size() > static_cast<size_t>(proto::kNumFeet))
    throw std::invalid_argument("feet: one to four foot images");
  for (size_t i = 0; i < images.size(); ++i) {
    options.seed = seed * 16 + i;
    mcus_.push_back(std::make_unique<sf::emu::FootMcu>(images[i], options));
    const uint32_t node = mcus_.back()->node_id();
    if (!proto::is_foot_node(node))
      throw std::invalid_argument("feet: " + images[i] + " is flashed as node " + std::to_string(node) +
                                  ", not a foot");
    for (size_t j = 0; j < i; ++j) {
      if (mcus_[j]->node_id() == node)
        throw std::invalid_argument(images[i] + " and " + images[j] + " are both node " + std::to_string(node) +
                                    ": flash each foot with its own --node");
    }
    legs_.push_back(proto::foot_leg(node));
    ports_.push_back(bus_.attach(std::string("foot_") + leg_name(legs_.back())));
  }
  sent_.resize(mcus_.size());
}

Feet::Feet(sf::bus::SimBus &bus, const std::string &image_dir, uint64_t seed, unsigned threads)
    : Feet(bus, bench_images(image_dir), seed, bench_options(), threads) {
  for (size_t i = 0; i < mcus_.size(); ++i) {
    if (legs_[i] != static_cast<int>(i))
      throw std::runtime_error("feet: " + std::string(leg_name(static_cast<int>(i))) + ".img is flashed as node " +
                               std::to_string(mcus_[i]->node_id()) + ", expected " +
                               std::to_string(proto::foot_node(static_cast<int>(i))) + " (" +
                               leg_name(static_cast<int>(i)) + ")");
  }
}

Feet::~Feet() = default;

void Feet::serve_gdb(const sf::emu::GdbEndpoint &e) {
  for (size_t i = 0; i < mcus_.size(); ++i) {
    if (e.node == 0 || legs_[i] == proto::foot_leg(static_cast<uint32_t>(e.node))) {
      mcus_[i]->serve_gdb(e.port, std::string("foot ") + leg_name(legs_[i]));
      return;
    }
  }
  throw std::invalid_argument("--gdb: no foot flashed as node " +
                              (proto::is_foot_node(static_cast<uint32_t>(e.node))
                                   ? std::string(leg_name(proto::foot_leg(static_cast<uint32_t>(e.node))))
                                   : std::to_string(e.node)));
}

void Feet::run_foot(size_t i, uint64_t t_ns) {
  sf::emu::FootMcu &mcu = *mcus_[i];
  // Quantum by quantum, as the emulator's lockstep does; nothing else runs on this MCU.
  for (uint64_t now = mcu.now_ns(); now < t_ns;) {
    now = std::min(t_ns, now + sf::emu::FootMcu::kMaxQuantumNs);
    mcu.run_until(now);
  }
  sf::emu::CanFdFrame f;
  while (mcu.pop_tx(f)) sent_[i].push_back(f);
}

void Feet::schedule(const std::vector<FootFault> &faults) {
  for (const FootFault &f : faults) faults_.push_back(Scheduled{f});
}

void Feet::apply_faults(uint64_t now_ns) {
  for (Scheduled &s : faults_) {
    if (s.done) continue;
    const bool start = !s.on && now_ns >= s.fault.start_ns;
    const bool end = (s.on || start) && now_ns >= s.fault.end_ns;
    if (!start && !end) continue;
    for (size_t i = 0; i < mcus_.size(); ++i) {
      if (s.fault.leg >= 0 && s.fault.leg != legs_[i]) continue;
      if (start) sf::emu::apply_mcu_fault(*mcus_[i], s.fault.kind, s.fault.value, true);
      if (end) sf::emu::apply_mcu_fault(*mcus_[i], s.fault.kind, s.fault.value, false);
    }
    if (start) ++faults_applied_;
    s.on = !end && !sf::emu::mcu_fault_is_instant(s.fault.kind);
    s.done = end || sf::emu::mcu_fault_is_instant(s.fault.kind);
  }
}

void Feet::begin(uint64_t t_ns, const TruthOf &truth) {
  if (!faults_.empty()) apply_faults(mcus_[0]->now_ns());
  for (size_t i = 0; i < mcus_.size(); ++i) mcus_[i]->set_truth(truth(legs_[i]));
  pool_.start(static_cast<int>(mcus_.size()), [this, t_ns](int i) { run_foot(static_cast<size_t>(i), t_ns); });
}

void Feet::finish() {
  pool_.wait();
  // The bus arbitrates by ready time, then ID (each foot's IDs are its own): the order of
  // submission across feet does not change what goes on the wire.
  for (size_t i = 0; i < mcus_.size(); ++i) {
    for (const sf::emu::CanFdFrame &f : sent_[i]) {
      health_.on_frame(legs_[i], f);
      bus_.submit(ports_[i], f);  // one frame type from the FDCAN model to the bus
    }
    sent_[i].clear();
  }
}

void Feet::run_until(uint64_t t_ns, const TruthOf &truth) {
  begin(t_ns, truth);
  finish();
}

void Feet::deliver() {
  for (size_t i = 0; i < mcus_.size(); ++i) {
    sf::bus::Frame f;
    while (bus_.receive(ports_[i], f)) mcus_[i]->push_rx(f);
  }
}

}  // namespace sf::bench
