#include "view_command.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>

#include "exit_codes.h"
#include "static_server.h"

#ifndef SI_VIEWER_DIST_DIR
#define SI_VIEWER_DIST_DIR ""
#endif

namespace si::cli {
namespace {

struct ViewArgs {
  std::string run_dir;
  int port = 8080;
};

// The built viewer: $SWARM_INSPECT_VIEWER_DIR if set, else viewer/dist of the source tree this binary
// was built from (a compile-time path).
std::filesystem::path ViewerDir() {
  if (const char* dir = std::getenv("SWARM_INSPECT_VIEWER_DIR"); dir != nullptr && *dir != '\0') return dir;
  return SI_VIEWER_DIST_DIR;
}

int View(const ViewArgs& args) {
  std::error_code ec;
  const std::filesystem::path run(args.run_dir);
  if (!std::filesystem::is_directory(run, ec)) return Fail("RUN_DIR " + args.run_dir + ": not a folder");
  if (!std::filesystem::is_regular_file(run / "mission.replay", ec)) {
    return Fail("RUN_DIR " + args.run_dir + ": no mission.replay in it (make one with swarm-inspect run --out DIR)");
  }
  const std::filesystem::path viewer = ViewerDir();
  if (!std::filesystem::is_regular_file(viewer / "index.html", ec)) {
    return Fail("the web viewer is not built: " + (viewer / "index.html").string() +
                " is missing (run make build, or set SWARM_INSPECT_VIEWER_DIR to a built viewer/dist)");
  }
  ServerConfig config;
  config.viewer_dir = viewer;
  config.run_dir = run;
  config.run_files = {"mission.replay", "result.json", "timeline.csv", "report.html"};
  config.port = static_cast<std::uint16_t>(args.port);
  auto server = StaticServer::Listen(config);
  if (!server) return Fail(server.error().message);
  std::cout << "viewer for " << args.run_dir << " at http://127.0.0.1:" << server->port() << "/  (Ctrl-C to stop)"
            << std::endl;
  server->ServeUntilSignal();
  std::cout << "stopped" << std::endl;
  return kExitOk;
}

}  // namespace

void AddViewCommand(CLI::App& app, std::function<int()>& action) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* view = app.add_subcommand("view", "serve the web replay viewer for a run folder on 127.0.0.1");
  view->add_option("RUN_DIR", args->run_dir, "a folder written by swarm-inspect run --out")->required();
  view->add_option("--port", args->port, "TCP port on 127.0.0.1 (0: pick a free one)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  view->callback([&action, args] { action = [args] { return View(*args); }; });
}

}  // namespace si::cli
