#include "web_server.hpp"

#include <boost/asio/post.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <deque>
#include <stdexcept>

namespace teleop::view {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

/// One open TCP connection counted against Limits::max_connections; moves from the HTTP
/// session to the WebSocket session on an upgrade. I/O thread only.
class ConnectionSlot {
 public:
  explicit ConnectionSlot(WebServer& server) : server_(&server) { ++server_->connections_; }
  ConnectionSlot(ConnectionSlot&& other) noexcept : server_(other.server_) { other.server_ = nullptr; }
  ConnectionSlot(const ConnectionSlot&) = delete;
  ConnectionSlot& operator=(const ConnectionSlot&) = delete;
  ConnectionSlot& operator=(ConnectionSlot&&) = delete;
  ~ConnectionSlot() {
    if (server_) --server_->connections_;
  }

 private:
  WebServer* server_;
};

namespace {

std::string remoteOf(const tcp::socket& socket) {
  beast::error_code error;
  const auto endpoint = socket.remote_endpoint(error);
  return error ? std::string("?") : endpoint.address().to_string() + ":" + std::to_string(endpoint.port());
}

/// The address a connection arrived at, as a Host header would name it (an IPv4 client of a
/// socket bound to :: as its IPv4 address).
std::string localAddressOf(const tcp::socket& socket) {
  beast::error_code error;
  auto address = socket.local_endpoint(error).address();
  if (address.is_v6() && address.to_v6().is_v4_mapped()) {
    address = net::ip::make_address_v4(net::ip::v4_mapped, address.to_v6());
  }
  return address.to_string();
}

std::string_view sv(beast::string_view text) { return {text.data(), text.size()}; }

std::string_view pathOf(beast::string_view target) { return sv(target).substr(0, sv(target).find('?')); }

}  // namespace

/// One WebSocket client: a queue of hello messages (never dropped), then a one-frame slot.
class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket&& socket, WebServer& server, ConnectionSlot slot)
      : ws_(std::move(socket)), server_(server), slot_(std::move(slot)) {}

  void run(http::request<http::string_body> request) {
    websocket::stream_base::timeout timeout{};
    timeout.handshake_timeout = server_.limits_.client_timeout;
    timeout.idle_timeout = server_.limits_.client_timeout;  // a ping after half of it, closed after all
    timeout.keep_alive_pings = true;
    ws_.set_option(timeout);
    ws_.read_message_max(WebServer::kMaxMessageBytes);
    ws_.async_accept(request, beast::bind_front_handler(&WsSession::onAccept, shared_from_this()));
  }

  /// I/O thread only. Allocates nothing.
  void sendFrame(std::shared_ptr<const std::string> frame) {
    if (closed_) return;
    if (writing_) {
      if (latest_) server_.dropped_frames_.fetch_add(1);
      latest_ = std::move(frame);
      return;
    }
    write(std::move(frame));
  }

  /// True when a write has been in flight for longer than `limit` (a client that reads nothing).
  bool writeStalled(std::chrono::steady_clock::time_point now, std::chrono::milliseconds limit) const {
    return writing_ && !closed_ && now - write_started_ > limit;
  }

  void close() {
    if (closed_) return;
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().close(ignored);
  }

 private:
  void onAccept(beast::error_code error) {
    if (error) {
      if (error == beast::error::timeout)
        server_.incidents_.note(Incident::kSlowClient, "WebSocket handshake");
      return;
    }
    server_.sessions_[this] = weak_from_this();
    server_.clients_.fetch_add(1);
    registered_ = true;
    if (server_.handlers_.hello) {
      hello_.push_back(std::make_shared<const std::string>(server_.handlers_.hello()));
    }
    writeNext();
    read();
  }

  void read() { ws_.async_read(in_, beast::bind_front_handler(&WsSession::onRead, shared_from_this())); }

  void onRead(beast::error_code error, std::size_t) {
    if (error) {
      if (error == websocket::error::message_too_big) {
        server_.incidents_.note(Incident::kRequestTooLarge, "WebSocket message");
      } else if (error == beast::error::timeout) {
        server_.incidents_.note(Incident::kSlowClient, "WebSocket ping not answered");
      }
      return end();
    }
    const std::string text = beast::buffers_to_string(in_.data());
    in_.consume(in_.size());
    const bool understood =
        ws_.got_text() && server_.handlers_.on_message && server_.handlers_.on_message(text);
    if (!understood) server_.incidents_.note(Incident::kBadControl, text);
    read();
  }

  void write(std::shared_ptr<const std::string> message) {
    writing_ = true;
    write_started_ = std::chrono::steady_clock::now();
    current_ = std::move(message);
    ws_.text(true);
    ws_.async_write(net::buffer(*current_),
                    beast::bind_front_handler(&WsSession::onWrite, shared_from_this()));
  }

  void writeNext() {
    if (writing_ || closed_) return;
    if (!hello_.empty()) {
      auto next = hello_.front();
      hello_.pop_front();
      write(std::move(next));
    } else if (latest_) {
      write(std::move(latest_));
      latest_.reset();
    }
  }

  void onWrite(beast::error_code error, std::size_t) {
    writing_ = false;
    current_.reset();
    if (error) return end();
    writeNext();
  }

  void end() {
    if (closed_) return;
    closed_ = true;
    if (registered_) {
      server_.sessions_.erase(this);
      server_.clients_.fetch_sub(1);
    }
  }

  websocket::stream<beast::tcp_stream> ws_;
  WebServer& server_;
  ConnectionSlot slot_;
  beast::flat_buffer in_;
  std::deque<std::shared_ptr<const std::string>> hello_;
  std::shared_ptr<const std::string> latest_, current_;
  std::chrono::steady_clock::time_point write_started_{};
  bool writing_ = false, closed_ = false, registered_ = false;
};

