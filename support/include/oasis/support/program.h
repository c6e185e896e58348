// What every oasis program does the same way: start (flags, logging, --help) and fail.
#pragma once

#include <string>

#include "oasis/base/status.h"

namespace oasis {

// Sets the usage message, parses the flags and starts glog, with warnings on stderr unless
// --stderrthreshold is given. --help prints the usage and the program's own flags (those not
// defined by gflags or glog); --helpfull prints every flag.
void InitProgram(int* argc, char*** argv, const std::string& usage);

// Prints "<program>: <message>" on stderr and returns `exit_code` (for `return FailProgram(...)`
// from main and its helpers); without a code, 1.
int FailProgram(int exit_code, const Status& status);
int FailProgram(const Status& status);

}  // namespace oasis
