// Running the project's programs from tests: a command in build/bin with its exit code and
// output, and scratch files in the build folder.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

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
// A JSON text, parsed; a text that is not JSON fails the test (and gives null).
nlohmann::json ParseJson(const std::string& text);
// The value at a JSON pointer ("/rows/0/max_rel_error"); an absent one fails the test, naming the
// pointer (and gives null).
nlohmann::json JsonAt(const nlohmann::json& json, const std::string& pointer);
// The number there; absent or not a number fails the test (and gives NaN).
double JsonNumber(const nlohmann::json& json, const std::string& pointer);

}  // namespace oasis::testing
