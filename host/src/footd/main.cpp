// footd: the sensorized-feet host controller daemon. See host/README.md.
#include <signal.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "sf/host/footd.h"

namespace {

sf::host::FootdControl g_control;

void on_signal(int sig) {
  if (sig == SIGUSR1) {
    g_control.mode_request.store(1);
  } else if (sig == SIGUSR2) {
    g_control.mode_request.store(2);
  } else {
    g_control.stop.store(true);
  }
}

void usage(std::FILE *out) {
  std::fputs(
      "usage: footd --config FILE [--check]\n"
      "\n"
      "Host controller of the sensorized feet: foot driver, drift correction, hierarchical\n"
      "whole-body controller (standing), on the HIL bench's sockets or on SocketCAN.\n"
      "\n"
      "  --config FILE  YAML configuration (format: host/README.md; examples: host/config/)\n"
      "  --check        validate the configuration and exit\n"
      "  --help         this text\n"
      "\n"
      "Signals: SIGINT/SIGTERM stop cleanly; SIGUSR1 switches to the standard controller,\n"
      "SIGUSR2 to the terrain-aware controller.\n"
      "Exit status: 0 clean stop, 1 runtime failure (link, bench hung), 2 bad usage or config.\n",
      out);
}

}  // namespace

int main(int argc, char **argv) {
  std::string config_path;
  bool check_only = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage(stdout);
      return 0;
    } else if (a == "--check") {
      check_only = true;
    } else if (a == "--config" && i + 1 < argc) {
      config_path = argv[++i];
    } else {
      std::fprintf(stderr, "footd: unknown or incomplete argument '%s'\n\n", a.c_str());
      usage(stderr);
      return 2;
    }
  }
  if (config_path.empty()) {
    std::fputs("footd: --config FILE is required\n\n", stderr);
    usage(stderr);
    return 2;
  }
  sf::host::FootdConfig cfg;
  try {
    cfg = sf::host::load_footd_config(config_path);
    // The robot parameters are part of the configuration: refuse a bad file before anything
    // is opened.
    (void)sf::host::load_robot_params(cfg.robot_params_path, cfg.share_dir);
  } catch (const std::exception &e) {
    std::fprintf(stderr, "footd: invalid configuration: %s\n", e.what());
    return 2;
  }
  if (check_only) {
    std::printf("footd: %s is valid\n", config_path.c_str());
    return 0;
  }
  std::FILE *log_out = stderr;
  if (!cfg.log_file.empty()) {
    log_out = std::fopen(cfg.log_file.c_str(), "a");
    if (log_out == nullptr) {
      std::fprintf(stderr, "footd: cannot open log file %s: %s\n", cfg.log_file.c_str(), std::strerror(errno));
      return 2;
    }
  }
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGUSR1, SIGUSR2}) sigaction(s, &sa, nullptr);

  sf::host::Logger log(log_out);
  int rc = 1;
  try {
    sf::host::Footd daemon(cfg, log);
    rc = daemon.run(g_control);
  } catch (const std::exception &e) {
    log.log("error", "%s", e.what());
    rc = 1;
  }
  if (log_out != stderr) std::fclose(log_out);
  return rc;
}
