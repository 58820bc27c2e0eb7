// SPDX-License-Identifier: Apache-2.0
#include "common/util/output_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cassert>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <mutex>

#include "common/util/error.h"

namespace rvr {

namespace fs = std::filesystem;

namespace {

// Step 1: the temporaries a signal must remove. A fixed table, because a signal handler may
// neither allocate nor lock: a slot is claimed with a compare-exchange, filled, then marked
// full; the handler reads only full slots and calls only unlink(), signal() and raise().
constexpr int kMaxPending = 256;
constexpr size_t kMaxPathBytes = 4096;
enum SlotState : int { kFree = 0, kFilling = 1, kFull = 2 };
struct PendingSlot {
  std::atomic<int> state{kFree};
  char path[kMaxPathBytes];
};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler reads the states");
PendingSlot g_pending[kMaxPending];

extern "C" void remove_pending_and_reraise(int signal) {
  const int saved_errno = errno;
  for (PendingSlot& slot : g_pending)
    if (slot.state.load(std::memory_order_acquire) == kFull) ::unlink(slot.path);
  errno = saved_errno;
  // The default action now: the process ends by this signal, as it would have without us.
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void install_signal_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int signal : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      if (::sigaction(signal, nullptr, &old) != 0) continue;
      // A handler someone else installed, or an ignored signal (nohup), is theirs to keep.
      if ((old.sa_flags & SA_SIGINFO) || old.sa_handler != SIG_DFL) continue;
      struct sigaction action {};
      action.sa_handler = remove_pending_and_reraise;
      sigemptyset(&action.sa_mask);
      ::sigaction(signal, &action, nullptr);
    }
  });
}

// The slot now holding `path`, or -1 when none is free or the path is too long.
int track(const std::string& path) {
  if (path.size() >= kMaxPathBytes) return -1;
  for (int i = 0; i < kMaxPending; ++i) {
    int expected = kFree;
    if (g_pending[i].state.compare_exchange_strong(expected, kFilling, std::memory_order_acquire)) {
      std::memcpy(g_pending[i].path, path.c_str(), path.size() + 1);
      g_pending[i].state.store(kFull, std::memory_order_release);
      return i;
    }
  }
  return -1;
}

void untrack(int slot) {
  if (slot >= 0) g_pending[slot].state.store(kFree, std::memory_order_release);
}

std::string system_reason(int errno_value) { return std::strerror(errno_value); }

// The file a symbolic link leads to, through every link on the way (relative links from their
// own folder); `path` itself when it is no link.
fs::path through_links(fs::path path) {
  std::error_code ec;
  for (int hop = 0; hop < 40 && fs::is_symlink(fs::symlink_status(path, ec)); ++hop) {
    const fs::path next = fs::read_symlink(path, ec);
    if (ec) break;
    path = next.is_absolute() ? next : path.parent_path() / next;
  }
  return path;
}

// ".NAME.tmp-PID-N" temporaries of `destination` whose process is gone: left by a SIGKILL or
// a crash. One written in the last minute is kept, as its writer may run on another machine
// that shares the folder.
void remove_stale_temporaries(const fs::path& destination) {
  const std::string prefix = "." + destination.filename().string() + ".tmp-";
  const fs::path folder = destination.parent_path().empty() ? "." : destination.parent_path();
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with(prefix)) continue;
    const std::string rest = name.substr(prefix.size());  // "PID-N"
    const size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos) continue;
    pid_t pid = 0;
    try {
      pid = pid_t(std::stol(rest.substr(0, dash)));
    } catch (const std::exception&) {
      continue;
    }
    if (pid <= 0 || pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;
    const auto written = fs::last_write_time(entry.path(), ec);
    if (ec || fs::file_time_type::clock::now() - written < std::chrono::minutes(1)) continue;
    fs::remove(entry.path(), ec);
  }
}

}  // namespace

// Step 2: what can be refused before any work.
void check_output_path(const std::string& target) {
  if (target.empty()) throw_input_error("an output file name is empty");
  const fs::path path(target);
  if (!path.has_filename()) throw_input_error(target, 0, "names a folder, not a file");
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (fs::is_directory(status)) throw_input_error(target, 0, "is a folder, not a file");
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw_input_error(target, 0,
                      "is not a regular file (a device, pipe or socket): outputs are written "
                      "beside their target and then renamed onto it");
  // The nearest folder that exists: the target's own, or the one its folders will be made in.
  fs::path folder = path.parent_path();
  for (;;) {
    const fs::path here = folder.empty() ? fs::path(".") : folder;
    const fs::file_status s = fs::status(here, ec);
    if (fs::exists(s)) {
      if (!fs::is_directory(s))
        throw_input_error(target, 0,
                          "cannot make its folder: " + here.string() + " is not a folder");
      if (::access(here.c_str(), W_OK | X_OK) != 0)
        throw_input_error(target, 0,
                          "cannot write in folder " + here.string() + ": " + system_reason(errno));
      return;
    }
    if (folder.empty() || folder == folder.parent_path())
      throw_input_error(target, 0, "cannot find folder " + here.string() + ": " + ec.message());
    folder = folder.parent_path();
  }
}

