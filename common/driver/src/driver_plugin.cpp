#include "teleop/driver/driver_plugin.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <sstream>

namespace teleop::driver {
std::int64_t monotonicNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

namespace {

std::string resolve(const std::string& name_or_path, const std::vector<std::string>& search_dirs) {
  if (name_or_path.find('/') != std::string::npos) {
    if (!std::filesystem::exists(name_or_path))
      throw DriverError("driver plugin " + name_or_path + ": no such file");
    return name_or_path;
  }
  std::string looked;
  for (const std::string& dir : search_dirs) {
    const std::filesystem::path candidate = std::filesystem::path(dir) / ("lib" + name_or_path + ".so");
    if (std::filesystem::exists(candidate)) return candidate.string();
    looked += (looked.empty() ? "" : ", ") + dir;
  }
  throw DriverError("driver plugin '" + name_or_path + "': no lib" + name_or_path + ".so in " +
                    (looked.empty() ? std::string("any folder") : looked) +
                    " (set TELEOP_DRIVER_PATH, or give the plugin's path)");
}

}  // namespace

const char* toString(DriverStatus status) {
  switch (status) {
    case DriverStatus::kOk:
      return "ok";
    case DriverStatus::kFailed:
      return "call failed";
    case DriverStatus::kArmFault:
      return "arm fault";
    case DriverStatus::kWrongCount:
      return "wrong joint count";
    case DriverStatus::kNonFinite:
      return "non-finite measurement";
    case DriverStatus::kStale:
      return "stale measurement";
    case DriverStatus::kOverrun:
      return "call overran";
    case DriverStatus::kNotActive:
      return "not active";
  }
  return "unknown";
}

std::shared_ptr<const DriverPlugin> DriverPlugin::load(const std::string& name_or_path,
                                                       const std::vector<std::string>& search_dirs) {
  const std::string path = resolve(name_or_path, search_dirs);
  // RTLD_LOCAL: two plugins' symbols never meet; RTLD_NOW: a missing symbol fails here, not mid-run.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw DriverError("driver plugin " + path + ": cannot load: " + (why ? why : "unknown error"));
  }
  auto fail = [&](const std::string& what) {
    dlclose(handle);
    throw DriverError("driver plugin " + path + ": " + what);
  };
  dlerror();
  void* symbol = dlsym(handle, "teleop_driver_entry");
  if (symbol == nullptr) fail("no teleop_driver_entry symbol (is it a teleop driver plugin?)");
  teleop_driver_entry_fn entry = nullptr;
  static_assert(sizeof(entry) == sizeof(symbol));
  std::memcpy(&entry, &symbol, sizeof(entry));
  const teleop_driver_api* api = entry(TELEOP_DRIVER_ABI_VERSION);
  if (api == nullptr)
    fail("teleop_driver_entry returned no table for ABI version " +
         std::to_string(TELEOP_DRIVER_ABI_VERSION));
  if (api->abi_version != TELEOP_DRIVER_ABI_VERSION)
    fail("built for driver ABI version " + std::to_string(api->abi_version) + ", this station speaks " +
         std::to_string(TELEOP_DRIVER_ABI_VERSION) + " (rebuild it against this teleop)");
  const char* missing = api->create == nullptr       ? "create"
                        : api->configure == nullptr  ? "configure"
                        : api->activate == nullptr   ? "activate"
                        : api->read == nullptr       ? "read"
                        : api->write == nullptr      ? "write"
                        : api->deactivate == nullptr ? "deactivate"
                        : api->on_error == nullptr   ? "on_error"
                        : api->destroy == nullptr    ? "destroy"
                                                     : nullptr;
  if (missing != nullptr) fail(std::string("its table has no ") + missing + " function");
  if ((api->command_modes & TELEOP_DRIVER_MODE_POSITION) == 0u)
    fail("it does not support position commands (the only mode of ABI version 1)");
  return std::shared_ptr<const DriverPlugin>(new DriverPlugin(handle, api, path));
}

DriverPlugin::~DriverPlugin() { dlclose(handle_); }

std::string DriverPlugin::describe() const {
  return std::string(api_->name != nullptr ? api_->name : "?") + " (" + path_ + ")";
}

