// SPDX-License-Identifier: Apache-2.0
#include "app/cli/exit_codes.h"

#include <exception>
#include <new>
#include <ostream>

#include "common/util/error.h"

namespace rvr {

int exit_code_of(const std::function<int()>& command, std::ostream& err) {
  try {
    return command();
  } catch (const UsageError& e) {
    err << "rvr: error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::bad_alloc&) {
    err << "rvr: error: out of memory\n";
    return kExitFailure;
  } catch (const std::exception& e) {
    err << "rvr: error: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace rvr
