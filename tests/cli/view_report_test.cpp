// report.html after `run --out`, and `swarm-inspect view`: loopback only, the fixed run files, no path
// traversal nor symlink escape, GET and HEAD only, bounded threads, clean exit on SIGTERM and SIGINT,
// one-line errors with exit code 2.

#include <arpa/inet.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_run.h"
#include "test_util.h"

namespace si {
namespace {

using testing::CountLines;
using testing::RunCli;

std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::size_t Count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1)) ++n;
  return n;
}

TEST(ReportTest, RunOutWritesASelfContainedReport) {
  testing::TempDir dir;
  const auto out = dir / "r";
  const auto run =
      RunCli("run --scenario towers --fleet 1E2P --strategy waypoints --time-limit 30 --quiet --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.out;
  ASSERT_TRUE(std::filesystem::exists(out / "report.html"));
  const std::string html = Slurp(out / "report.html");
  const auto result = nlohmann::json::parse(Slurp(out / "result.json"));
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("</html>"), std::string::npos);
  EXPECT_EQ(Count(html, "<svg"), 2u);
  EXPECT_EQ(Count(html, "</svg>"), 2u);
  EXPECT_NE(html.find("<svg id=\"score-plot\""), std::string::npos);
  EXPECT_NE(html.find("<svg id=\"top-down\""), std::string::npos);
  // One trajectory and one table row per vehicle.
  EXPECT_EQ(Count(html, "<polyline class=\"trail\""), 3u);
  for (const auto& v : result["vehicles"]) {
    EXPECT_NE(html.find(v["name"].get<std::string>()), std::string::npos) << v["name"];
  }
  const double score = result["score"].get<double>();
  EXPECT_GT(score, 0.0);
  EXPECT_NE(html.find(fmt::format("<td id=\"score\" data-score=\"{:.17g}\">{:.1f}</td>", score, score)),
            std::string::npos);
  // Self-contained: nothing fetched from anywhere.
  for (const char* banned : {"http://", "https://", "<script", "<link", "@import", "url("}) {
    EXPECT_EQ(html.find(banned), std::string::npos) << banned;
  }
}

