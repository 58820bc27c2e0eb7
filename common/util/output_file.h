// SPDX-License-Identifier: Apache-2.0
#pragma once
// Every output file is whole or absent (docs/design.md, Errors). A file is written to a temporary
// beside its target (".NAME.tmp-PID-N", same folder, so the rename cannot cross filesystems),
// flushed, synced and closed with every error checked, then renamed onto the target: a reader
// sees the old file or the new one, never a part. On any error the temporary is removed and an
// InputError names the target and the reason. A SIGINT, SIGTERM or SIGHUP removes the pending
// temporaries and then kills the process as the signal would have.
//
// A command with several outputs writes them all as temporaries and renames them only when
// the last one is closed (OutputBatch), so an error before the renames leaves none of them.
//
// A target that is a symbolic link is written through: the file it points to is replaced,
// and the link stays. A process killed beyond any handler (SIGKILL, a power cut) leaves its
// temporary behind; the next output to the same target removes the temporaries of processes
// that no longer run.
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rvr {

// Refuses, before anything is rendered, a target that cannot become a file: a folder, a
// device or other non-regular file (a rename would replace it), a path ending in '/', or one
// whose folder neither exists nor can be created, or is not writable. Throws InputError
// naming `target`.
void check_output_path(const std::string& target);
// check_output_path for each, and no target named twice (each would overwrite the other).
void check_output_paths(std::span<const std::string> targets);

// One output on its way to `target`. Creates the target's folder and the temporary; the
// destructor removes the temporary unless commit() renamed it.
class OutputFile {
 public:
  explicit OutputFile(std::string target);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::string& target() const { return target_; }
  const std::string& temporary() const { return temporary_; }
  // The temporary's stream, for writers that take a FILE* (OpenImageIO's IOFile). A writer
  // that sees a short write calls note_error() with its errno, for close() to report.
  std::FILE* stream() const { return stream_; }
  void note_error(int errno_value);

  void write(std::string_view bytes);
  // Flushes, syncs and closes the temporary; throws (removing it) on any error so far.
  // Does nothing once closed.
  void close();
  // close(), then renames the temporary onto the target.
  void commit();
  // Removes the temporary and throws InputError "target: reason".
  [[noreturn]] void fail(std::string_view reason);

 private:
  void discard() noexcept;

  std::string target_, temporary_;
  std::string destination_;  // what the rename replaces: the target, or the file it links to
  std::FILE* stream_ = nullptr;
  int slot_ = -1;        // in the signal handler's table of temporaries
  int first_errno_ = 0;  // the first failed write's, reported by close()
  bool created_ = false, committed_ = false;
};

// A command's outputs, committed together: add() each one and write it, then commit() closes
// every temporary and only then renames them all. Destroyed without commit(), it removes
// every temporary.
class OutputBatch {
 public:
  OutputFile& add(const std::string& target);
  // Closes all (the first error throws, leaving no output), then renames each in turn. A
  // rename failing after the first (it needs no space and stays in one folder, so only a
  // concurrent change to the folder can make it fail) leaves the earlier ones renamed.
  void commit();

 private:
  std::vector<std::unique_ptr<OutputFile>> files_;
};

// The whole of `bytes` into `target`, through a temporary.
void write_file(const std::string& target, std::string_view bytes);

}  // namespace rvr
