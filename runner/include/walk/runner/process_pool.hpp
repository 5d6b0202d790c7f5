#pragma once
/// \file
/// Child processes, at most `jobs` at a time: fork and exec of a program with its standard
/// output and error sent to a log file. POSIX only.
///
/// The pool ends only the processes it started, by their process id: terminateAll() sends
/// SIGTERM to each running child and waits for it; the destructor does the same.

#include <string>
#include <sys/types.h>
#include <vector>

namespace walk::runner {

class ProcessPool {
 public:
  /// A finished child.
  struct Exit {
    pid_t pid = -1;
    int exit_code = -1;  ///< exit status, -1 if it ended by a signal
    int signal = 0;      ///< the signal that ended it, 0 if it exited
  };

  /// jobs >= 1 processes at a time.
  explicit ProcessPool(int jobs);
  ~ProcessPool();
  ProcessPool(const ProcessPool&) = delete;
  ProcessPool& operator=(const ProcessPool&) = delete;

  int jobs() const { return jobs_; }
  int running() const { return static_cast<int>(children_.size()); }
  bool full() const { return running() >= jobs_; }

  /// Starts argv[0] (a path, not looked up in PATH) with `argv`, stdout and stderr appended to
  /// `log_path` (created). walk::Error when the pool is full, the log cannot be opened or fork
  /// fails; a program that cannot be executed exits 127 with the reason in its log.
  pid_t start(const std::vector<std::string>& argv, const std::string& log_path);
  /// Waits for one of the running children to end; walk::Error if none is running.
  Exit waitAny();
  /// SIGTERM to every running child, then waits for them.
  void terminateAll();

 private:
  int jobs_;
  std::vector<pid_t> children_;
};

}  // namespace walk::runner