// A `swarm-inspect view` child process with its stdout on a pipe.
class ViewProcess {
 public:
  ViewProcess(const std::string& run_dir, const std::string& viewer_dir) {
    int fds[2];
    if (pipe(fds) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(fds[1], 1);
      close(fds[0]);
      close(fds[1]);
      setenv("SWARM_INSPECT_VIEWER_DIR", viewer_dir.c_str(), 1);
      execl(SI_CLI_PATH, SI_CLI_PATH, "view", run_dir.c_str(), "--port", "0", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(fds[1]);
    // The first line names the URL.
    char c = 0;
    while (read(fds[0], &c, 1) == 1 && c != '\n') first_line_ += c;
    close(fds[0]);
    const auto at = first_line_.find("http://127.0.0.1:");
    if (at != std::string::npos) port_ = std::stoi(first_line_.substr(at + 17));
  }
  ~ViewProcess() {
    if (pid_ > 0 && !waited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  ViewProcess(const ViewProcess&) = delete;
  ViewProcess& operator=(const ViewProcess&) = delete;

  [[nodiscard]] int port() const { return port_; }
  [[nodiscard]] pid_t pid() const { return pid_; }
  [[nodiscard]] const std::string& first_line() const { return first_line_; }
  // SIGTERM (or `signal`), then the exit code (-1 if it did not exit normally within 5 s).
  int Terminate(int signal = SIGTERM) {
    kill(pid_, signal);
    for (int i = 0; i < 500; ++i) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        waited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return -1;
  }

 private:
  pid_t pid_ = -1;
  int port_ = 0;
  bool waited_ = false;
  std::string first_line_;
};

// A connected socket to 127.0.0.1:port, or -1.
int Connect(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

// Sends `request` as is and returns all the server answers until it closes the connection.
std::string Exchange(int port, const std::string& request) {
  const int fd = Connect(port);
  if (fd < 0) return "";
  (void)!write(fd, request.data(), request.size());
  std::string response;
  std::array<char, 4096> buffer{};
  ssize_t n = 0;
  while ((n = read(fd, buffer.data(), buffer.size())) > 0) response.append(buffer.data(), static_cast<std::size_t>(n));
  close(fd);
  return response;
}

// A raw HTTP/1.0 request (the target is sent as is, so ".." reaches the server unnormalised).
std::string Request(int port, const std::string& method, const std::string& target) {
  return Exchange(port, method + " " + target + " HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n");
}
std::string Get(int port, const std::string& target) { return Request(port, "GET", target); }

// The local addresses of the TCP sockets listening on `port` (from /proc/net/tcp and tcp6), e.g. "0100007F".
std::vector<std::string> ListeningAddresses(int port) {
  std::vector<std::string> addresses;
  for (const char* table : {"/proc/net/tcp", "/proc/net/tcp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string slot, local, remote, state;
      fields >> slot >> local >> remote >> state;
      const auto colon = local.find(':');
      if (state != "0A" || colon == std::string::npos) continue;  // 0A: LISTEN
      if (std::stoi(local.substr(colon + 1), nullptr, 16) == port) addresses.push_back(local.substr(0, colon));
    }
  }
  return addresses;
}

// A 404 for `target`, with none of `markers` (contents of files that must not be served) in it.
void ExpectRefused(int port, const std::string& target, std::initializer_list<const char*> markers) {
  const std::string response = Get(port, target);
  EXPECT_EQ(response.rfind("HTTP/1.1 404", 0), 0u) << target << "\n" << response;
  for (const char* marker : markers) EXPECT_EQ(response.find(marker), std::string::npos) << target << ": " << marker;
}

TEST(ViewTest, ServesTheViewerAndTheRunOnLoopbackOnly) {
  testing::TempDir dir;
  dir.Write("viewer/index.html", "<!DOCTYPE html><title>viewer</title>");
  dir.Write("viewer/assets/app.js", "console.log(1);");
  dir.Write("run/mission.replay", "REPLAYBYTES");
  dir.Write("run/result.json", "{}");
  dir.Write("run/secret.txt", "SECRET");
  dir.Write("outside.txt", "OUTSIDE");
  ViewProcess view((dir / "run").string(), (dir / "viewer").string());
  ASSERT_GT(view.port(), 0) << view.first_line();
  EXPECT_NE(view.first_line().find(fmt::format("http://127.0.0.1:{}/", view.port())), std::string::npos);

  const auto listening = ListeningAddresses(view.port());
  ASSERT_EQ(listening.size(), 1u);
  EXPECT_EQ(listening[0], "0100007F");  // 127.0.0.1, not 00000000 (0.0.0.0)

  const std::string index = Get(view.port(), "/");
  EXPECT_EQ(index.rfind("HTTP/1.1 200", 0), 0u) << index;
  EXPECT_NE(index.find("<title>viewer</title>"), std::string::npos);
  EXPECT_NE(index.find("text/html"), std::string::npos);
  EXPECT_NE(Get(view.port(), "/assets/app.js?v=1").find("console.log(1);"), std::string::npos);
  EXPECT_NE(Get(view.port(), "/run/mission.replay").find("REPLAYBYTES"), std::string::npos);
  EXPECT_NE(Get(view.port(), "/run/result.json").find("{}"), std::string::npos);
  EXPECT_EQ(Get(view.port(), "/run/timeline.csv").rfind("HTTP/1.1 404", 0), 0u);  // allowed but absent

  for (const char* target :
       {"/run/secret.txt", "/../outside.txt", "/run/../outside.txt", "/assets/../../outside.txt", "/%2e%2e/outside.txt",
        "/%2E%2E%2Foutside.txt", "/run/..%2fsecret.txt", "/..%5coutside.txt", "/../../../../../../etc/passwd",
        "/run/../../outside.txt", "outside.txt", "/.%2e/outside.txt"}) {
    ExpectRefused(view.port(), target, {"OUTSIDE", "SECRET", "root:"});
  }
  EXPECT_EQ(view.Terminate(), 0);
}

TEST(ViewTest, RefusesSymlinksOutOfTheRoots) {
  testing::TempDir dir;
  dir.Write("viewer/index.html", "<!DOCTYPE html><title>viewer</title>");
  dir.Write("viewer/assets/app.js", "console.log(1);");
  dir.Write("run/mission.replay", "REPLAYBYTES");
  dir.Write("outside/secret.txt", "OUTSIDE");
  namespace fs = std::filesystem;
  fs::create_symlink(dir / "outside/secret.txt", dir / "viewer/absolute.txt");  // out of the viewer
  fs::create_symlink("../outside/secret.txt", dir / "viewer/assets/relative.js");
  fs::create_symlink("../outside", dir / "viewer/folder");               // a folder out of the viewer
  fs::create_symlink("../outside/secret.txt", dir / "run/result.json");  // an allowed name, out of the run
  fs::create_symlink("../viewer/index.html", dir / "run/report.html");   // out of the run, into the viewer
  fs::create_symlink("assets/app.js", dir / "viewer/alias.js");          // inside the viewer: served
  fs::create_directories(dir / "links");
  fs::create_directory_symlink(dir / "viewer", dir / "links/viewer");  // a root reached through a symlink
  ViewProcess view((dir / "run").string(), (dir / "links/viewer").string());
  ASSERT_GT(view.port(), 0) << view.first_line();

  EXPECT_EQ(Get(view.port(), "/").rfind("HTTP/1.1 200", 0), 0u);
  EXPECT_NE(Get(view.port(), "/alias.js").find("console.log(1);"), std::string::npos);
  EXPECT_NE(Get(view.port(), "/run/mission.replay").find("REPLAYBYTES"), std::string::npos);
  for (const char* target :
       {"/absolute.txt", "/assets/relative.js", "/folder/secret.txt", "/run/result.json", "/run/report.html"}) {
    ExpectRefused(view.port(), target, {"OUTSIDE", "<title>"});
  }
  EXPECT_EQ(view.Terminate(), 0);
}

TEST(ViewTest, GetAndHeadOnlyWithTheContentTypes) {
  testing::TempDir dir;
  dir.Write("viewer/index.html", "<!DOCTYPE html>");
  dir.Write("viewer/assets/app.js", "console.log(1);");
  dir.Write("viewer/assets/style.css", "body{}");
  dir.Write("run/mission.replay", "REPLAYBYTES");
  dir.Write("run/result.json", "{}");
  dir.Write("run/timeline.csv", "t\n");
  ViewProcess view((dir / "run").string(), (dir / "viewer").string());
  ASSERT_GT(view.port(), 0) << view.first_line();

  const struct {
    const char* target;
    const char* type;
  } files[] = {{"/", "text/html; charset=utf-8"},
               {"/assets/app.js", "text/javascript; charset=utf-8"},
               {"/assets/style.css", "text/css; charset=utf-8"},
               {"/run/mission.replay", "application/octet-stream"},
               {"/run/result.json", "application/json"},
               {"/run/timeline.csv", "text/csv; charset=utf-8"}};
  for (const auto& f : files) {
    const std::string response = Get(view.port(), f.target);
    EXPECT_EQ(response.rfind("HTTP/1.1 200", 0), 0u) << f.target << "\n" << response;
    EXPECT_NE(response.find(std::string("\r\nContent-Type: ") + f.type + "\r\n"), std::string::npos) << response;
    EXPECT_NE(response.find("\r\nCache-Control: no-store\r\n"), std::string::npos) << response;
  }
  // HEAD: the headers of the GET, no body.
  const std::string head = Request(view.port(), "HEAD", "/run/mission.replay");
  EXPECT_EQ(head.rfind("HTTP/1.1 200", 0), 0u) << head;
  EXPECT_NE(head.find("\r\nContent-Length: 11\r\n"), std::string::npos) << head;
  EXPECT_EQ(head.find("\r\n\r\n"), head.size() - 4) << head;
  EXPECT_EQ(Request(view.port(), "HEAD", "/run/secret.txt").rfind("HTTP/1.1 404", 0), 0u);
  // Any other method is refused, whatever the target, and a body sent with it is never served back.
  for (const char* method : {"POST", "PUT", "DELETE", "PATCH", "OPTIONS"}) {
    const std::string response = Request(view.port(), method, "/run/mission.replay");
    EXPECT_EQ(response.rfind("HTTP/1.1 405", 0), 0u) << method << "\n" << response;
    EXPECT_NE(response.find("\r\nAllow: GET, HEAD\r\n"), std::string::npos) << response;
    EXPECT_EQ(response.find("REPLAYBYTES"), std::string::npos) << method;
  }
  const std::string body = "GET /run/mission.replay HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  const std::string post =
      Exchange(view.port(), "POST / HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\nContent-Length: " +
                                std::to_string(body.size()) + "\r\n\r\n" + body);
  EXPECT_EQ(post.rfind("HTTP/1.1 405", 0), 0u) << post;
  EXPECT_EQ(post.find("REPLAYBYTES"), std::string::npos) << post;
  const std::string brew = Request(view.port(), "BREW", "/");
  EXPECT_EQ(brew.rfind("HTTP/1.1 4", 0), 0u) << brew;
  // A page that rebound its own name to 127.0.0.1 gets nothing; our own names (with our port) do.
  const std::string port = std::to_string(view.port());
  const auto with_host = [&](const std::string& host) {
    return Exchange(view.port(), "GET /run/mission.replay HTTP/1.1\r\nHost: " + host + "\r\nConnection: close\r\n\r\n");
  };
  for (const std::string& host :
       std::vector<std::string>{"evil.example:" + port, "evil.example", "127.0.0.1:1", "localhost.evil:" + port}) {
    const std::string response = with_host(host);
    EXPECT_EQ(response.rfind("HTTP/1.1 403", 0), 0u) << host << "\n" << response;
    EXPECT_EQ(response.find("REPLAYBYTES"), std::string::npos) << host;
  }
  for (const std::string& host : {"127.0.0.1:" + port, "localhost:" + port, std::string("localhost")}) {
    EXPECT_NE(with_host(host).find("REPLAYBYTES"), std::string::npos) << host;
  }
  EXPECT_EQ(view.Terminate(), 0);
}

TEST(ViewTest, APortHeldByAnotherViewIsRefused) {
  testing::TempDir dir;
  dir.Write("viewer/index.html", "<!DOCTYPE html>");
  dir.Write("run/mission.replay", "x");
  ViewProcess view((dir / "run").string(), (dir / "viewer").string());
  ASSERT_GT(view.port(), 0) << view.first_line();
  // Two servers never share a port (no SO_REUSEPORT).
  const auto run = RunCli("view " + (dir / "run").string() + " --port " + std::to_string(view.port()),
                          "SWARM_INSPECT_VIEWER_DIR=" + (dir / "viewer").string() + " ");
  EXPECT_EQ(run.exit_code, 2) << run.out;
  EXPECT_EQ(CountLines(run.out), 1) << run.out;
  EXPECT_NE(run.out.find(fmt::format("127.0.0.1:{} is already in use", view.port())), std::string::npos) << run.out;
  EXPECT_EQ(ListeningAddresses(view.port()).size(), 1u);
  EXPECT_EQ(view.Terminate(), 0);
}

// The threads of `pid` (from /proc/PID/task).
int ThreadCount(pid_t pid) {
  const auto tasks = std::filesystem::path("/proc") / std::to_string(pid) / "task";
  return static_cast<int>(std::distance(std::filesystem::directory_iterator(tasks), {}));
}

TEST(ViewTest, ThreadsAreBoundedAndSigintStopsWhileClientsHoldConnections) {
  testing::TempDir dir;
  dir.Write("viewer/index.html", "<!DOCTYPE html><title>viewer</title>");
  dir.Write("run/mission.replay", "x");
  ViewProcess view((dir / "run").string(), (dir / "viewer").string());
  ASSERT_GT(view.port(), 0) << view.first_line();
  // The URL is printed before the request threads start: wait (up to 20 s) until the process has its
  // 8 request threads, the accept loop and main.
  constexpr int kAllThreads = 10;
  for (int i = 0; i < 200 && ThreadCount(view.pid()) < kAllThreads; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_EQ(ThreadCount(view.pid()), kAllThreads);
  // One connection that never finishes its request line, then 40 that say nothing: no thread more.
  std::vector<int> clients{Connect(view.port())};
  (void)!write(clients.back(), "GET / HT", 8);
  for (int i = 0; i < 40; ++i) clients.push_back(Connect(view.port()));
  for (const int fd : clients) EXPECT_GE(fd, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(ThreadCount(view.pid()), kAllThreads);
  // Stopped while they hold their connections, it still exits cleanly.
  EXPECT_EQ(view.Terminate(SIGINT), 0);
  for (const int fd : clients) close(fd);
}

TEST(ViewTest, BadInputIsOneLineAndExitCode2) {
  testing::TempDir dir;
  dir.Write("viewer/index.html", "<!DOCTYPE html>");
  dir.Write("run/mission.replay", "x");
  dir.Write("empty/readme.txt", "x");
  const std::string env = "SWARM_INSPECT_VIEWER_DIR=" + (dir / "viewer").string() + " ";
  // A port that is taken: a listener of our own.
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), 0);
  ASSERT_EQ(listen(fd, 1), 0);
  socklen_t length = sizeof addr;
  getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &length);
  const int taken = ntohs(addr.sin_port);

  struct Case {
    std::string args;
    std::string prefix;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {"view " + (dir / "missing").string(), env, "not a folder"},
      {"view " + (dir / "empty").string(), env, "no mission.replay"},
      {"view", env, "RUN_DIR"},
      {"view " + (dir / "run").string() + " --port 70000", env, "--port"},
      {"view " + (dir / "run").string() + " --port http", env, "--port"},
      {"view " + (dir / "run").string() + " --port " + std::to_string(taken), env, "already in use"},
      {"view " + (dir / "run").string(), "SWARM_INSPECT_VIEWER_DIR=" + (dir / "nothing").string() + " ",
       "viewer is not built"},
  };
  for (const auto& c : cases) {
    const auto run = RunCli(c.args, c.prefix);
    EXPECT_EQ(run.exit_code, 2) << c.args << "\n" << run.out;
    EXPECT_EQ(CountLines(run.out), 1) << c.args << "\n" << run.out;
    EXPECT_NE(run.out.find(c.expect), std::string::npos) << c.args << "\n" << run.out;
  }
  close(fd);
}

}  // namespace
}  // namespace si
