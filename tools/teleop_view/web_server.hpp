#pragma once
#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "access_policy.hpp"
#include "incident_log.hpp"
#include "static_files.hpp"

namespace teleop::view {

class WsSession;

/// The viewer's HTTP + WebSocket server (Boost.Beast), on one I/O thread of its own:
///   GET /, /<file>   the page's files from web_dir (StaticFiles: its listing at start-up only)
///   GET <route>      JSON from the routes given (e.g. /robots)
///   /ws              WebSocket: the server pushes frames; the page sends control messages
/// Every client has one slot for the latest frame: while a write to it is still in flight, a
/// newer frame replaces the waiting one (the older is dropped and counted), so a slow or stalled
/// client costs memory of one frame and never delays anyone else, nor the caller of broadcast().
///
/// What it refuses (docs/viewer.md, "What is refused"), each counted in incidents() and logged
/// rate-limited: a Host or Origin not of this server (AccessPolicy; 403), a request without the
/// run's token when one is required (403), a file name not in the folder's listing (404), a
/// connection over Limits::max_connections (closed at once), a request body or WebSocket message
/// over its limit (closed), a request not read or a frame not written within
/// Limits::client_timeout (closed). accept() errors (EMFILE) are retried after a back-off.
class WebServer {
 public:
  /// Largest WebSocket message a client may send (control messages are some 40 bytes) [bytes].
  static constexpr std::size_t kMaxMessageBytes = 4096;
  /// Largest HTTP request body and header (the server takes GET only) [bytes].
  static constexpr std::size_t kMaxRequestBodyBytes = 4096;
  static constexpr std::size_t kMaxRequestHeaderBytes = 8192;
  /// Back-off after a failed accept(): doubled on each failure in a row up to the maximum.
  static constexpr std::chrono::milliseconds kAcceptBackoffMin{50}, kAcceptBackoffMax{1000};

  struct Handlers {
    std::map<std::string, std::function<std::string()>> json_routes;
    /// First messages to every new WebSocket client, delivered before any frame, never dropped.
    std::function<std::string()> hello;
    /// A text message from a client (runs on the I/O thread; must not block). Returns false
    /// when it is no valid control message (counted as Incident::kBadControl).
    std::function<bool(const std::string&)> on_message;
  };
  struct Access {
    /// Normalised origins (AccessPolicy::normaliseOrigin) also accepted, their host as Host.
    std::vector<std::string> allowed_origins;
    /// Require the per-run token on 127.0.0.1 / ::1 too (--require-token); it is required on
    /// every other address anyway (AccessPolicy::isDefaultLoopback).
    bool require_token = false;
  };
  struct Limits {
    /// Open TCP connections (HTTP and WebSocket together); more are closed at once.
    int max_connections = 32;
    /// A whole HTTP request must arrive, a response or a frame be written, a WebSocket client
    /// answer a ping (sent after half of it without data), within this.
    std::chrono::milliseconds client_timeout{10000};
  };

  /// Lists web_dir (StaticFiles), binds and listens. Throws std::runtime_error naming the
  /// folder, or the address and port.
  WebServer(const std::string& bind_address, unsigned short port, const std::string& web_dir,
            Handlers handlers, Access access, Limits limits);
  ~WebServer();

  /// Starts the I/O thread.
  void start();
  /// Closes the listener and every client and joins the I/O thread.
  void stop();
  /// Hands a frame to every connected client. Any thread; returns at once.
  void broadcast(std::shared_ptr<const std::string> frame);

  unsigned short port() const { return port_; }
  /// The URL to open (with the token when one is required).
  std::string pageUrl() const { return policy_->pageUrl(); }
  std::uint64_t droppedFrames() const { return dropped_frames_.load(); }
  int clientCount() const { return clients_.load(); }
  const IncidentLog& incidents() const { return incidents_; }

 private:
  friend class HttpSession;
  friend class WsSession;
  friend class ConnectionSlot;
  void accept();
  void housekeeping();

  // Declared before io_: the sessions that io_'s destructor destroys still find these.
  Handlers handlers_;
  Limits limits_;
  IncidentLog incidents_;
  std::atomic<std::uint64_t> dropped_frames_{0};
  std::atomic<int> clients_{0};
  int connections_ = 0;  ///< I/O thread only
  StaticFiles files_;
  std::optional<AccessPolicy> policy_;
  std::map<WsSession*, std::weak_ptr<WsSession>> sessions_;  ///< I/O thread only
  unsigned short port_ = 0;

  boost::asio::io_context io_;
  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::steady_timer accept_retry_;
  boost::asio::steady_timer housekeeping_;
  std::chrono::milliseconds accept_backoff_ = kAcceptBackoffMin;  ///< I/O thread only
  std::thread thread_;
};

}  // namespace teleop::view
