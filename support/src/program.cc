#include "oasis/support/program.h"

#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace oasis {
namespace {

// gflags' and glog's own flags, by the base name of the file that defines them.
bool IsLibraryFlag(const gflags::CommandLineFlagInfo& flag) {
  const std::string file = flag.filename.substr(flag.filename.find_last_of('/') + 1);
  for (const char* library : {"gflags.cc", "gflags_reporting.cc", "gflags_completions.cc",
                              "logging.cc", "vlog_is_on.cc", "utilities.cc", "signalhandler.cc"}) {
    if (file == library) return true;
  }
  return false;
}

void PrintOwnFlags() {
  std::printf("%s\n\n", gflags::ProgramUsage());
  std::vector<gflags::CommandLineFlagInfo> flags;
  gflags::GetAllFlags(&flags);
  for (const gflags::CommandLineFlagInfo& flag : flags) {
    if (!IsLibraryFlag(flag)) std::printf("%s", gflags::DescribeOneFlag(flag).c_str());
  }
  std::printf("\n(--helpfull also lists the flags of gflags and glog)\n");
}

}  // namespace

void InitProgram(int* argc, char*** argv, const std::string& usage) {
  gflags::SetUsageMessage(usage);
  for (int i = 1; i < *argc; ++i) {
    if (std::strcmp((*argv)[i], "--help") == 0 || std::strcmp((*argv)[i], "-help") == 0) {
      PrintOwnFlags();
      std::exit(0);
    }
  }
  gflags::ParseCommandLineFlags(argc, argv, true);
  if (gflags::GetCommandLineFlagInfoOrDie("stderrthreshold").is_default &&
      std::getenv("GLOG_stderrthreshold") == nullptr) {
    FLAGS_stderrthreshold = google::GLOG_WARNING;
  }
  google::InitGoogleLogging((*argv)[0]);
}

int FailProgram(int exit_code, const Status& status) {
  std::fprintf(stderr, "%s: %s\n", gflags::ProgramInvocationShortName(), status.message().c_str());
  return exit_code;
}

int FailProgram(const Status& status) { return FailProgram(1, status); }

}  // namespace oasis
