#include "walk/runner/process_pool.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "walk/core/error.hpp"

namespace walk::runner {

ProcessPool::ProcessPool(int jobs) : jobs_(jobs) {
  if (jobs < 1) throw Error("process pool: expected at least 1 job, got " + std::to_string(jobs));
}

ProcessPool::~ProcessPool() { terminateAll(); }

pid_t ProcessPool::start(const std::vector<std::string>& argv, const std::string& log_path) {
  if (full()) throw Error("process pool: all " + std::to_string(jobs_) + " slots are busy");
  if (argv.empty()) throw Error("process pool: empty command");
  // Everything the child needs is prepared before fork: it only calls dup2, execv, write and
  // _exit.
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw Error("cannot open run log '" + log_path + "': " + std::strerror(errno));
  }
  const std::string exec_failed = "cannot execute " + argv[0] + "\n";
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int err = errno;
    ::close(fd);
    throw Error(std::string("fork failed: ") + std::strerror(err));
  }
  if (pid == 0) {
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    const int in = ::open("/dev/null", O_RDONLY);
    if (in >= 0) ::dup2(in, STDIN_FILENO);
    ::execv(args[0], args.data());
    const ssize_t written = ::write(STDERR_FILENO, exec_failed.data(), exec_failed.size());
    (void)written;
    ::_exit(127);
  }
  ::close(fd);
  children_.push_back(pid);
  return pid;
}

ProcessPool::Exit ProcessPool::waitAny() {
  if (children_.empty()) throw Error("process pool: no process is running");
  // Polls our own children only (waitpid(-1) would reap the processes of other code).
  while (true) {
    for (auto it = children_.begin(); it != children_.end(); ++it) {
      int status = 0;
      const pid_t r = ::waitpid(*it, &status, WNOHANG);
      if (r == 0 || (r < 0 && errno == EINTR)) continue;
      Exit e;
      e.pid = *it;
      children_.erase(it);
      if (r < 0) throw Error(std::string("waitpid failed: ") + std::strerror(errno));
      if (WIFEXITED(status)) {
        e.exit_code = WEXITSTATUS(status);
      } else if (WIFSIGNALED(status)) {
        e.signal = WTERMSIG(status);
      }
      return e;
    }
    ::usleep(5000);
  }
}

void ProcessPool::terminateAll() {
  for (const pid_t pid : children_) ::kill(pid, SIGTERM);
  for (const pid_t pid : children_) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  children_.clear();
}

}  // namespace walk::runner
