#pragma once
// A `cuefusion robot` process that a test starts in the background and then waits for.

#include <unistd.h>

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

namespace cuefusion::test {

/// An LCM UDP-multicast URL on this host only (ttl=0), on a port of this test process's own
/// (offset by `salt`), so that parallel test runs do not hear each other.
inline std::string privateLcmUrl(int salt) {
  const int port = 20000 + static_cast<int>((getpid() + salt) % 20000);
  return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0&recv_buf_size=4194304";
}

/// `cuefusion robot ARGUMENTS --json` running in the background (its stderr discarded).
class RobotProcess {
 public:
  explicit RobotProcess(const std::string& arguments)
      : command_(std::string(CUEFUSION_TEST_BINARY_DIR) + "/bin/cuefusion robot " + arguments +
                 " --json 2>/dev/null"),
        pipe_(popen(command_.c_str(), "r"), pclose) {}
  [[nodiscard]] bool started() const { return pipe_ != nullptr; }
  [[nodiscard]] const std::string& command() const { return command_; }
  /// Waits for the process to end: its exit status, its report (discarded unless JSON) and its
  /// output.
  std::tuple<int, nlohmann::json, std::string> finish() {
    std::string output;
    char buffer[256];
    while (std::fgets(buffer, sizeof buffer, pipe_.get()) != nullptr) output += buffer;
    const int status = pclose(pipe_.release());
    return {status, nlohmann::json::parse(output, nullptr, false), output};
  }

 private:
  std::string command_;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe_;
};

}  // namespace cuefusion::test
