#include "web_server.hpp"

#include <deque>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <boost/asio/post.hpp>
#include <boost/asio/strand.hpp>
#include <cctype>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

namespace teleop::view {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

/// One WebSocket client: a queue of hello messages (never dropped), then a one-frame slot.
class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket&& socket, WebServer& server) : ws_(std::move(socket)), server_(server) {}

  void run(http::request<http::string_body> request) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.async_accept(request, beast::bind_front_handler(&WsSession::onAccept, shared_from_this()));
  }

  /// I/O thread only.
  void sendFrame(std::shared_ptr<const std::string> frame) {
    if (closed_) return;
    if (writing_) {
      if (latest_) server_.dropped_frames_.fetch_add(1);
      latest_ = std::move(frame);
      return;
    }
    write(std::move(frame));
  }

  void close() {
    if (closed_) return;
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().close(ignored);
  }

 private:
  void onAccept(beast::error_code error) {
    if (error) return;
    server_.sessions_[this] = weak_from_this();
    server_.clients_.fetch_add(1);
    registered_ = true;
    if (server_.handlers_.hello) {
      hello_.push_back(std::make_shared<const std::string>(server_.handlers_.hello()));
    }
    writeNext();
    read();
  }

  void read() {
    ws_.async_read(in_, beast::bind_front_handler(&WsSession::onRead, shared_from_this()));
  }

  void onRead(beast::error_code error, std::size_t) {
    if (error) return end();
    if (server_.handlers_.on_message) server_.handlers_.on_message(beast::buffers_to_string(in_.data()));
    in_.consume(in_.size());
    read();
  }

  void write(std::shared_ptr<const std::string> message) {
    writing_ = true;
    current_ = std::move(message);
    ws_.text(true);
    ws_.async_write(net::buffer(*current_), beast::bind_front_handler(&WsSession::onWrite, shared_from_this()));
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
  beast::flat_buffer in_;
  std::deque<std::shared_ptr<const std::string>> hello_;
  std::shared_ptr<const std::string> latest_, current_;
  bool writing_ = false, closed_ = false, registered_ = false;
};

namespace {

bool safeFileName(const std::string& name) {
  if (name.empty() || name.find("..") != std::string::npos) return false;
  for (char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  }
  return true;
}

std::string contentType(const std::string& name) {
  auto ends = [&](const char* suffix) {
    const std::string s(suffix);
    return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  if (ends(".json")) return "application/json";
  if (ends(".png")) return "image/png";
  if (ends(".map")) return "application/json";
  return "application/octet-stream";
}

}  // namespace

/// One HTTP connection: answers requests until the client closes, or hands the socket to a
/// WsSession on an upgrade to /ws.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket&& socket, WebServer& server) : stream_(std::move(socket)), server_(server) {}
  void run() { read(); }

 private:
  void read() {
    request_ = {};
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, request_, beast::bind_front_handler(&HttpSession::onRead, shared_from_this()));
  }

  void onRead(beast::error_code error, std::size_t) {
    if (error) return;
    if (websocket::is_upgrade(request_)) {
      if (request_.target() == "/ws") {
        stream_.expires_never();
        std::make_shared<WsSession>(stream_.release_socket(), server_)->run(std::move(request_));
      }
      return;
    }
    respond();
  }

  void respond() {
    auto response = std::make_shared<http::response<http::string_body>>();
    response->version(request_.version());
    response->keep_alive(request_.keep_alive());
    response->set(http::field::server, "teleop-view");
    response->set(http::field::cache_control, "no-store");
    std::string target(request_.target());
    const auto query = target.find('?');
    if (query != std::string::npos) target.resize(query);
    if (request_.method() != http::verb::get && request_.method() != http::verb::head) {
      response->result(http::status::method_not_allowed);
      response->body() = "GET only\n";
    } else if (const auto route = server_.handlers_.json_routes.find(target); route != server_.handlers_.json_routes.end()) {
      response->result(http::status::ok);
      response->set(http::field::content_type, "application/json");
      response->body() = route->second();
    } else {
      const std::string name = target == "/" ? "index.html" : target.substr(1);
      std::ifstream file(server_.web_dir_ + "/" + name, std::ios::binary);
      if (!safeFileName(name) || !file) {
        response->result(http::status::not_found);
        response->set(http::field::content_type, "text/plain");
        response->body() = "not found: " + target + "\n";
      } else {
        std::ostringstream body;
        body << file.rdbuf();
        response->result(http::status::ok);
        response->set(http::field::content_type, contentType(name));
        response->body() = body.str();
      }
    }
    response->prepare_payload();
    http::async_write(stream_, *response,
                      [self = shared_from_this(), response](beast::error_code error, std::size_t) {
                        if (error || !response->keep_alive()) {
                          beast::error_code ignored;
                          self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
                          return;
                        }
                        self->read();
                      });
  }

  beast::tcp_stream stream_;
  WebServer& server_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> request_;
};

WebServer::WebServer(const std::string& bind_address, unsigned short port, std::string web_dir, Handlers handlers)
    : acceptor_(io_), web_dir_(std::move(web_dir)), handlers_(std::move(handlers)) {
  beast::error_code error;
  const auto address = net::ip::make_address(bind_address, error);
  if (error) throw std::runtime_error("--bind '" + bind_address + "': not an IP address");
  const tcp::endpoint endpoint(address, port);
  acceptor_.open(endpoint.protocol(), error);
  if (!error) acceptor_.set_option(net::socket_base::reuse_address(true), error);
  if (!error) acceptor_.bind(endpoint, error);
  if (!error) acceptor_.listen(net::socket_base::max_listen_connections, error);
  if (error) {
    throw std::runtime_error("cannot listen on " + bind_address + ":" + std::to_string(port) + ": " + error.message());
  }
  port_ = acceptor_.local_endpoint().port();
}

WebServer::~WebServer() { stop(); }

void WebServer::accept() {
  acceptor_.async_accept(net::make_strand(io_), [this](beast::error_code error, tcp::socket socket) {
    if (error) return;  // closed by stop()
    std::make_shared<HttpSession>(std::move(socket), *this)->run();
    accept();
  });
}

void WebServer::start() {
  accept();
  thread_ = std::thread([this] { io_.run(); });
}

void WebServer::stop() {
  if (!thread_.joinable()) return;
  net::post(io_, [this] {
    beast::error_code ignored;
    acceptor_.close(ignored);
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
