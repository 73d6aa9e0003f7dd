// A small command-line parser: every option is declared with its default and help text, so
// `--help` always lists every option with its default, and unknown options are refused.
#pragma once
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace icedem::app {

struct ArgError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  Args(std::string command, std::string usage, std::string summary);

  // An option taking a value (`--out DIR`). `repeatable` collects every occurrence.
  void option(const std::string& name, const std::string& metavar, const std::string& def,
              const std::string& help, bool repeatable = false);
  // A switch without a value (`--mp4`).
  void flag(const std::string& name, const std::string& help);
  // A positional argument; required unless `optional`.
  void positional(const std::string& name, const std::string& help, bool optional = false);

  // Parses; throws ArgError on an unknown option or a missing value. Returns false if
  // --help was given (the help text has then been printed to stdout).
  bool parse(int argc, char** argv);

  std::string get(const std::string& name) const;  // value or default
  std::vector<std::string> all(const std::string& name) const;
  bool has(const std::string& name) const;       // given on the command line
  double number(const std::string& name) const;  // throws ArgError naming the option
  int integer(const std::string& name) const;    // throws ArgError naming the option
  std::string help() const;

 private:
  struct Opt {
    std::string name, metavar, def, help;
    bool takes_value = true, repeatable = false;
  };
  struct Pos {
    std::string name, help;
    bool optional = false;
  };
  std::string command_, usage_, summary_;
  std::vector<Opt> opts_;
  std::vector<Pos> pos_;
  std::map<std::string, std::vector<std::string>> values_;
};

}  // namespace icedem::app
