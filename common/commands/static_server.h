// A static file server on the loopback address, for the browser's site: `cglab web --serve`, the site's tests
// and `cglab bench web`. GET and HEAD of the files under one folder, each with the type a browser needs
// (application/wasm, which WebAssembly's streaming compilation insists on), never cached, nothing above the
// folder; every other request is refused.
#pragma once

#include <atomic>
#include <string>
#include <thread>

namespace cglab {

class StaticServer {
 public:
  // Listens on 127.0.0.1:port (0: a free port). Throws std::runtime_error when it cannot.
  explicit StaticServer(std::string root, int port = 0);
  ~StaticServer();  // stops serving, waits for the requests being answered
  StaticServer(const StaticServer&) = delete;
  StaticServer& operator=(const StaticServer&) = delete;
  int port() const { return port_; }
  std::string url() const;  // "http://127.0.0.1:PORT/"
  void serve();             // answers requests in this thread until stop()
  void start();             // serve() in a thread of its own
  void stop();

 private:
  void answer(int connection) const;
  std::string root_;
  int listening_ = -1, port_ = 0;
  std::atomic<bool> stopping_{false};
  std::atomic<int> answering_{0};
  std::thread thread_;
};

// The Content-Type of a file served, by its extension.
const char* contentType(const std::string& path);

}  // namespace cglab
