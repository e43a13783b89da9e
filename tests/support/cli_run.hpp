#pragma once
// Runs the `toolsight` binary as a user would, for CLI tests: arguments
// shell-quoted, stdout and stderr captured through files in `dir`.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace ts::testing {

struct CliResult {
  int status = -1;  // exit status, -1 when it did not exit normally
  std::string out, err;
};

inline std::string shellQuoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string readWholeFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline CliResult runCli(const std::string& exe, const std::vector<std::string>& args,
                        const std::filesystem::path& dir) {
  std::string cmd = shellQuoted(exe);
  for (const auto& a : args) cmd += " " + shellQuoted(a);
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  cmd += " >" + shellQuoted(out.string()) + " 2>" + shellQuoted(err.string());
  const int raw = std::system(cmd.c_str());
  return {(raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1, readWholeFile(out), readWholeFile(err)};
}

}  // namespace ts::testing