DriverInstance::DriverInstance(std::shared_ptr<const DriverPlugin> plugin, const DriverSetup& setup)
    : plugin_(std::move(plugin)),
      setup_(setup),
      joint_count_(static_cast<std::uint32_t>(setup.joint_names.size())) {
  const std::string who = "driver " + plugin_->describe();
  if (joint_count_ == 0 || joint_count_ > TELEOP_DRIVER_MAX_JOINTS)
    throw DriverError(who + ": " + std::to_string(joint_count_) + " joints (1 to " +
                      std::to_string(TELEOP_DRIVER_MAX_JOINTS) + " are possible)");
  for (const auto* v :
       {&setup_.initial_position, &setup_.position_min, &setup_.position_max, &setup_.velocity_max})
    if (v->size() != joint_count_) throw DriverError(who + ": the arm's limits do not match its joints");
  for (const std::string& name : setup_.joint_names) names_.push_back(name.c_str());
  for (const auto& [key, value] : setup_.params) {
    keys_.push_back(key.c_str());
    values_.push_back(value.c_str());
  }
  teleop_driver_config config{};
  config.joint_count = joint_count_;
  config.joint_names = names_.data();
  config.initial_position = setup_.initial_position.data();
  config.position_min = setup_.position_min.data();
  config.position_max = setup_.position_max.data();
  config.velocity_max = setup_.velocity_max.data();
  config.cycle_s = setup_.cycle_s;
  config.param_count = static_cast<std::uint32_t>(keys_.size());
  config.param_keys = keys_.data();
  config.param_values = values_.data();
  const teleop_driver_api& api = plugin_->api();
  error_[0] = '\0';
  self_ = api.create(&config, error_);
  if (self_ == nullptr)
    throw DriverError(who + ": create failed: " + (error_[0] ? error_ : "no reason given"));
  error_[0] = '\0';
  if (api.configure(self_, error_) != TELEOP_DRIVER_OK) {
    const std::string why = error_[0] ? error_ : "no reason given";
    api.destroy(self_);
    throw DriverError(who + ": configure failed: " + why);
  }
  command_.mode = TELEOP_DRIVER_MODE_POSITION;
  command_.joint_count = joint_count_;
}

DriverInstance::~DriverInstance() {
  if (self_ == nullptr) return;
  if (active_) plugin_->api().deactivate(self_, error_);
  plugin_->api().destroy(self_);
}

bool DriverInstance::activate() {
  error_[0] = '\0';
  if (plugin_->api().activate(self_, error_) != TELEOP_DRIVER_OK) {
    error_text_ = std::string("activate failed: ") + (error_[0] ? error_ : "no reason given");
    return false;
  }
  active_ = true;
  last_stamp_ns_ = 0;
  error_text_.clear();
  return true;
}

void DriverInstance::start(teleop_driver_state& state) {
  const std::string who = "driver " + plugin_->describe();
  if (!activate()) throw DriverError(who + ": " + error_text_);
  if (read(wallClockNs(), state) != DriverStatus::kOk)
    throw DriverError(who + ": first read: " + error_text_);
}

DriverStatus DriverInstance::fail(DriverStatus status, const char* what) {
  error_text_ = std::string(toString(status)) + (what[0] ? ": " : "") + what;
  if (active_) plugin_->api().on_error(self_);
  active_ = false;
  return status;
}

bool DriverInstance::timed(std::chrono::steady_clock::time_point start) {
  const auto took =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start);
  if (took > longest_call_) longest_call_ = took;
  if (took > std::chrono::duration<double>(setup_.cycle_s)) ++slow_calls_;
  return took <= setup_.max_call_time;
}

