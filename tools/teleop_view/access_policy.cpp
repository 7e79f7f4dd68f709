#include "access_policy.hpp"

#include <sys/random.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace teleop::view {
namespace {

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

bool containsIgnoreCase(const std::vector<std::string>& list, std::string_view value) {
  return std::any_of(list.begin(), list.end(),
                     [&](const std::string& s) { return equalsIgnoreCase(s, value); });
}

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

/// host[:port] as a URL and a Host header write it: an IPv6 address in brackets.
std::string authority(const std::string& address, unsigned short port) {
  const bool v6 = address.find(':') != std::string::npos;
  return (v6 ? "[" + address + "]" : address) + ":" + std::to_string(port);
}

std::string randomToken() {
  std::array<unsigned char, 16> bytes{};
  std::size_t filled = 0;
  while (filled < bytes.size()) {
    const ssize_t n = getrandom(bytes.data() + filled, bytes.size() - filled, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      throw std::runtime_error(std::string("cannot make the page's token: getrandom: ") +
                               std::strerror(errno));
    filled += static_cast<std::size_t>(n);
  }
  static const char* const kHex = "0123456789abcdef";
  std::string token;
  for (unsigned char b : bytes) {
    token += kHex[b >> 4];
    token += kHex[b & 0xf];
  }
  return token;
}

/// The value of `name=` in a list of `separator`-separated items (query or Cookie header).
std::string_view itemValue(std::string_view list, std::string_view name, char separator) {
  while (!list.empty()) {
    const std::size_t end = std::min(list.find(separator), list.size());
    std::string_view item = list.substr(0, end);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    if (item.size() > name.size() && item.substr(0, name.size()) == name && item[name.size()] == '=') {
      return item.substr(name.size() + 1);
    }
    list.remove_prefix(std::min(end + 1, list.size()));
  }
  return {};
}

}  // namespace

std::string AccessPolicy::normaliseOrigin(const std::string& origin) {
  std::string text = lower(origin);
  if (!text.empty() && text.back() == '/') text.pop_back();
  std::string scheme;
  for (const char* s : {"http", "https"}) {
    const std::string prefix = std::string(s) + "://";
    if (text.compare(0, prefix.size(), prefix) == 0) scheme = s;
  }
  if (scheme.empty()) {
    throw std::invalid_argument("'" + origin +
                                "': expected an origin http://HOST[:PORT] or https://HOST[:PORT]");
  }
  std::string rest = text.substr(scheme.size() + 3);
  std::string host = rest, port;
  const std::size_t colon = rest.rfind(':');
  const bool has_port = colon != std::string::npos && rest.find(']', colon) == std::string::npos;
  if (has_port) {
    host = rest.substr(0, colon);
    port = rest.substr(colon + 1);
  }
  const bool bracketed = host.size() > 2 && host.front() == '[' && host.back() == ']';
  const bool host_ok = !host.empty() && std::all_of(host.begin(), host.end(), [&](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' ||
           (bracketed && (c == ':' || c == '[' || c == ']'));
  });
  const bool port_ok =
      !has_port || (!port.empty() && port.size() <= 5 &&
                    std::all_of(port.begin(), port.end(),
                                [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }) &&
                    std::stoi(port) >= 1 && std::stoi(port) <= 65535);
  if (!host_ok || !port_ok) {
    throw std::invalid_argument("'" + origin + "': expected an origin SCHEME://HOST[:PORT] (no path), e.g. " +
                                "http://localhost:9000");
  }
  if ((scheme == "http" && port == "80") || (scheme == "https" && port == "443")) port.clear();
  return scheme + "://" + host + (port.empty() ? "" : ":" + std::to_string(std::stoi(port)));
}

bool AccessPolicy::isDefaultLoopback(const std::string& address) {
  return address == "127.0.0.1" || address == "::1";
}

AccessPolicy::AccessPolicy(const std::string& bind_address, unsigned short port,
                           std::vector<std::string> allowed_origins, bool require_token)
    : bind_address_(bind_address),
      port_(port),
      allowed_origins_(std::move(allowed_origins)),
      cookie_name_("teleop_view_token_" + std::to_string(port)) {
  for (const std::string& origin : allowed_origins_) {
    allowed_origin_hosts_.push_back(origin.substr(origin.find("://") + 3));
  }
  if (require_token) token_ = randomToken();
}

std::vector<std::string> AccessPolicy::authoritiesFor(const std::string& local_address) const {
  std::vector<std::string> out = {authority(local_address, port_)};
  // The bound address as well: bound to 0.0.0.0, a browser told to open the printed
  // http://0.0.0.0:PORT/ names it in Host (the connection itself arrives at 127.0.0.1).
  if (local_address != bind_address_) out.push_back(authority(bind_address_, port_));
  if (isDefaultLoopback(local_address)) out.push_back("localhost:" + std::to_string(port_));
  if (port_ == 80) {  // a browser leaves the scheme's default port out of Host and Origin
    for (std::size_t i = 0, n = out.size(); i < n; ++i) out.push_back(out[i].substr(0, out[i].rfind(':')));
  }
  return out;
}

bool AccessPolicy::hostAllowed(std::string_view host, const std::vector<std::string>& authorities) const {
  return containsIgnoreCase(authorities, host) || containsIgnoreCase(allowed_origin_hosts_, host);
}

bool AccessPolicy::originAllowed(std::string_view origin, const std::vector<std::string>& authorities) const {
  if (containsIgnoreCase(allowed_origins_, origin)) return true;
  constexpr std::string_view kHttp = "http://";
  return origin.size() > kHttp.size() && equalsIgnoreCase(origin.substr(0, kHttp.size()), kHttp) &&
         containsIgnoreCase(authorities, origin.substr(kHttp.size()));
}

bool AccessPolicy::matchesToken(std::string_view candidate) const {
  if (candidate.size() != token_.size()) return false;
  unsigned char differ = 0;  // constant time: every character compared
  for (std::size_t i = 0; i < token_.size(); ++i)
    differ |= static_cast<unsigned char>(candidate[i] ^ token_[i]);
  return differ == 0;
}

bool AccessPolicy::tokenInQuery(std::string_view target) const {
  const std::size_t query = target.find('?');
  return tokenRequired() && query != std::string_view::npos &&
         matchesToken(itemValue(target.substr(query + 1), "token", '&'));
}

bool AccessPolicy::tokenPresented(std::string_view target, std::string_view cookie_header) const {
  return !tokenRequired() || tokenInQuery(target) ||
         matchesToken(itemValue(cookie_header, cookie_name_, ';'));
}

std::string AccessPolicy::pageUrl() const {
  return "http://" + authority(bind_address_, port_) + "/" + (tokenRequired() ? "?token=" + token_ : "");
}

}  // namespace teleop::view
