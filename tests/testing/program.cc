#include "testing/program.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace oasis::testing {

ProgramRun RunProgram(const std::string& program, const std::string& arguments) {
  const std::string command = "OPENBLAS_NUM_THREADS=1 " + std::string(OASIS_BINARY_DIR) + "/bin/" +
                              program + " " + arguments + " 2>&1";
  ProgramRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[4096];
  while (fgets(buffer, sizeof(buffer), pipe) != nullptr) run.output += buffer;
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

bool FileExists(const std::string& path) { return std::ifstream(path).good(); }

std::string ReadFile(const std::string& path) {
  std::stringstream contents;
  contents << std::ifstream(path).rdbuf();
  return contents.str();
}

std::string ScratchFile(const std::string& prefix, const std::string& name) {
  // ctest runs each test case as its own process, in parallel: a name shared between cases
  // of one file would let one case's set-up remove the file another case is reading.
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string test_name =
      test == nullptr ? "" : std::string(test->test_suite_name()) + "." + test->name() + "_";
  for (char& c : test_name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_') c = '_';
  }
  const std::string path = std::string(OASIS_BINARY_DIR) + "/" + prefix + test_name + name;
  std::remove(path.c_str());
  return path;
}

std::string WriteScratchFile(const std::string& prefix, const std::string& name,
                             const std::string& contents) {
  const std::string path = ScratchFile(prefix, name);
  std::ofstream(path) << contents;
  return path;
}

nlohmann::json ParseJson(const std::string& text) {
  nlohmann::json json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded()) {
    ADD_FAILURE() << "not JSON: " << text.substr(0, 400);
    return nullptr;
  }
  return json;
}

nlohmann::json JsonAt(const nlohmann::json& json, const std::string& pointer) {
  const nlohmann::json::json_pointer at(pointer);
  if (!json.contains(at)) {
    ADD_FAILURE() << "no " << pointer << " in " << json.dump().substr(0, 400);
    return nullptr;
  }
  return json.at(at);
}

double JsonNumber(const nlohmann::json& json, const std::string& pointer) {
  const nlohmann::json value = JsonAt(json, pointer);
  if (!value.is_number()) {
    if (json.contains(nlohmann::json::json_pointer(pointer))) {
      ADD_FAILURE() << pointer << " is not a number: " << value.dump();
    }
    return std::nan("");
  }
  return value.get<double>();
}

}  // namespace oasis::testing
