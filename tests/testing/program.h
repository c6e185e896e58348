// Running the project's programs from tests: a command in build/bin with its exit code and
// output, and scratch files in the build folder.
#pragma once

#include <string>

namespace oasis::testing {

struct ProgramRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// Runs build/bin/<program> <arguments> (with OPENBLAS_NUM_THREADS=1).
ProgramRun RunProgram(const std::string& program, const std::string& arguments);

bool FileExists(const std::string& path);
std::string ReadFile(const std::string& path);
// <build>/<prefix><Suite.Test>_<name>, removed if it exists: one file per running test case,
// so cases that ctest runs in parallel never share one.
std::string ScratchFile(const std::string& prefix, const std::string& name);
// A scratch file with `contents`.
std::string WriteScratchFile(const std::string& prefix, const std::string& name,
                             const std::string& contents);
// The number after "key": in a JSON text (NaN if absent).
double JsonNumber(const std::string& json, const std::string& key);

}  // namespace oasis::testing
