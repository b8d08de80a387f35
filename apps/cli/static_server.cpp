#include "static_server.h"

// The only file that includes httplib.h (Debian's libcpp-httplib-dev: declarations only, the code is in
// libcpp-httplib.so; its CPPHTTPLIB_* macros come from pkg-config and must match the library's).
#include <httplib.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <memory>
#include <thread>
#include <utility>

namespace si::cli {
namespace {

// Requests are handled by this many threads at most; more connections wait for one in httplib's queue.
constexpr std::size_t kThreads = 8;
// After SIGINT or SIGTERM, the requests in progress get this long to finish.
constexpr auto kStopGrace = std::chrono::seconds(2);

volatile std::sig_atomic_t g_stop = 0;

void OnSignal(int /*signal*/) { g_stop = 1; }

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Percent-decodes; nothing on a malformed escape.
std::optional<std::string> PercentDecode(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      out += text[i];
      continue;
    }
    if (i + 2 >= text.size()) return std::nullopt;
    const int hi = HexValue(text[i + 1]);
    const int lo = HexValue(text[i + 2]);
    if (hi < 0 || lo < 0) return std::nullopt;
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return out;
}

// Splits "/a/b" into segments; nothing if any segment is "..", "." or hidden, or has a NUL or backslash.
std::optional<std::vector<std::string>> SafeSegments(const std::string& path) {
  std::vector<std::string> segments;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    std::string segment = path.substr(start, end - start);
    if (!segment.empty()) {
      if (segment[0] == '.') return std::nullopt;
      if (segment.find('\0') != std::string::npos || segment.find('\\') != std::string::npos) return std::nullopt;
      segments.push_back(std::move(segment));
    }
    start = end + 1;
  }
  return segments;
}

// `file` with every symlink resolved, if it is a regular file whose real path lies inside `root`'s.
std::optional<std::filesystem::path> RegularFileInside(const std::filesystem::path& root,
                                                       const std::filesystem::path& file) {
  std::error_code ec;
  const auto real_root = std::filesystem::canonical(root, ec);
  if (ec) return std::nullopt;
  auto real = std::filesystem::canonical(file, ec);
  if (ec || !std::filesystem::is_regular_file(real, ec)) return std::nullopt;
  if (std::mismatch(real_root.begin(), real_root.end(), real.begin(), real.end()).first != real_root.end()) {
    return std::nullopt;
  }
  return real;
}

const char* ContentType(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".csv") return "text/csv; charset=utf-8";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".png") return "image/png";
  if (ext == ".ico") return "image/x-icon";
  return "application/octet-stream";
}

// A Host header naming this server: 127.0.0.1 or localhost, with our port or none. Anything else is a page
// that rebound its own host name to 127.0.0.1 (DNS rebinding) to read the run's files.
bool HostIsUs(const std::string& host, std::uint16_t port) {
  std::string name = host;
  const std::size_t colon = host.rfind(':');
  if (colon != std::string::npos) {
    if (host.substr(colon + 1) != std::to_string(port)) return false;
    name = host.substr(0, colon);
  }
  return name == "127.0.0.1" || name == "localhost";
}

// httplib's Server leaves its socket open when it is destroyed without having listened.
class ClosingServer : public httplib::Server {
 public:
  ~ClosingServer() override {
    if (svr_sock_ != INVALID_SOCKET) ::close(svr_sock_);
  }
};

// GET and HEAD (httplib routes HEAD to the GET handler and sends no body).
void ServeFile(const ServerConfig& config, const httplib::Request& request, httplib::Response& response) {
  const auto file = ResolveRequestPath(config, request.target);
  auto in = file ? std::make_shared<std::ifstream>(*file, std::ios::binary) : nullptr;
  std::error_code ec;
  const auto size = in && *in ? std::filesystem::file_size(*file, ec) : 0;
  if (!in || !*in || ec) {
    response.status = 404;
    return;
  }
  response.set_header("Cache-Control", "no-store");
  response.set_content_provider(
      size, ContentType(*file), [in](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
        std::array<char, 65536> buffer{};
        in->seekg(static_cast<std::streamoff>(offset));
        in->read(buffer.data(), static_cast<std::streamsize>(std::min(length, buffer.size())));
        return in->gcount() > 0 && sink.write(buffer.data(), in->gcount());
      });
}

}  // namespace