/// One HTTP connection: checks every request (Host, Origin, token), answers it until the client
/// closes, or hands the socket to a WsSession on an upgrade to /ws.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket&& socket, WebServer& server)
      : authorities_(server.policy_->authoritiesFor(localAddressOf(socket))),
        remote_(remoteOf(socket)),
        stream_(std::move(socket)),
        server_(server),
        slot_(server) {}
  void run() { read(); }

 private:
  void read() {
    parser_.emplace();
    parser_->header_limit(WebServer::kMaxRequestHeaderBytes);
    parser_->body_limit(WebServer::kMaxRequestBodyBytes);
    stream_.expires_after(server_.limits_.client_timeout);  // the whole request, however slowly it comes
    http::async_read(stream_, buffer_, *parser_,
                     beast::bind_front_handler(&HttpSession::onRead, shared_from_this()));
  }

  void onRead(beast::error_code error, std::size_t) {
    if (error) {
      if (error == beast::error::timeout && parser_->got_some()) {
        server_.incidents_.note(Incident::kSlowClient, "request from " + remote_);
      } else if (error == http::error::header_limit || error == http::error::body_limit ||
                 error == http::error::buffer_overflow) {
        server_.incidents_.note(Incident::kRequestTooLarge, "request from " + remote_);
      }
      return;  // an idle keep-alive connection timed out, or the client closed: nothing to say
    }
    const auto& request = parser_->get();
    const std::string_view host = sv(request[http::field::host]);
    const auto origin = request.find(http::field::origin);
    const bool upgrade = websocket::is_upgrade(request);
    if (!server_.policy_->hostAllowed(host, authorities_)) {
      server_.incidents_.note(Incident::kForeignHost, host);
      return refuse(http::status::forbidden, "forbidden: Host is not this server's address\n");
    }
    if ((origin != request.end() && !server_.policy_->originAllowed(sv(origin->value()), authorities_)) ||
        (upgrade && origin == request.end())) {
      server_.incidents_.note(Incident::kForeignOrigin,
                              origin == request.end() ? "(none)" : sv(origin->value()));
      return refuse(http::status::forbidden, "forbidden: Origin is not this server's page\n");
    }
    if (!server_.policy_->tokenPresented(sv(request.target()), sv(request[http::field::cookie]))) {
      server_.incidents_.note(Incident::kNoToken, "from " + remote_);
      return refuse(http::status::forbidden,
                    "forbidden: open the URL teleop-view printed (it has the token)\n");
    }
    if (upgrade) {
      if (pathOf(request.target()) != "/ws") {
        server_.incidents_.note(Incident::kNotServed, sv(request.target()));
        return refuse(http::status::not_found, "not found\n");
      }
      stream_.expires_never();
      std::make_shared<WsSession>(stream_.release_socket(), server_, std::move(slot_))
          ->run(parser_->release());
      return;
    }
    respond();
  }

  std::shared_ptr<http::response<http::string_body>> response(http::status status) const {
    auto response = std::make_shared<http::response<http::string_body>>(status, parser_->get().version());
    response->set(http::field::server, "teleop-view");
    response->set(http::field::cache_control, "no-store");
    response->set("X-Content-Type-Options", "nosniff");
    response->set("Referrer-Policy", "no-referrer");  // the token in the URL goes nowhere else
    response->set(http::field::x_frame_options, "DENY");
    return response;
  }

  /// Answers and closes the connection: a client refused once is not served on it again.
  void refuse(http::status status, const char* text) {
    auto answer = response(status);
    answer->set(http::field::content_type, "text/plain; charset=utf-8");
    answer->keep_alive(false);
    answer->body() = text;
    send(std::move(answer));
  }

  void respond() {
    const auto& request = parser_->get();
    const std::string path(pathOf(request.target()));
    std::shared_ptr<http::response<http::string_body>> answer;
    if (request.method() != http::verb::get && request.method() != http::verb::head) {
      answer = response(http::status::method_not_allowed);
      answer->set(http::field::content_type, "text/plain; charset=utf-8");
      answer->body() = "GET only\n";
    } else if (const auto route = server_.handlers_.json_routes.find(path);
               route != server_.handlers_.json_routes.end()) {
      answer = response(http::status::ok);
      answer->set(http::field::content_type, "application/json");
      answer->body() = route->second();
    } else {
      // Only a name of the folder's listing reaches the file system (StaticFiles).
      const std::string name = path == "/" ? "index.html" : path.substr(1);
      std::string why;
      std::optional<std::string> body = server_.files_.read(name, why);
      if (!body) {
        if (!server_.files_.listed(name)) server_.incidents_.note(Incident::kNotServed, sv(request.target()));
        answer = response(http::status::not_found);
        answer->set(http::field::content_type, "text/plain; charset=utf-8");
        answer->body() = "not found\n";
      } else {
        answer = response(http::status::ok);
        answer->set(http::field::content_type, StaticFiles::contentType(name));
        answer->body() = std::move(*body);
      }
    }
    answer->keep_alive(request.keep_alive());
    if (server_.policy_->tokenInQuery(sv(request.target()))) {
      // The page's own files (index.html names them without the token) come with the cookie.
      answer->set(http::field::set_cookie, server_.policy_->cookieName() + "=" + server_.policy_->token() +
                                               "; Path=/; HttpOnly; SameSite=Strict");
    }
    send(std::move(answer));
  }

  void send(std::shared_ptr<http::response<http::string_body>> answer) {
    answer->prepare_payload();
    stream_.expires_after(server_.limits_.client_timeout);
    http::async_write(stream_, *answer,
                      [self = shared_from_this(), answer](beast::error_code error, std::size_t) {
                        if (error == beast::error::timeout)
                          self->server_.incidents_.note(Incident::kSlowClient, "response");
                        if (error || !answer->keep_alive()) {
                          beast::error_code ignored;
                          self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
                          return;
                        }
                        self->read();
                      });
  }

  const std::vector<std::string> authorities_;  ///< Host values accepted on this connection
  const std::string remote_;
  beast::tcp_stream stream_;
  WebServer& server_;
  ConnectionSlot slot_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
};

