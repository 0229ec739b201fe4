#pragma once
// A child process for multi-process tests: started with posix_spawn, its stdout read line by
// line through a pipe, killed when the object goes out of scope. Every wait is bounded.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace superion::testing {

class ChildProcess {
 public:
  // with_stdin: the child's stdin is a pipe that write_stdin() feeds (else it inherits ours).
  explicit ChildProcess(std::vector<std::string> args, bool with_stdin = false) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
    int in[2] = {-1, -1};
    if (with_stdin && pipe(in) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    if (with_stdin) {
      posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
      posix_spawn_file_actions_addclose(&actions, in[1]);
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int rc = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(fds[1]);
    out_ = fds[0];
    if (with_stdin) {
      close(in[0]);
      in_ = in[1];
    }
    if (rc != 0) {
      close(out_);
      throw std::runtime_error("cannot start " + args[0] + ": " + std::strerror(rc));
    }
  }
  ~ChildProcess() {
    if (!exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    close(out_);
    if (in_ >= 0) close(in_);
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Reads stdout until a line containing text appears; returns that line, or nothing on timeout
  // or end of output.
  std::optional<std::string> wait_for_line(const std::string& text, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      const auto nl = buffer_.find('\n');
      if (nl != std::string::npos) {
        std::string line = buffer_.substr(0, nl);
        buffer_.erase(0, nl + 1);
        output_ += line + "\n";
        if (line.find(text) != std::string::npos) return line;
        continue;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return std::nullopt;
      pollfd p{out_, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left.count())) <= 0) return std::nullopt;
      char buf[4096];
      const ssize_t n = read(out_, buf, sizeof buf);
      if (n <= 0) return std::nullopt;
      buffer_.append(buf, static_cast<std::size_t>(n));
    }
  }

  // Waits for the exit; returns the exit code (128 + signal when killed), nothing on timeout.
  std::optional<int> wait_exit(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      // Not a busy loop: the child's exit is not a DDS event; 20 ms steps bound the wait.
      usleep(20000);
    }
    return std::nullopt;
  }

  // Whether a line already read (by an earlier wait_for_line, which skips the lines it does not
  // want) contained text. A one-off line can go by while a test waits for another one.
  [[nodiscard]] bool has_read(const std::string& text) const { return output_.find(text) != std::string::npos; }

  // Everything read so far (for failure messages).
  std::string output() {
    char buf[4096];
    fcntl(out_, F_SETFL, O_NONBLOCK);
    ssize_t n = 0;
    while ((n = read(out_, buf, sizeof buf)) > 0) buffer_.append(buf, static_cast<std::size_t>(n));
    return output_ + buffer_;
  }

  [[nodiscard]] pid_t pid() const { return pid_; }

  // Writes text to the child's stdin (constructed with_stdin); false when it cannot.
  bool write_stdin(const std::string& text) {
    if (in_ < 0) return false;
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t n = ::write(in_, text.data() + done, text.size() - done);
      if (n <= 0) return false;
      done += static_cast<std::size_t>(n);
    }
    return true;
  }

 private:
  pid_t pid_ = 0;
  int out_ = -1;
  int in_ = -1;
  bool exited_ = false;
  std::string buffer_;
  std::string output_;
};

}  // namespace superion::testing
