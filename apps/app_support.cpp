#include "app_support.hpp"
#include "git_commit.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <thread>
#include <fmt/core.h>

#include "config_file.hpp"

namespace saltation::app {
namespace {
std::string g_command_line;
std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int signal) {
  g_stop.store(true);
  std::signal(signal, SIG_DFL);  // a second Ctrl-C ends the program at once
}

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

void set_command_line(int argc, char** argv) {
  g_command_line.clear();
  for (int i = 0; i < argc; ++i) {
    if (i) g_command_line += ' ';
    g_command_line += argv[i];  // appended, not "a" + b: GCC 12 -Wrestrict false positive
  }
}

const char* git_commit() { return SALTATION_GIT_COMMIT; }

int worker_threads(int requested) {
  return requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

sim::Provenance make_provenance(const sim::SimulationConfig& config) {
  return sim::Provenance{.config_toml = to_toml(config, false),
                         .version = SALTATION_VERSION,
                         .git_commit = git_commit(),
                         .compiler = SALTATION_COMPILER,
                         .build_type = SALTATION_BUILD_TYPE,
                         .compile_flags = SALTATION_COMPILE_FLAGS,
                         .command_line = g_command_line,
                         .seed = config.run.seed,
                         .hostname = sim::host_name(),
                         .started = std::chrono::steady_clock::now(),
                         .start_time = sim::utc_now(),
                         .end_time = ""};
}

const std::atomic<bool>& install_stop_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  return g_stop;
}

ProgressPrinter::ProgressPrinter(std::string label, double log_interval_seconds)
    : label_(std::move(label)), terminal_(isatty(STDERR_FILENO) != 0), log_interval_(log_interval_seconds) {}

void ProgressPrinter::update(double fraction_done, const std::string& text) {
  if (terminal_) {
    std::fprintf(stderr, "\r\033[K%s %5.1f%%  %s", label_.c_str(), 100.0 * fraction_done, text.c_str());
    std::fflush(stderr);
    return;
  }
  const double now = wall_seconds();
  if (now - last_log_ < log_interval_) return;
  last_log_ = now;
  std::fprintf(stderr, "[%s] %s %5.1f%%  %s\n", sim::utc_now().c_str(), label_.c_str(),
               100.0 * fraction_done, text.c_str());
}

void ProgressPrinter::finish(const std::string& text) {
  if (terminal_) std::fprintf(stderr, "\r\033[K");
  std::fprintf(stderr, "%s: %s\n", label_.c_str(), text.c_str());
}

void run_plot_script(const std::string& script, const std::filesystem::path& folder) {
  const std::string path = std::string(SALTATION_SOURCE_DIR) + "/scripts/" + script;
  // Debian's interpreter: it has matplotlib and h5py from Debian's packages.
  // What the script says goes to stderr: stdout is the command's own (reproduce --json).
  const std::string cmd = fmt::format("/usr/bin/python3 '{}' '{}' 1>&2", path, folder.string());
  if (std::system(cmd.c_str()) != 0)
    throw std::runtime_error(fmt::format("plotting failed: {} (are python3-matplotlib and python3-h5py "
                                         "installed? bash ci/install-deps.sh)", cmd));
}

}  // namespace saltation::app
