// The control channel's socket side: a non-blocking Unix domain stream socket.
#include <libero/control.hpp>

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>

namespace libero {

namespace {

bool address(const std::string& path, sockaddr_un& addr, std::string& error) {
  std::memset(&addr, 0, sizeof addr);
  addr.sun_family = AF_UNIX;
  if (path.size() >= sizeof addr.sun_path) {
    error = "socket path too long (" + std::to_string(path.size()) + " bytes, at most " +
            std::to_string(sizeof addr.sun_path - 1) + "): " + path;
    return false;
  }
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  return true;
}

}  // namespace

ControlServer::~ControlServer() { close(); }

std::string ControlServer::defaultPath() {
  if (const char* dir = std::getenv("XDG_RUNTIME_DIR"); dir && *dir)
    return std::string(dir) + "/libero.sock";
  // The user's, not the process's: `libero ctl` must find the match's.
  return "/tmp/libero-" + std::to_string(::getuid()) + ".sock";
}

namespace {
// Whether a server answers at `addr`: the socket file of a run that ended refuses.
bool answers(const sockaddr_un& addr) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return false;
  const bool live = ::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0;
  ::close(fd);
  return live;
}
}  // namespace

bool ControlServer::open(const std::string& path, std::string& error) {
  close();
  sockaddr_un addr;
  if (!address(path, addr, error)) return false;
  int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    error = std::string("socket: ") + std::strerror(errno);
    return false;
  }
  // Another match on the same socket (the default one is per user) is not taken over: its
  // commands would come here, and its end would remove this one's socket.
  if (answers(addr)) {
    error = "another process listens on " + path + " (a running match?); choose another socket";
    ::close(fd);
    return false;
  }
  ::unlink(path.c_str());  // a stale socket of an earlier run
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(fd, 4) != 0) {
    error = "cannot listen on " + path + ": " + std::strerror(errno);
    ::close(fd);
    return false;
  }
  struct stat made {};
  if (::stat(path.c_str(), &made) == 0) device_ = made.st_dev, inode_ = made.st_ino;
  listen_ = fd;
  path_ = path;
  return true;
}

void ControlServer::close() {
  for (auto& c : clients_) ::close(c.fd);
  clients_.clear();
  if (listen_ >= 0) {
    ::close(listen_);
    // Only the file this server made: another may have replaced it since.
    struct stat now {};
    if (::stat(path_.c_str(), &now) == 0 && now.st_dev == device_ && now.st_ino == inode_)
      ::unlink(path_.c_str());
  }
  listen_ = -1;
}

void ControlServer::poll(const std::function<std::string(const std::string&)>& handle) {
  if (listen_ < 0) return;
  for (;;) {
    int fd = ::accept4(listen_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) break;
    clients_.push_back({fd, {}});
  }
  for (auto& c : clients_) {
    char buf[512];
    for (;;) {
      ssize_t n = ::recv(c.fd, buf, sizeof buf, 0);
      if (n > 0) {
        c.buffer.append(buf, static_cast<std::size_t>(n));
        if (c.buffer.size() > 65536)
          n = 0;  // a client that never ends a line: drop it
        else
          continue;
      }
      if (n == 0) {
        ::close(c.fd);
        c.fd = -1;
      }
      break;
    }
    std::size_t nl;
    while (c.fd >= 0 && (nl = c.buffer.find('\n')) != std::string::npos) {
      std::string line = c.buffer.substr(0, nl);
      c.buffer.erase(0, nl + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      std::string reply = handle(line) + "\n";
      // Replies are short; a client that does not read them loses them.
      (void)!::send(c.fd, reply.data(), reply.size(), MSG_NOSIGNAL);
    }
  }
  std::erase_if(clients_, [](const Client& c) { return c.fd < 0; });
}

bool controlRequest(const std::string& path, const std::string& line, std::string& reply,
                    std::string& error, int timeoutMs) {
  sockaddr_un addr;
  if (!address(path, addr, error)) return false;
  int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0 || ::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    error = "cannot connect to " + path + ": " + std::strerror(errno) +
            " (is `libero match --control` running?)";
    if (fd >= 0) ::close(fd);
    return false;
  }
  std::string out = line + "\n";
  (void)!::send(fd, out.data(), out.size(), MSG_NOSIGNAL);
  reply.clear();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
  for (;;) {
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    pollfd p{fd, POLLIN, 0};
    if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count())) <= 0) {
      error = "no reply from " + path + " within " + std::to_string(timeoutMs) + " ms";
      ::close(fd);
      return false;
    }
    char buf[512];
    ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) break;
    reply.append(buf, static_cast<std::size_t>(n));
    if (auto nl = reply.find('\n'); nl != std::string::npos) {
      reply.resize(nl);
      ::close(fd);
      return true;
    }
  }
  ::close(fd);
  error = "connection closed by " + path + " before a reply";
  return false;
}

}  // namespace libero