WebServer::WebServer(const std::string& bind_address, unsigned short port, const std::string& web_dir,
                     Handlers handlers, Access access, Limits limits)
    : handlers_(std::move(handlers)),
      limits_(limits),
      files_(web_dir),
      acceptor_(io_),
      accept_retry_(io_),
      housekeeping_(io_) {
  beast::error_code error;
  const auto address = net::ip::make_address(bind_address, error);
  if (error) throw std::runtime_error("--bind '" + bind_address + "': not an IP address");
  const tcp::endpoint endpoint(address, port);
  acceptor_.open(endpoint.protocol(), error);
  if (!error) acceptor_.set_option(net::socket_base::reuse_address(true), error);
  if (!error) acceptor_.bind(endpoint, error);
  if (!error) acceptor_.listen(net::socket_base::max_listen_connections, error);
  if (error) {
    throw std::runtime_error("cannot listen on " + bind_address + ":" + std::to_string(port) + ": " +
                             error.message());
  }
  port_ = acceptor_.local_endpoint().port();
  policy_.emplace(address.to_string(), port_, std::move(access.allowed_origins),
                  access.require_token || !AccessPolicy::isDefaultLoopback(address.to_string()));
}

WebServer::~WebServer() { stop(); }

void WebServer::accept() {
  acceptor_.async_accept(net::make_strand(io_), [this](beast::error_code error, tcp::socket socket) {
    if (error == net::error::operation_aborted || !acceptor_.is_open()) return;  // closed by stop()
    if (error) {
      // EMFILE, ENFILE, ENOBUFS, ECONNABORTED...: the listener stays; try again a little later
      // (not at once: with no descriptor free, accept() fails again straight away).
      incidents_.note(Incident::kAcceptError,
                      error.message() + ", next try in " + std::to_string(accept_backoff_.count()) + " ms");
      accept_retry_.expires_after(accept_backoff_);
      accept_retry_.async_wait([this](beast::error_code wait_error) {
        if (!wait_error) accept();
      });
      accept_backoff_ = std::min(2 * accept_backoff_, std::chrono::milliseconds(kAcceptBackoffMax));
      return;
    }
    accept_backoff_ = kAcceptBackoffMin;
    if (connections_ >= limits_.max_connections) {
      incidents_.note(Incident::kConnectionCap,
                      std::to_string(connections_) + " open, from " + remoteOf(socket));
      beast::error_code ignored;
      socket.close(ignored);
    } else {
      std::make_shared<HttpSession>(std::move(socket), *this)->run();
    }
    accept();
  });
}

