#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace teleop::view {

/// Who may use the viewer's HTTP and WebSocket endpoints (docs/viewer.md, "What is refused").
/// A browser puts the name it used to reach the server in Host, and the origin of the page that
/// makes a request in Origin. A page of another site shows in Origin; a DNS name of the
/// attacker's rebound to this address shows in Host. Neither is a credential (any program can
/// send any header): they stop other web pages, the per-run token stops other programs.
///
/// Accepted Host values ("authorities"): the bound address and port, the address and port the
/// connection arrived at (the same, unless bound to 0.0.0.0 / ::), `localhost:PORT` when that
/// address is 127.0.0.1 or ::1, and the host[:port] of every --allow-origin. Accepted Origin values:
/// `http://` + an accepted authority of the first two kinds, and every --allow-origin. Comparisons ignore
/// ASCII case.
class AccessPolicy {
 public:
  /// An --allow-origin value "scheme://host[:port]" (http or https, no path; a trailing '/' is
  /// dropped) in the form browsers send: lower case, the scheme's default port left out.
  /// Throws std::invalid_argument naming what is wrong.
  static std::string normaliseOrigin(const std::string& origin);

  /// True for 127.0.0.1 and ::1 only: the addresses on which no token is needed. The rest of
  /// 127.0.0.0/8 is loopback on Linux too, but it is no default: whoever binds there has a
  /// reason (a container's or namespace's forwarded port, another user's tunnel), so the token
  /// rule applies.
  static bool isDefaultLoopback(const std::string& address);

  /// @param bind_address the address listened on (an IP address)
  /// @param port the port bound (the real one, after --port 0)
  /// @param allowed_origins normalised origins (normaliseOrigin), accepted as Origin, their
  ///        host[:port] as Host
  /// @param require_token a per-run token is made (128 random bits from getrandom) and every
  ///        request must carry it; WebServer asks for it when the address is not a default
  ///        loopback one (isDefaultLoopback), and on --require-token
  AccessPolicy(const std::string& bind_address, unsigned short port, std::vector<std::string> allowed_origins,
               bool require_token);

  /// The Host values accepted on a connection that arrived at `local_address` (an IP address
  /// in text form) and the bound port. Made once per connection.
  std::vector<std::string> authoritiesFor(const std::string& local_address) const;
  /// `host`: a request's Host header; `authorities`: authoritiesFor() of its connection.
  bool hostAllowed(std::string_view host, const std::vector<std::string>& authorities) const;
  /// `origin`: a request's Origin header (present).
  bool originAllowed(std::string_view origin, const std::vector<std::string>& authorities) const;

  bool tokenRequired() const { return !token_.empty(); }
  const std::string& token() const { return token_; }
  /// The cookie that carries the token for the page's own files (index.html names them
  /// without the token): per port, so two viewers on one host do not overwrite each other's.
  const std::string& cookieName() const { return cookie_name_; }
  /// True when the request target's query has token=<the token>.
  bool tokenInQuery(std::string_view target) const;
  /// True when no token is required, or the query or the Cookie header carries it.
  bool tokenPresented(std::string_view target, std::string_view cookie_header) const;

  /// The page's URL to print: http://ADDR:PORT/ (with ?token=... when one is required).
  std::string pageUrl() const;

 private:
  bool matchesToken(std::string_view candidate) const;

  std::string bind_address_;
  unsigned short port_;
  std::vector<std::string> allowed_origins_;
  std::vector<std::string> allowed_origin_hosts_;
  std::string token_;
  std::string cookie_name_;
};

}  // namespace teleop::view
