// SPDX-License-Identifier: Apache-2.0
#include "app/bench/child_process.h"

#include <fcntl.h>
#include <signal.h>  // NOLINT(modernize-deprecated-headers): POSIX kill(), not only C's
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <thread>

#include "common/render/stats.h"
#include "common/util/error.h"

extern char** environ;

namespace rvr {

ChildResult run_child(const std::vector<std::string>& argv, const std::string& log_path,
                      double timeout_seconds, const std::function<void(double)>& while_waiting) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addclose(&files, STDIN_FILENO);
  pid_t pid = 0;
  const int64_t start = monotonic_ns();
  const int error = posix_spawn(&pid, args[0], &files, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (error != 0)
    throw_input_error(argv[0], 0, std::string("cannot start: ") + std::strerror(error));

  ChildResult result;
  int status = 0;
  rusage usage{};
  double next_call = 0.0;
  for (;;) {
    const pid_t done = wait4(pid, &status, WNOHANG, &usage);
    const double elapsed = double(monotonic_ns() - start) * 1e-9;
    if (done == pid) {
      result.wall_seconds = elapsed;
      break;
    }
    if (done < 0 && errno != EINTR)
      throw_input_error(std::string("wait4: ") + std::strerror(errno));
    if (!result.timed_out && elapsed > timeout_seconds) {
      result.timed_out = true;
      kill(pid, SIGKILL);
    }
    if (while_waiting && elapsed >= next_call) {
      while_waiting(elapsed);
      next_call = elapsed + 0.2;
    }
    // Short sleeps: a child of a few milliseconds is not charged much waiting.
    std::this_thread::sleep_for(std::chrono::milliseconds(elapsed < 0.1 ? 1 : 20));
  }
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  auto seconds = [](const timeval& t) { return double(t.tv_sec) + double(t.tv_usec) * 1e-6; };
  result.cpu_seconds = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  return result;
}

std::string this_executable() {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw_input_error("cannot find this program's path in /proc/self/exe");
  return p.string();
}

}  // namespace rvr
