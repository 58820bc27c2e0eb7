// SPDX-License-Identifier: Apache-2.0
#pragma once
// How OpenImageIO writes into an OutputFile (common/util/output_file.h): for the image and
// frame writers alone, which link OpenImageIO themselves.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cerrno>
#include <string>

#include "common/util/output_file.h"

namespace rvr {

// OpenImageIO writes through the output's own stream, so that every short write is seen with
// its errno: writing by name, OpenImageIO let a full disk pass (a truncated file, no error).
class CheckedProxy final : public OIIO::Filesystem::IOFile {
 public:
  explicit CheckedProxy(OutputFile& file) : IOFile(file.stream(), Write), file_(file) {}
  size_t write(const void* buffer, size_t size) override {
    return checked(IOFile::write(buffer, size), size);
  }
  size_t pwrite(const void* buffer, size_t size, int64_t offset) override {
    return checked(IOFile::pwrite(buffer, size, offset), size);
  }

 private:
  size_t checked(size_t written, size_t size) {
    if (written != size) file_.note_error(errno);
    return written;
  }
  OutputFile& file_;
};

// Writes `file`'s temporary in the format of its target's extension: write(out) after open,
// then every error of OpenImageIO and of the stream is checked, and the temporary closed.
template <class Write>
void write_through_oiio(OutputFile& file, const OIIO::ImageSpec& spec, Write&& write) {
  CheckedProxy proxy(file);  // outlives `out`, which may touch it until destroyed
  auto out = OIIO::ImageOutput::create(file.target());
  if (!out) file.fail("cannot write this image format: " + OIIO::geterror());
  // A format that cannot take a proxy writes the temporary by name (same file, same checks
  // of OpenImageIO's own).
  if (out->supports("ioproxy")) out->set_ioproxy(&proxy);
  bool ok = out->open(file.temporary(), spec) && write(*out);
  ok = out->close() && ok;
  if (!ok || out->has_error()) {
    const std::string reason = out->geterror();
    file.close();  // a short write it saw throws here, with the system's reason
    file.fail("cannot write image: " + reason);
  }
  file.close();
}

// The one-output form of each writer: its own temporary, renamed when whole.
template <class Write>
void write_committed(const std::string& path, Write&& write) {
  OutputFile file(path);
  write(file);
  file.commit();
}

}  // namespace rvr