DriverStatus DriverInstance::read(std::int64_t now_wall_ns, teleop_driver_state& state) {
  if (!active_) {
    state = last_good_;
    return DriverStatus::kNotActive;
  }
  error_[0] = '\0';
  const auto start = std::chrono::steady_clock::now();
  const teleop_driver_result result = plugin_->api().read(self_, now_wall_ns, &state, error_);
  const bool in_time = timed(start);
  DriverStatus status = DriverStatus::kOk;
  const char* what = error_;
  if (result != TELEOP_DRIVER_OK) {
    status = DriverStatus::kFailed;
  } else if (!in_time) {
    status = DriverStatus::kOverrun;
  } else if (state.fault != 0u) {
    status = DriverStatus::kArmFault;
  } else if (state.joint_count != joint_count_) {
    status = DriverStatus::kWrongCount;
  } else {
    for (std::uint32_t j = 0; j < joint_count_; ++j) {
      if (!std::isfinite(state.position[j]) || !std::isfinite(state.velocity[j]) ||
          !std::isfinite(state.effort[j]))
        status = DriverStatus::kNonFinite;
    }
    const std::int64_t now_ns = monotonicNs();
    if (status == DriverStatus::kOk &&
        (state.stamp_ns < last_stamp_ns_ || now_ns - state.stamp_ns > setup_.max_measurement_age.count()))
      status = DriverStatus::kStale;
  }
  if (status != DriverStatus::kOk) {
    const DriverStatus failed = fail(status, what);
    state = last_good_;
    return failed;
  }
  last_stamp_ns_ = state.stamp_ns;
  last_good_ = state;
  return DriverStatus::kOk;
}

DriverStatus DriverInstance::write(const double* position, std::uint32_t joint_count, double dt_s) {
  if (!active_) return DriverStatus::kNotActive;
  if (joint_count != joint_count_) return fail(DriverStatus::kWrongCount, "set-point of another joint count");
  command_.mode = TELEOP_DRIVER_MODE_POSITION;
  for (std::uint32_t j = 0; j < joint_count_; ++j) command_.position[j] = position[j];
  return submit(dt_s);
}

DriverStatus DriverInstance::submit(double dt_s) {
  command_.dt_s = dt_s;
  error_[0] = '\0';
  const auto start = std::chrono::steady_clock::now();
  const teleop_driver_result result = plugin_->api().write(self_, &command_, error_);
  const bool in_time = timed(start);
  if (result != TELEOP_DRIVER_OK) return fail(DriverStatus::kFailed, error_);
  if (!in_time) return fail(DriverStatus::kOverrun, "");
  return DriverStatus::kOk;
}

bool DriverInstance::takesEffort() const { return (plugin_->api().command_modes & TELEOP_DRIVER_MODE_EFFORT) != 0u; }

DriverStatus DriverInstance::writeEffort(const double* effort, std::uint32_t joint_count, double dt_s) {
  if (!active_) return DriverStatus::kNotActive;
  if (!takesEffort()) return fail(DriverStatus::kFailed, "the plugin takes no effort set-points");
  if (joint_count != joint_count_) return fail(DriverStatus::kWrongCount, "set-point of another joint count");
  for (std::uint32_t j = 0; j < joint_count_; ++j) {
    if (!std::isfinite(effort[j])) return fail(DriverStatus::kFailed, "a non-finite effort set-point");
    command_.effort[j] = effort[j];
  }
  command_.mode = TELEOP_DRIVER_MODE_EFFORT;
  return submit(dt_s);
}

DriverStatus DriverInstance::notify(std::uint32_t event, std::int64_t now_ns) {
  if (!active_) return DriverStatus::kNotActive;
  if (plugin_->api().on_event == nullptr) return DriverStatus::kOk;
  error_[0] = '\0';
  const auto start = std::chrono::steady_clock::now();
  const teleop_driver_result result = plugin_->api().on_event(self_, event, now_ns, error_);
  const bool in_time = timed(start);
  if (result != TELEOP_DRIVER_OK) return fail(DriverStatus::kFailed, error_);
  if (!in_time) return fail(DriverStatus::kOverrun, "");
  return DriverStatus::kOk;
}

std::int64_t wallClockNs() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

std::vector<std::string> driverSearchPath() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("TELEOP_DRIVER_PATH")) {
    std::stringstream list(env);
    for (std::string dir; std::getline(list, dir, ':');)
      if (!dir.empty()) dirs.push_back(dir);
  }
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back((exe.parent_path().parent_path() / "lib" / "teleop" / "drivers").string());
#ifdef TELEOP_INSTALLED_DRIVER_DIR
  dirs.push_back(TELEOP_INSTALLED_DRIVER_DIR);
#endif
  return dirs;
}

}  // namespace teleop::driver
