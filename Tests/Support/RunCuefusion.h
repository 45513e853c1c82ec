#pragma once
// Runs the built cuefusion executable for tests that check the command line end to end.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>

namespace cuefusion::test {

/// Runs `cuefusion ARGUMENTS` through the shell (ARGUMENTS may carry redirections such as
/// "2>&1"); returns the exit status and what it wrote to stdout.
inline std::pair<int, std::string> runCuefusion(const std::string& arguments) {
  const std::string command =
      std::string(CUEFUSION_TEST_BINARY_DIR) + "/bin/cuefusion " + arguments;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return {-1, ""};
  std::string output;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe.get()) != nullptr) output += buffer.data();
  const int status = pclose(pipe.release());
  return {WEXITSTATUS(status), output};
}

}  // namespace cuefusion::test
