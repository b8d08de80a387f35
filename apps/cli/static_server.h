#pragma once
// The file server of `swarm-inspect view`, on Debian's cpp-httplib (included by static_server.cpp only):
// GET and HEAD only (any other method: 405), bound to 127.0.0.1 only, at most 8 threads serving requests,
// and only for a Host header of 127.0.0.1 or localhost (403 otherwise: no DNS rebinding).
// It serves two roots: the built viewer under "/" and the run's own files (a fixed list) under "/run/".
// ResolveRequestPath alone decides which file a request gets: paths are percent-decoded, any "..", "."
// or hidden segment, NUL or backslash is refused, and a file whose real path (symlinks resolved) is
// outside its root is refused, so nothing outside the two roots is ever served.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"

namespace httplib {
class Server;
}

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
  // Serves until SIGINT or SIGTERM, then closes the socket, gives the requests in progress 2 s to finish
  // and returns (a request still running then is left to the process's exit). Once per process: the
  // signal it saw is not cleared.
  void ServeUntilSignal();

 private:
  StaticServer(std::unique_ptr<httplib::Server> server, std::uint16_t port);
  std::unique_ptr<httplib::Server> server_;
  std::uint16_t port_ = 0;
};

// The file a request path maps to (its real path), or nothing (404) when it is missing, not a regular
// file, outside the roots (also through a symlink) or not allowed. `target` is the raw request target, e.g.
// "/assets/index.js?x=1".
std::optional<std::filesystem::path> ResolveRequestPath(const ServerConfig& config, const std::string& target);

}  // namespace si::cli
