// Headless Chromium driven through chromedriver's WebDriver protocol (W3C), both from Debian (chromium,
// chromium-driver): the browser build's tests and `cglab bench web` open the site in it, run the page's
// functions, move its mouse, drop files on it and read its console. WebGL2 comes from SwiftShader, Chromium's
// software renderer, as on a machine without a GPU.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cglab {

class Process;

struct BrowserOptions {
  int width = 1280, height = 720;  // the window's size in CSS pixels
  std::vector<std::string> extraArgs{};
  int pixelRatio = 1;  // device pixels per CSS pixel (2: a Retina display's)
};

class Browser {
 public:
  // Starts chromedriver on a free loopback port and a headless Chromium session through it. Throws
  // InputError naming the package for a missing chromium or chromedriver, std::runtime_error when they fail.
  explicit Browser(const BrowserOptions& options = {});
  ~Browser();  // ends the session (Chromium quits), then chromedriver
  Browser(const Browser&) = delete;
  Browser& operator=(const Browser&) = delete;

  void open(const std::string& url);  // and waits for the page's load event
  // The script run in the page as a function body (`return ...;`), its arguments `args`; its result as JSON
  nlohmann::json run(const std::string& script, const nlohmann::json& args = nlohmann::json::array());
  // The same for a script that calls `done(result)` (its last argument) when it is done
  nlohmann::json runAsync(const std::string& script, const nlohmann::json& args = nlohmann::json::array());
  // Waits until the JavaScript expression `ready` is true in the page, polled every 20 ms; false after timeoutS
  bool waitFor(const std::string& ready, double timeoutS = 120);
  // W3C pointer actions of the mouse ({"type": "pointerMove", "x": ..., "y": ...}, pointerDown, pointerUp, pause)
  void mouse(const nlohmann::json& steps);
  // W3C input sources, each {"type": "pointer", "id": ..., "parameters": ..., "actions": [...]}, played together
  void actions(const nlohmann::json& sources);
  // A permission the page would ask the user for ("clipboard-read"), granted (W3C Permissions, set)
  void grant(const std::string& permission);
  // What the console showed since the last call: "LEVEL message" a line (SEVERE, WARNING, INFO)
  std::vector<std::string> console();

 private:
  nlohmann::json command(const std::string& method, const std::string& path, const nlohmann::json& body = nullptr);
  std::unique_ptr<Process> driver_;
  int port_ = 0;
  std::string session_;
};

// A request over HTTP/1.1 to 127.0.0.1:port (Connection: close): the status and the body. Throws
// std::runtime_error when nothing answers within timeoutS.
struct HttpAnswer {
  int status = 0;
  std::string body;
};
HttpAnswer httpRequest(int port, const std::string& method, const std::string& path, const std::string& body = "",
                       double timeoutS = 300);

}  // namespace cglab
