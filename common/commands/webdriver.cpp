#include "common/commands/webdriver.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "common/i18n/text.h"
#include "common/os/process.h"
#include "common/params/params.h"

namespace cglab {

namespace {

constexpr const char* kChromium = "/usr/bin/chromium";
constexpr const char* kChromedriver = "/usr/bin/chromedriver";

int connectLoopback(int port) {
  const int s = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET, a.sin_port = htons(uint16_t(port)), a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (s >= 0 && ::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) return s;
  if (s >= 0) ::close(s);
  return -1;
}

// A port no one listens on now (the kernel's choice for port 0), for chromedriver, which cannot pick its own
int freePort() {
  const int s = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET, a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t size = sizeof a;
  if (s < 0 || ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &size) != 0)
    throw std::runtime_error(tr("no free loopback port for chromedriver"));
  ::close(s);
  return ntohs(a.sin_port);
}

std::string dechunk(const std::string& body) {
  std::string out;
  for (size_t at = 0; at < body.size();) {
    const size_t eol = body.find("\r\n", at);
    if (eol == std::string::npos) break;
    const size_t size = std::stoul(body.substr(at, eol - at), nullptr, 16);
    if (size == 0) break;
    out += body.substr(eol + 2, size);
    at = eol + 2 + size + 2;
  }
  return out;
}

// The whole answer is in: its head, and as many bytes of body as Content-Length says, or the last chunk
bool complete(const std::string& answer) {
  const size_t head = answer.find("\r\n\r\n");
  if (head == std::string::npos) return false;
  std::string header = answer.substr(0, head);
  for (char& c : header) c = char(std::tolower(static_cast<unsigned char>(c)));
  const size_t length = header.find("content-length:");
  if (length != std::string::npos) return answer.size() - head - 4 >= std::stoul(header.substr(length + 15));
  if (header.find("transfer-encoding: chunked") != std::string::npos) return answer.find("\r\n0\r\n\r\n", head) != std::string::npos;
  return false;  // to the end of the connection
}

}  // namespace

HttpAnswer httpRequest(int port, const std::string& method, const std::string& path, const std::string& body, double timeoutS) {
  const int s = connectLoopback(port);
  if (s < 0) throw std::runtime_error(trf("nothing answers on 127.0.0.1:%d", port));
  const std::string request = method + " " + path + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                              "\r\nContent-Type: application/json; charset=utf-8\r\nContent-Length: " +
                              std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" + body;
  for (size_t sent = 0; sent < request.size();) {
    const ssize_t n = ::send(s, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;
    sent += size_t(n);
  }
  std::string answer;
  char buffer[65536];
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutS);
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd p{s, POLLIN, 0};
    if (left.count() <= 0 || ::poll(&p, 1, int(left.count())) <= 0) {
      ::close(s);
      throw std::runtime_error(trf("127.0.0.1:%d did not answer %s %s within %.0f s", port, method.c_str(), path.c_str(), timeoutS));
    }
    const ssize_t n = ::recv(s, buffer, sizeof buffer, 0);
    if (n <= 0) break;
    answer.append(buffer, size_t(n));
    if (complete(answer)) break;  // chromedriver keeps the connection open after its answer
  }
  ::close(s);
  const size_t head = answer.find("\r\n\r\n");
  if (answer.compare(0, 9, "HTTP/1.1 ") != 0 || head == std::string::npos)
    throw std::runtime_error(trf("127.0.0.1:%d answered %s %s with no HTTP response", port, method.c_str(), path.c_str()));
  HttpAnswer a;
  a.status = std::stoi(answer.substr(9, 3));
  a.body = answer.substr(head + 4);
  std::string header = answer.substr(0, head);
  for (char& c : header) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (header.find("transfer-encoding: chunked") != std::string::npos) a.body = dechunk(a.body);
  return a;
}