void check_output_paths(std::span<const std::string> targets) {
  std::vector<fs::path> seen;
  for (const std::string& target : targets) {
    check_output_path(target);
    const fs::path normal = fs::absolute(target).lexically_normal();
    for (const fs::path& other : seen)
      if (other == normal)
        throw_input_error(target, 0, "is named for two outputs; each would overwrite the other");
    seen.push_back(normal);
  }
}

// Step 3: one output through its temporary.
OutputFile::OutputFile(std::string target) : target_(std::move(target)) {
  // Checked again here, not only before rendering: a rename onto a device would replace it.
  check_output_path(target_);
  const fs::path path(target_);
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  if (ec)
    throw_input_error(target_, 0,
                      "cannot make folder " + path.parent_path().string() + ": " + ec.message());
  const fs::path destination = through_links(path);
  destination_ = destination.string();
  remove_stale_temporaries(destination);
  install_signal_handlers();
  static std::atomic<unsigned> counter{0};
  int fd = -1;
  // A name taken already (a temporary of an earlier process that had this one's id) is
  // skipped for the next.
  for (int attempt = 0; fd < 0 && attempt < 100; ++attempt) {
    temporary_ =
        (destination.parent_path() / ("." + destination.filename().string() + ".tmp-" +
                                      std::to_string(::getpid()) + "-" + std::to_string(counter++)))
            .string();
    // Tracked before it exists, so that no moment has it on disk and unknown to the handler.
    slot_ = track(fs::absolute(temporary_, ec).string());
    if (slot_ < 0)
      throw_input_error(target_, 0,
                        "too many outputs at once, or a path over " +
                            std::to_string(kMaxPathBytes) +
                            " bytes, for the signal handler's table");
    fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) break;
    const int error = errno;
    untrack(slot_);
    slot_ = -1;
    if (error != EEXIST)
      throw_input_error(target_, 0, "cannot create " + temporary_ + ": " + system_reason(error));
  }
  if (fd < 0)
    throw_input_error(target_, 0, "cannot create a temporary beside it: every name is taken");
  created_ = true;
  stream_ = ::fdopen(fd, "wb");
  if (!stream_) {
    const int error = errno;
    ::close(fd);
    fail("cannot open " + temporary_ + ": " + system_reason(error));
  }
}

OutputFile::~OutputFile() {
  if (!committed_) discard();
}

void OutputFile::note_error(int errno_value) {
  if (first_errno_ == 0) first_errno_ = errno_value != 0 ? errno_value : EIO;
}

void OutputFile::write(std::string_view bytes) {
  assert(stream_ && "written after it was closed");
  if (std::fwrite(bytes.data(), 1, bytes.size(), stream_) != bytes.size()) {
    note_error(errno);
    close();  // throws with the reason
  }
}

void OutputFile::close() {
  if (!stream_) return;
  std::FILE* stream = stream_;
  stream_ = nullptr;
  // Each step runs even after an error, so that the descriptor is always released.
  if (std::fflush(stream) != 0) note_error(errno);
  if (std::ferror(stream)) note_error(EIO);
  // Synced before the rename, so that a crash after it finds the new bytes, not an empty file;
  // and some filesystems report a full disk only here.
  // (EINVAL: this filesystem cannot sync, which is no write error.)
  if (::fsync(::fileno(stream)) != 0 && errno != EINVAL) note_error(errno);
  if (std::fclose(stream) != 0) note_error(errno);
  if (first_errno_ != 0) fail("cannot write: " + system_reason(first_errno_));
}

void OutputFile::commit() {
  close();
  if (::rename(temporary_.c_str(), destination_.c_str()) != 0) {
    const int error = errno;
    fail("cannot rename " + temporary_ + " onto it: " + system_reason(error));
  }
  committed_ = true;
  untrack(slot_);
  slot_ = -1;
}

void OutputFile::fail(std::string_view reason) {
  discard();
  throw_input_error(target_, 0, reason);
}

void OutputFile::discard() noexcept {
  if (stream_) std::fclose(stream_);
  stream_ = nullptr;
  if (created_) ::unlink(temporary_.c_str());
  created_ = false;
  untrack(slot_);  // after the unlink: a signal in between finds the file gone, which is fine
  slot_ = -1;
}

// Step 4: a command's outputs together.
OutputFile& OutputBatch::add(const std::string& target) {
  return *files_.emplace_back(std::make_unique<OutputFile>(target));
}

void OutputBatch::commit() {
  for (const auto& file : files_) file->close();
  for (const auto& file : files_) file->commit();
}

void write_file(const std::string& target, std::string_view bytes) {
  OutputFile file(target);
  file.write(bytes);
  file.commit();
}

}  // namespace rvr