void WebServer::housekeeping() {
  incidents_.flush();
  const auto now = std::chrono::steady_clock::now();
  for (auto& [raw, weak] : sessions_) {
    const auto session = weak.lock();
    if (session && session->writeStalled(now, limits_.client_timeout)) {
      incidents_.note(Incident::kSlowClient, "WebSocket frame not written");
      session->close();
    }
  }
  housekeeping_.expires_after(std::chrono::seconds(1));
  housekeeping_.async_wait([this](beast::error_code error) {
    if (!error) housekeeping();
  });
}

void WebServer::start() {
  accept();
  housekeeping();
  thread_ = std::thread([this] { io_.run(); });
}

void WebServer::stop() {
  if (!thread_.joinable()) return;
  net::post(io_, [this] {
    beast::error_code ignored;
    acceptor_.close(ignored);
    accept_retry_.cancel();
    housekeeping_.cancel();
    for (auto& [raw, weak] : sessions_) {
      if (auto session = weak.lock()) session->close();
    }
  });
  // Let the closes complete, then stop whatever is still pending.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  io_.stop();
  thread_.join();
}

void WebServer::broadcast(std::shared_ptr<const std::string> frame) {
  net::post(io_, [this, frame = std::move(frame)] {
    for (auto& [raw, weak] : sessions_) {
      if (auto session = weak.lock()) session->sendFrame(frame);
    }
  });
}

}  // namespace teleop::view
