#pragma once
// A minimal HTTP/1.0 file server for `swarm-inspect view`: GET and HEAD only, bound to 127.0.0.1 only,
// one thread per connection, no keep-alive. It serves two roots: the built viewer under "/" and the run's
// own files (a fixed list) under "/run/". Paths are percent-decoded and any ".." segment, NUL or
// backslash is refused, so nothing outside the two roots is ever opened.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"

namespace si::cli {

struct ServerConfig {
  std::filesystem::path viewer_dir;    // holds index.html
  std::filesystem::path run_dir;       // holds mission.replay
  std::vector<std::string> run_files;  // the only names served under /run/
  std::uint16_t port = 0;              // 0: the kernel picks a free port
};

class StaticServer {
 public:
  // Catches SIGINT and SIGTERM from now on, binds and listens on 127.0.0.1:port; an error names the
  // address and the reason.
  static Expected<StaticServer> Listen(ServerConfig config);
  StaticServer(StaticServer&& other) noexcept;
  StaticServer& operator=(StaticServer&&) = delete;
  StaticServer(const StaticServer&) = delete;
  StaticServer& operator=(const StaticServer&) = delete;
  ~StaticServer();

  [[nodiscard]] std::uint16_t port() const { return port_; }
  // Serves until SIGINT or SIGTERM, then closes the socket and returns.
  void ServeUntilSignal();

 private:
  StaticServer(ServerConfig config, int fd, std::uint16_t port);
  ServerConfig config_;
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

// The file a request path maps to, or nothing (404) when it is outside the roots or not allowed.
// Exposed for the tests. `target` is the raw request target, e.g. "/assets/index.js?x=1".
std::optional<std::filesystem::path> ResolveRequestPath(const ServerConfig& config, const std::string& target);

}  // namespace si::cli