std::optional<std::filesystem::path> ResolveRequestPath(const ServerConfig& config, const std::string& target) {
  if (target.empty() || target[0] != '/') return std::nullopt;
  const auto decoded = PercentDecode(target.substr(0, target.find_first_of("?#")));
  if (!decoded) return std::nullopt;
  const auto segments = SafeSegments(*decoded);
  if (!segments) return std::nullopt;
  if (segments->empty()) return RegularFileInside(config.viewer_dir, config.viewer_dir / "index.html");
  if ((*segments)[0] == "run") {
    if (segments->size() != 2) return std::nullopt;
    const auto& name = (*segments)[1];
    if (std::find(config.run_files.begin(), config.run_files.end(), name) == config.run_files.end()) {
      return std::nullopt;
    }
    return RegularFileInside(config.run_dir, config.run_dir / name);
  }
  std::filesystem::path file = config.viewer_dir;
  for (const auto& segment : *segments) file /= segment;
  return RegularFileInside(config.viewer_dir, file);
}

Expected<StaticServer> StaticServer::Listen(ServerConfig config) {
  // The stop signals are caught from here on, before anyone learns the URL.
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
  // A closed stdout or a client that went away must not kill the server.
  ::signal(SIGPIPE, SIG_IGN);

  std::unique_ptr<httplib::Server> server = std::make_unique<ClosingServer>();
  server->new_task_queue = [] { return new httplib::ThreadPool(kThreads); };
  // SO_REUSEADDR only: httplib's default would add SO_REUSEPORT, letting another process share the port.
  server->set_socket_options([](socket_t fd) {
    const int yes = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  // An idle connection holds a thread (and delays the stop) for at most a second.
  server->set_keep_alive_timeout(1);
  // The port is known once bound; the handler only runs after that.
  auto bound_port = std::make_shared<std::uint16_t>(0);
  server->set_pre_routing_handler([bound_port](const httplib::Request& request, httplib::Response& response) {
    if (request.has_header("Host") && !HostIsUs(request.get_header_value("Host"), *bound_port)) {
      response.status = 403;
      return httplib::Server::HandlerResponse::Handled;
    }
    if (request.method == "GET" || request.method == "HEAD") return httplib::Server::HandlerResponse::Unhandled;
    response.status = 405;
    response.set_header("Allow", "GET, HEAD");
    return httplib::Server::HandlerResponse::Handled;
  });
  server->Get(".*", [config](const httplib::Request& request, httplib::Response& response) {
    ServeFile(config, request, response);
  });
  server->set_error_handler([](const httplib::Request& /*request*/, httplib::Response& response) {
    response.set_content(std::to_string(response.status) + "\n", "text/plain; charset=utf-8");
  });

  const std::string host = "127.0.0.1";  // never any other interface
  const std::string address = host + ":" + std::to_string(config.port);
  errno = 0;
  const int port =
      config.port == 0 ? server->bind_to_any_port(host) : (server->bind_to_port(host, config.port) ? config.port : -1);
  if (port <= 0) {
    const int err = errno;
    if (err == EADDRINUSE)
      return Error{"--port " + std::to_string(config.port) + ": " + address +
                   " is already in use (--port 0 picks a free port)"};
    return Error{"--port " + std::to_string(config.port) + ": cannot bind and listen on " + address + ": " +
                 (err != 0 ? std::strerror(err) : "unknown error")};
  }
  *bound_port = static_cast<std::uint16_t>(port);
  return StaticServer(std::move(server), static_cast<std::uint16_t>(port));
}

StaticServer::StaticServer(std::unique_ptr<httplib::Server> server, std::uint16_t port)
    : server_(std::move(server)), port_(port) {}

StaticServer::StaticServer(StaticServer&& other) noexcept = default;

StaticServer::~StaticServer() = default;

void StaticServer::ServeUntilSignal() {
  using Clock = std::chrono::steady_clock;
  // Shared with the listener thread, which may outlive this call (below).
  auto done = std::make_shared<std::atomic<bool>>(false);
  std::thread listener([server = server_.get(), done] {
    server->listen_after_bind();
    *done = true;
  });
  auto deadline = Clock::time_point::max();
  while (!*done && Clock::now() < deadline) {
    // stop() acts only once the accept loop runs; the loop then waits for the requests in progress.
    if (g_stop != 0 && deadline == Clock::time_point::max() && server_->is_running()) {
      server_->stop();
      deadline = Clock::now() + kStopGrace;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (*done) return listener.join();
  // A client that still holds a thread (e.g. sending its request a byte at a time) must not keep the
  // process alive: that thread and the server it uses are left running for the process's exit.
  listener.detach();
  (void)server_.release();
}

}  // namespace si::cli
