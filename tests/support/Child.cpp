// SPDX-License-Identifier: GPL-3.0-or-later
#include "tests/support/Child.h"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace btsynth::support {

namespace {

using Clock = std::chrono::steady_clock;

// argv and envp are built before fork: the child may only exec.
struct ExecArgs {
  std::vector<std::string> store;
  std::vector<char*> argv;
  ExecArgs(const std::string& binary, const std::vector<std::string>& args) {
    store.push_back(binary);
    store.insert(store.end(), args.begin(), args.end());
    for (auto& a : store) argv.push_back(a.data());
    argv.push_back(nullptr);
  }
};

int msLeft(Clock::time_point deadline) {
  auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left > 0 ? int(left) : 0;
}

}  // namespace

ChildResult runChild(const std::string& binary, const std::vector<std::string>& args,
                     const std::string& dir, int timeoutMs) {
  ChildResult r;
  ExecArgs ea(binary, args);
  int outPipe[2], errPipe[2];
  if (pipe(outPipe) != 0 || pipe(errPipe) != 0) return r;
  const pid_t pid = fork();
  if (pid == 0) {
    int devnull = open("/dev/null", O_RDONLY);
    dup2(devnull, 0);
    dup2(outPipe[1], 1);
    dup2(errPipe[1], 2);
    close(outPipe[0]);
    close(errPipe[0]);
    if (!dir.empty() && chdir(dir.c_str()) != 0) _exit(126);
    execv(binary.c_str(), ea.argv.data());
    _exit(127);
  }
  close(outPipe[1]);
  close(errPipe[1]);
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeoutMs);
  pollfd fds[2] = {{outPipe[0], POLLIN, 0}, {errPipe[0], POLLIN, 0}};
  int open = 2;
  while (open > 0) {
    if (poll(fds, 2, msLeft(deadline)) <= 0) {
      r.timedOut = true;
      kill(pid, SIGKILL);
      break;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP))) continue;
      char buf[65536];
      ssize_t n = read(fds[i].fd, buf, sizeof buf);
      if (n <= 0) {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open;
      } else {
        (i == 0 ? r.out : r.err).append(buf, size_t(n));
      }
    }
  }
  for (auto& f : fds)
    if (f.fd >= 0) close(f.fd);
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status) && !r.timedOut) r.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

BackgroundChild::BackgroundChild(const std::string& binary, const std::vector<std::string>& args) {
  ExecArgs ea(binary, args);
  pid_ = fork();
  if (pid_ == 0) {
    int devnull = open("/dev/null", O_RDWR);
    dup2(devnull, 0);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execv(binary.c_str(), ea.argv.data());
    _exit(127);
  }
}

BackgroundChild::~BackgroundChild() {
  if (pid_ > 0 && !reaped_) killAndWait(SIGKILL);
}

int BackgroundChild::killAndWait(int sig) {
  if (pid_ <= 0 || reaped_) return 0;
  kill(pid_, sig);
  int status = 0;
  waitpid(pid_, &status, 0);
  reaped_ = true;
  return WIFSIGNALED(status) ? WTERMSIG(status) : 0;
}

PtyChild::PtyChild(const std::string& binary, const std::vector<std::string>& args,
                   const std::vector<std::string>& env) {
  ExecArgs ea(binary, args);
  std::vector<std::string> envStore = env;
  std::vector<char*> envp;
  for (auto& e : envStore) envp.push_back(e.data());
  envp.push_back(nullptr);
  winsize ws{};
  ws.ws_row = 24;
  ws.ws_col = 200;
  pid_ = forkpty(&master_, nullptr, nullptr, &ws);
  if (pid_ == 0) {
    execve(binary.c_str(), ea.argv.data(), envp.data());
    _exit(127);
  }
}

PtyChild::~PtyChild() {
  if (pid_ > 0 && !exited_) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
  if (master_ >= 0) close(master_);
}

bool PtyChild::send(std::string_view keys) {
  return write(master_, keys.data(), keys.size()) == static_cast<ssize_t>(keys.size());
}

bool PtyChild::expect(std::string_view needle, int timeoutMs) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeoutMs);
  for (;;) {
    const size_t at = out_.find(needle, pos_);
    if (at != std::string::npos) {
      pos_ = at + needle.size();
      return true;
    }
    const int left = msLeft(deadline);
    if (left <= 0 || !readSome(left)) return false;
  }
}

int PtyChild::wait(int timeoutMs) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeoutMs);
  while (Clock::now() < deadline) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      exited_ = true;
      return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    readSome(20);   // keep draining, so the child never blocks on output
  }
  return -1;
}

bool PtyChild::readSome(int timeoutMs) {
  pollfd p{master_, POLLIN, 0};
  if (poll(&p, 1, timeoutMs) <= 0) return false;
  char buf[4096];
  const ssize_t n = read(master_, buf, sizeof buf);
  if (n <= 0) {   // EIO: the slave side is closed
    std::this_thread::sleep_for(std::chrono::milliseconds(timeoutMs > 20 ? 20 : timeoutMs));
    return false;
  }
  out_.append(buf, static_cast<size_t>(n));
  return true;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TempDir::TempDir() {
  char tmpl[] = "/tmp/btsynth-test-XXXXXX";
  if (mkdtemp(tmpl)) path_ = tmpl;
}

TempDir::~TempDir() {
  std::error_code ec;
  if (!path_.empty()) std::filesystem::remove_all(path_, ec);
}

std::string TempDir::write(const std::string& name, std::string_view text) const {
  const std::string p = file(name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

}  // namespace btsynth::support
