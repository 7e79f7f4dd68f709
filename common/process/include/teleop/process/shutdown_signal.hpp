#pragma once

namespace teleop::process {

/// SIGINT / SIGTERM request a clean stop: the handler only sets a flag, loops poll it.
/// install() once at start-up.
class ShutdownSignal {
 public:
  static void install();
  static bool requested();
  /// Lets a program stop itself through the same path (e.g. at the end of a scenario).
  static void request();
};

}  // namespace teleop::process
