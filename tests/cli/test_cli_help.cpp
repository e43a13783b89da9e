// Issue 14 §4, help: every subcommand's --help ends with an example that names
// the subcommand, passes every option the subcommand requires, and uses only
// options the subcommand has (so an example cannot go stale when a flag is
// renamed); positionals are named in capitals (INPUT, SCRIPT, PATH, ...); an
// option with a value either shows its default, is required, or says in its
// text what happens without it.
#include <regex>
#include <set>
#include <sstream>

#include "cli_fixture.hpp"

using ts::testing::CliFolder;

namespace {

struct Help {
  std::set<std::string> options;   // long names, e.g. "--out"
  std::set<std::string> required;  // long names of the REQUIRED options
  std::vector<std::string> positionals;
  std::vector<std::string> optionLines;  // "--name TYPE ... text", continuation lines joined
  std::string example;                   // after "Example: "
};

// The subcommand names of a "Subcommands:" section.
std::vector<std::string> subcommandsOf(const std::string& help) {
  std::vector<std::string> names;
  std::istringstream in(help);
  std::string line;
  bool inSection = false;
  while (std::getline(in, line)) {
    if (line == "Subcommands:") {
      inSection = true;
      continue;
    }
    if (inSection && line.rfind("  ", 0) == 0 && line.size() > 2 && line[2] != ' ') {
      names.push_back(line.substr(2, line.find(' ', 2) - 2));
    } else if (inSection && !line.empty() && line[0] != ' ') {
      inSection = false;
    }
  }
  return names;
}

Help parseHelp(const std::string& text) {
  Help h;
  std::istringstream in(text);
  std::string line, section;
  const std::regex optionName(R"(^  (?:-\w,)?(--[\w-]+)(?:,-\w)?(?:\s|$))");
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != ' ') {
      section = line;
      if (line.rfind("Example: ", 0) == 0) h.example = line.substr(9);
      continue;
    }
    std::smatch m;
    if (section == "Options:" && std::regex_search(line, m, optionName)) {
      h.options.insert(m[1]);
      if (line.find("REQUIRED") != std::string::npos) h.required.insert(m[1]);
      h.optionLines.push_back(line);
    } else if (section == "Options:" && !h.optionLines.empty() && line.rfind("      ", 0) == 0) {
      h.optionLines.back() += " " + line;  // the help text wrapped onto the next line
    } else if (section == "Positionals:" && line.size() > 2 && line[2] != ' ') {
      h.positionals.push_back(line.substr(2, line.find(' ', 2) - 2));
    }
  }
  return h;
}

class CliHelp : public CliFolder {
 protected:
  std::string helpOf(const std::vector<std::string>& path) const {
    std::vector<std::string> args = path;
    args.push_back("--help");
    const auto r = run(args);
    EXPECT_EQ(r.status, 0) << r.err;
    return r.out;
  }
  // Every leaf subcommand, as its path of names ({"scan", "info"}, ...), with its --help.
  std::vector<std::pair<std::vector<std::string>, std::string>> leaves() const {
    std::vector<std::pair<std::vector<std::string>, std::string>> out;
    std::vector<std::vector<std::string>> todo{{}};
    while (!todo.empty()) {
      const auto path = todo.back();
      todo.pop_back();
      const std::string help = helpOf(path);
      const auto subs = subcommandsOf(help);
      if (subs.empty() && !path.empty()) out.emplace_back(path, help);
      for (const auto& s : subs) {
        auto next = path;
        next.push_back(s);
        todo.push_back(next);
      }
    }
    return out;
  }
};

TEST_F(CliHelp, EverySubcommandHasAnExampleAndSaysItsDefaults) {
  const auto subs = leaves();
  ASSERT_GE(subs.size(), 15u);  // 11 commands plus scan's 4
  const std::regex flag(R"((^|\s)(--[\w-]+))");
  const std::regex takesValue(R"(^  \S+ (TEXT|INT|UINT|FLOAT))");
  const std::regex shownDefault(R"(^  (-\w,)?--\S+ [A-Z][^=]*?=\S)");
  for (const auto& [path, help] : subs) {
    std::string name = "toolsight";
    for (const auto& p : path) name += " " + p;
    SCOPED_TRACE(name);
    const Help h = parseHelp(help);
    // The example: this subcommand, every required option, only its own options.
    ASSERT_FALSE(h.example.empty()) << "no Example: line";
    EXPECT_EQ(h.example.rfind(name + (h.example.size() > name.size() ? " " : ""), 0), 0u) << h.example;
    std::set<std::string> used;
    for (std::sregex_iterator it(h.example.begin(), h.example.end(), flag), end; it != end; ++it)
      used.insert((*it)[2]);
    for (const auto& f : used) EXPECT_TRUE(h.options.count(f)) << f << " is not an option of " << name;
    for (const auto& f : h.required) EXPECT_TRUE(used.count(f)) << "the example lacks the required " << f;
    // Positionals in capitals; a value option shows its default, is required, or says what its absence means.
    for (const auto& p : h.positionals) EXPECT_TRUE(std::regex_match(p, std::regex("[A-Z][A-Z0-9_]*"))) << p;
    for (const auto& line : h.optionLines) {
      if (!std::regex_search(line, takesValue)) continue;  // a flag
      const bool saysDefault =
          std::regex_search(line, shownDefault) || line.find("REQUIRED") != std::string::npos ||
          line.find("default") != std::string::npos || line.find("also ") != std::string::npos;
      EXPECT_TRUE(saysDefault) << line;
    }
  }
}

}  // namespace
