#include "static_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/sendfile.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <memory>
#include <thread>
#include <utility>

namespace si::cli {
namespace {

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

bool SendAll(int fd, const std::string& bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

void SendStatus(int fd, const char* status, bool head) {
  const std::string body = std::string(status) + "\n";
  std::string response = std::string("HTTP/1.0 ") + status +
                         "\r\nContent-Type: text/plain; charset=utf-8\r\nConnection: close\r\nContent-Length: " +
                         std::to_string(body.size()) + "\r\n\r\n";
  if (!head) response += body;
  SendAll(fd, response);
}

void SendFile(int fd, const std::filesystem::path& file, bool head) {
  const int in = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) return SendStatus(fd, "404 Not Found", head);
  struct stat st {};
  if (::fstat(in, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(in);
    return SendStatus(fd, "404 Not Found", head);
  }
  const auto size = static_cast<std::size_t>(st.st_size);
  const std::string header =
      std::string("HTTP/1.0 200 OK\r\nContent-Type: ") + ContentType(file) +
      "\r\nCache-Control: no-store\r\nConnection: close\r\nContent-Length: " + std::to_string(size) + "\r\n\r\n";
  if (SendAll(fd, header) && !head) {
    off_t offset = 0;
    while (static_cast<std::size_t>(offset) < size) {
      const ssize_t n = ::sendfile(fd, in, &offset, size - static_cast<std::size_t>(offset));
      if (n <= 0) break;
    }
  }
  ::close(in);
}

void HandleConnection(const ServerConfig& config, int fd) {
  timeval timeout{5, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &timeout, sizeof timeout);
  std::string request;
  std::array<char, 4096> buffer{};
  while (request.find("\r\n\r\n") == std::string::npos && request.size() < 16384) {
    const ssize_t n = ::recv(fd, buffer.data(), buffer.size(), 0);
    if (n <= 0) break;
    request.append(buffer.data(), static_cast<std::size_t>(n));
  }
  const std::size_t line_end = request.find("\r\n");
  if (line_end == std::string::npos) {
    SendStatus(fd, "400 Bad Request", false);
    return;
  }
  const std::string line = request.substr(0, line_end);
  const std::size_t sp1 = line.find(' ');
  const std::size_t sp2 = sp1 == std::string::npos ? std::string::npos : line.find(' ', sp1 + 1);
  if (sp2 == std::string::npos) {
    SendStatus(fd, "400 Bad Request", false);
    return;
  }
  const std::string method = line.substr(0, sp1);
  const std::string target = line.substr(sp1 + 1, sp2 - sp1 - 1);
  const bool head = method == "HEAD";
  if (method != "GET" && !head) {
    SendStatus(fd, "405 Method Not Allowed", false);
    return;
  }
  const auto file = ResolveRequestPath(config, target);
  if (!file) {
    SendStatus(fd, "404 Not Found", head);
    return;
  }
  SendFile(fd, *file, head);
}

}  // namespace

std::optional<std::filesystem::path> ResolveRequestPath(const ServerConfig& config, const std::string& target) {
  if (target.empty() || target[0] != '/') return std::nullopt;
  const auto decoded = PercentDecode(target.substr(0, target.find_first_of("?#")));
  if (!decoded) return std::nullopt;
  const auto segments = SafeSegments(*decoded);
  if (!segments) return std::nullopt;
  if (segments->empty()) return config.viewer_dir / "index.html";
  if ((*segments)[0] == "run") {
    if (segments->size() != 2) return std::nullopt;
    const auto& name = (*segments)[1];
    if (std::find(config.run_files.begin(), config.run_files.end(), name) == config.run_files.end()) {
      return std::nullopt;
    }
    return config.run_dir / name;
  }
  std::filesystem::path file = config.viewer_dir;
  for (const auto& segment : *segments) file /= segment;
  return file;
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
  const std::string address = "127.0.0.1:" + std::to_string(config.port);
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return Error{"cannot create a socket: " + std::string(std::strerror(errno))};
  const int yes = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(config.port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // never any other interface
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    const int err = errno;
    ::close(fd);
    if (err == EADDRINUSE)
      return Error{"--port " + std::to_string(config.port) + ": " + address +
                   " is already in use (--port 0 picks a free port)"};
    return Error{"--port " + std::to_string(config.port) + ": cannot bind " + address + ": " + std::strerror(err)};
  }
  if (::listen(fd, 64) != 0) {
    const int err = errno;
    ::close(fd);
    return Error{"cannot listen on " + address + ": " + std::strerror(err)};
  }
  socklen_t length = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &length);
  return StaticServer(std::move(config), fd, ntohs(addr.sin_port));
}

StaticServer::StaticServer(ServerConfig config, int fd, std::uint16_t port)
    : config_(std::move(config)), fd_(fd), port_(port) {}

StaticServer::StaticServer(StaticServer&& other) noexcept
    : config_(std::move(other.config_)), fd_(std::exchange(other.fd_, -1)), port_(other.port_) {}

StaticServer::~StaticServer() {
  if (fd_ >= 0) ::close(fd_);
}

void StaticServer::ServeUntilSignal() {
  // Connection threads only read the config, which outlives them: it is shared and kept alive here.
  auto config = std::make_shared<const ServerConfig>(config_);
  while (g_stop == 0) {
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, 200);
    if (ready <= 0) continue;  // timeout, or EINTR from the signal
    const int client = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (client < 0) continue;
    std::thread([config, client] {
      HandleConnection(*config, client);
      ::shutdown(client, SHUT_WR);
      ::close(client);
    }).detach();
  }
  ::close(fd_);
  fd_ = -1;
}

}  // namespace si::cli
