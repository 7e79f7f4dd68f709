#pragma once
#include <cstddef>

namespace teleop::transport {

/// Static description of one topic carrying messages of type T: the name after the prefix, the
/// XML endpoint profiles that give its QoS, and how many received samples the subscriber keeps
/// for the application. The type parameter binds publishers and subscribers to the right
/// message type at compile time.
template <class T>
struct TopicSpec {
  const char* suffix;          ///< e.g. "master/joint_state"; full name "<prefix>/<suffix>"
  const char* writer_profile;  ///< <data_writer profile_name=...> in the profiles file
  const char* reader_profile;  ///< <data_reader profile_name=...> in the profiles file
  std::size_t mailbox_depth;   ///< samples a Subscriber holds until take(); 1 = latest only
  /// Readers that must see every sample (a recorder) set this: the reader keeps this many
  /// samples in its DDS history and takes them through the transport instead of data-sharing
  /// (with data-sharing a keep-last-1 writer overwrites a sample the reader has not read yet).
  /// 0 keeps the profile's history and data-sharing.
  std::size_t keep_all_depth = 0;
};

}  // namespace teleop::transport
