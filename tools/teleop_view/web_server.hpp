#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <thread>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>

namespace teleop::view {

class WsSession;

/// The viewer's HTTP + WebSocket server (Boost.Beast), on one I/O thread of its own:
///   GET /, /<file>   the page's files from web_dir (the bundle the build made)
///   GET <route>      JSON from the routes given (e.g. /robots)
///   /ws              WebSocket: the server pushes frames; the page sends control messages
/// Every client has one slot for the latest frame: while a write to it is still in flight, a
/// newer frame replaces the waiting one (the older is dropped and counted), so a slow or stalled
/// client costs memory of one frame and never delays anyone else, nor the caller of broadcast().
class WebServer {
 public:
  struct Handlers {
    std::map<std::string, std::function<std::string()>> json_routes;
    /// First messages to every new WebSocket client, delivered before any frame, never dropped.
    std::function<std::string()> hello;
    /// A text message from a client (runs on the I/O thread; must not block).
    std::function<void(const std::string&)> on_message;
  };

  /// Binds and listens. Throws std::runtime_error naming the address and port.
  WebServer(const std::string& bind_address, unsigned short port, std::string web_dir, Handlers handlers);
  ~WebServer();

  /// Starts the I/O thread.
  void start();
  /// Closes the listener and every client and joins the I/O thread.
  void stop();
  /// Hands a frame to every connected client. Any thread; returns at once.
  void broadcast(std::shared_ptr<const std::string> frame);

  unsigned short port() const { return port_; }
  std::uint64_t droppedFrames() const { return dropped_frames_.load(); }
  int clientCount() const { return clients_.load(); }

 private:
  friend class HttpSession;
  friend class WsSession;
  void accept();

  boost::asio::io_context io_;
  boost::asio::ip::tcp::acceptor acceptor_;
  std::string web_dir_;
  Handlers handlers_;
  unsigned short port_ = 0;
  std::thread thread_;
  std::map<WsSession*, std::weak_ptr<WsSession>> sessions_;  ///< I/O thread only
  std::atomic<std::uint64_t> dropped_frames_{0};
  std::atomic<int> clients_{0};
};

}  // namespace teleop::view
