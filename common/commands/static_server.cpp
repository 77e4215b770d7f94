#include "common/commands/static_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <vector>

#include "common/i18n/text.h"

namespace fs = std::filesystem;

namespace cglab {

namespace {

void sendAll(int socket, const char* data, size_t size) {
  while (size > 0) {
    const ssize_t sent = ::send(socket, data, size, MSG_NOSIGNAL);
    if (sent <= 0) return;  // the browser went away: nothing to tell
    data += sent, size -= size_t(sent);
  }
}

void respond(int socket, int code, const char* reason, const std::string& type, const std::string& body, bool head) {
  const std::string header = "HTTP/1.1 " + std::to_string(code) + " " + reason + "\r\nContent-Type: " + type +
                             "\r\nContent-Length: " + std::to_string(body.size()) +
                             "\r\nCache-Control: no-cache\r\nConnection: close\r\n\r\n";
  sendAll(socket, header.data(), header.size());
  if (!head) sendAll(socket, body.data(), body.size());
}

int hex(char c) { return std::isxdigit(static_cast<unsigned char>(c)) ? std::stoi(std::string(1, c), nullptr, 16) : -1; }

// The request's path without its query, percent-decoded; "" for one that is no path or climbs out (..)
std::string localPath(const std::string& target) {
  std::string path;
  const std::string raw = target.substr(0, target.find_first_of("?#"));
  for (size_t k = 0; k < raw.size(); ++k) {
    if (raw[k] == '%' && k + 2 < raw.size() && hex(raw[k + 1]) >= 0 && hex(raw[k + 2]) >= 0)
      path += char(hex(raw[k + 1]) * 16 + hex(raw[k + 2])), k += 2;
    else path += raw[k];
  }
  if (path.empty() || path[0] != '/' || path.find('\0') != std::string::npos) return "";
  for (const auto& part : fs::path(path))
    if (part == "..") return "";
  return path.back() == '/' ? path + "index.html" : path;
}

}  // namespace

const char* contentType(const std::string& path) {
  static const std::map<std::string, const char*> kTypes = {
      {".html", "text/html; charset=utf-8"}, {".js", "text/javascript; charset=utf-8"}, {".wasm", "application/wasm"},
      {".data", "application/octet-stream"}, {".json", "application/json"}, {".css", "text/css"},
      {".png", "image/png"}, {".jpg", "image/jpeg"}, {".svg", "image/svg+xml"}, {".pdf", "application/pdf"},
      {".txt", "text/plain; charset=utf-8"}};
  const auto t = kTypes.find(fs::path(path).extension().string());
  return t == kTypes.end() ? "application/octet-stream" : t->second;
}

StaticServer::StaticServer(std::string root, int port) : root_(std::move(root)) {
  listening_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const int yes = 1;
  ::setsockopt(listening_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in a{};
  a.sin_family = AF_INET, a.sin_port = htons(uint16_t(port)), a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t size = sizeof a;
  if (listening_ < 0 || ::bind(listening_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(listening_, 64) != 0 ||
      ::getsockname(listening_, reinterpret_cast<sockaddr*>(&a), &size) != 0) {
    const std::string why = std::strerror(errno);
    if (listening_ >= 0) ::close(listening_);
    throw std::runtime_error(trf("cannot serve on 127.0.0.1:%d (%s); give another port", port, why.c_str()));
  }
  port_ = ntohs(a.sin_port);
}

StaticServer::~StaticServer() {
  stop();
  if (thread_.joinable()) thread_.join();
  while (answering_ > 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::close(listening_);
}

std::string StaticServer::url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/"; }

void StaticServer::start() { thread_ = std::thread([this] { serve(); }); }
void StaticServer::stop() { stopping_ = true; }

void StaticServer::serve() {
  while (!stopping_) {
    pollfd p{listening_, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;  // every 0.1 s: stopped?
    const int connection = ::accept4(listening_, nullptr, nullptr, SOCK_CLOEXEC);
    if (connection < 0) continue;
    // a thread a connection: a browser keeps idle connections open, which must not hold up the others
    ++answering_;
    std::thread([this, connection] {
      answer(connection);
      ::close(connection);
      --answering_;
    }).detach();
  }
}

void StaticServer::answer(int connection) const {
  std::string request;
  char buffer[4096];
  while (request.find("\r\n\r\n") == std::string::npos && request.size() < 16384) {
    pollfd p{connection, POLLIN, 0};
    if (::poll(&p, 1, 10000) <= 0) return;  // an idle connection, closed after 10 s
    const ssize_t got = ::recv(connection, buffer, sizeof buffer, 0);
    if (got <= 0) return;
    request.append(buffer, size_t(got));
  }
  const size_t space = request.find(' '), second = request.find(' ', space + 1);
  const std::string method = request.substr(0, space);
  const std::string path = space == std::string::npos || second == std::string::npos ? "" : localPath(request.substr(space + 1, second - space - 1));
  const bool head = method == "HEAD";
  if (method != "GET" && !head) return respond(connection, 405, "Method Not Allowed", "text/plain", "GET or HEAD\n", false);
  const fs::path file = fs::path(root_) / path.substr(path.empty() ? 0 : 1);
  std::error_code error;
  if (path.empty() || !fs::is_regular_file(file, error))
    return respond(connection, 404, "Not Found", "text/plain", "not found: " + path + "\n", head);
  std::ifstream in(file, std::ios::binary);
  const std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  respond(connection, 200, "OK", contentType(file.string()), body, head);
}

}  // namespace cglab