Browser::Browser(const BrowserOptions& o) {
  for (const char* program : {kChromium, kChromedriver})
    if (::access(program, X_OK) != 0)
      throw InputError(trf("%s is missing: the browser's tests need Debian's chromium and chromium-driver (apt-get install "
                           "chromium chromium-driver; ./cglab installs them)", program));
  port_ = freePort();
  driver_ = std::make_unique<Process>(ProcessSpec{.argv = {kChromedriver, "--port=" + std::to_string(port_)},
                                                  .stdoutFile = "/dev/null", .stderrFile = "/dev/null",
                                                  .dieWithParent = true});
  for (int k = 0; k < 200; ++k) {  // until chromedriver listens, 5 s at most
    if (const int s = connectLoopback(port_); s >= 0) {
      ::close(s);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  std::vector<std::string> args = {"--headless=new", "--no-sandbox", "--disable-gpu-sandbox", "--use-gl=angle",
                                   "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--force-device-scale-factor=" + std::to_string(o.pixelRatio),
                                   "--window-size=" + std::to_string(o.width) + "," + std::to_string(o.height),
                                   "--no-first-run", "--no-default-browser-check", "--disable-extensions"};
  args.insert(args.end(), o.extraArgs.begin(), o.extraArgs.end());
  const nlohmann::json caps = {
      {"capabilities",
       {{"alwaysMatch",
         {{"browserName", "chrome"},
          {"goog:chromeOptions", {{"binary", kChromium}, {"args", args}}},
          {"goog:loggingPrefs", {{"browser", "ALL"}}}}}}}};
  const nlohmann::json answer = command("POST", "/session", caps);
  session_ = answer.value("sessionId", "");
  if (session_.empty()) throw std::runtime_error(tr("chromedriver started no Chromium session"));
  command("POST", "/session/" + session_ + "/timeouts", {{"script", 300000}, {"pageLoad", 300000}});
  // the page's viewport at the size asked for: the window is larger by what its frame takes, measured
  command("POST", "/session/" + session_ + "/window/rect", {{"width", o.width}, {"height", o.height}});
  const nlohmann::json inner = run("return [window.innerWidth, window.innerHeight];");
  command("POST", "/session/" + session_ + "/window/rect",
          {{"width", 2 * o.width - inner[0].get<int>()}, {"height", 2 * o.height - inner[1].get<int>()}});
}

Browser::~Browser() {
  try {
    if (!session_.empty()) command("DELETE", "/session/" + session_);
  } catch (const std::exception&) {  // chromedriver is killed next anyway, and Chromium with it
  }
}

nlohmann::json Browser::command(const std::string& method, const std::string& path, const nlohmann::json& body) {
  const HttpAnswer a = httpRequest(port_, method, path, body.is_null() ? "" : body.dump());
  const nlohmann::json j = nlohmann::json::parse(a.body, nullptr, false);
  if (j.is_discarded()) throw std::runtime_error(trf("chromedriver answered %s %s with no JSON", method.c_str(), path.c_str()));
  const nlohmann::json& value = j.contains("value") ? j["value"] : j;
  if (a.status != 200) {
    const std::string why = value.is_object() ? value.value("message", value.value("error", a.body)) : a.body;
    throw std::runtime_error(trf("WebDriver %s %s: %s", method.c_str(), path.c_str(), why.substr(0, why.find('\n')).c_str()));
  }
  return value;
}

void Browser::open(const std::string& url) { command("POST", "/session/" + session_ + "/url", {{"url", url}}); }

nlohmann::json Browser::run(const std::string& script, const nlohmann::json& args) {
  return command("POST", "/session/" + session_ + "/execute/sync", {{"script", script}, {"args", args}});
}

nlohmann::json Browser::runAsync(const std::string& script, const nlohmann::json& args) {
  return command("POST", "/session/" + session_ + "/execute/async",
                 {{"script", "const done = arguments[arguments.length - 1];\n" + script}, {"args", args}});
}

bool Browser::waitFor(const std::string& ready, double timeoutS) {
  return runAsync("const t0 = performance.now();\n(function wait() {\n  if (" + ready + ") return done(true);\n  if (performance.now() - t0 > " +
                  std::to_string(timeoutS * 1000) + ") return done(false);\n  setTimeout(wait, 20);\n})();")
      .get<bool>();
}

void Browser::mouse(const nlohmann::json& steps) {
  nlohmann::json moves = steps;
  for (auto& a : moves)
    if (a.value("type", "") == "pointerMove") a["origin"] = "viewport", a["duration"] = a.value("duration", 0);
  actions(nlohmann::json::array({{{"type", "pointer"}, {"id", "mouse"}, {"parameters", {{"pointerType", "mouse"}}}, {"actions", moves}}}));
}

void Browser::actions(const nlohmann::json& sources) {
  command("POST", "/session/" + session_ + "/actions", {{"actions", sources}});
  command("DELETE", "/session/" + session_ + "/actions");  // every pointer up again for the next
}

void Browser::grant(const std::string& permission) {
  command("POST", "/session/" + session_ + "/permissions", {{"descriptor", {{"name", permission}}}, {"state", "granted"}});
}

std::vector<std::string> Browser::console() {
  std::vector<std::string> lines;
  for (const auto& e : command("POST", "/session/" + session_ + "/se/log", {{"type", "browser"}}))
    lines.push_back(e.value("level", "") + " " + e.value("message", ""));
  return lines;
}

}  // namespace cglab
