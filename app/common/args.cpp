#include "common/args.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace icedem::app {

Args::Args(std::string command, std::string usage, std::string summary)
    : command_(std::move(command)), usage_(std::move(usage)), summary_(std::move(summary)) {
  flag("help", "show this help and exit");
}

void Args::option(const std::string& name, const std::string& metavar, const std::string& def,
                  const std::string& help, bool repeatable) {
  opts_.push_back({name, metavar, def, help, true, repeatable});
}

void Args::flag(const std::string& name, const std::string& help) {
  opts_.push_back({name, "", "off", help, false, false});
}

void Args::positional(const std::string& name, const std::string& help, bool optional) {
  pos_.push_back({name, help, optional});
}

bool Args::parse(int argc, char** argv) {
  size_t npos = 0;
  for (int a = 0; a < argc; ++a) {
    std::string s = argv[a];
    if (s.rfind("--", 0) == 0 && s.size() > 2) {
      std::string name = s.substr(2), value;
      bool inline_value = false;
      if (auto eq = name.find('='); eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        inline_value = true;
      }
      const Opt* opt = nullptr;
      for (const auto& o : opts_)
        if (o.name == name) opt = &o;
      if (!opt)
        throw ArgError(command_ + ": unknown option --" + name + " (see " + command_ + " --help)");
      if (name == "help") {
        std::fputs(help().c_str(), stdout);
        return false;
      }
      if (opt->takes_value) {
        if (!inline_value) {
          if (a + 1 >= argc)
            throw ArgError(command_ + ": option --" + name + " needs a value " + opt->metavar);
          value = argv[++a];
        }
        auto& v = values_[name];
        if (!opt->repeatable) v.clear();
        v.push_back(value);
      } else {
        if (inline_value) throw ArgError(command_ + ": option --" + name + " takes no value");
        values_[name] = {"on"};
      }
    } else {
      if (npos >= pos_.size())
        throw ArgError(command_ + ": unexpected argument '" + s + "' (see " + command_ +
                       " --help)");
      values_[pos_[npos++].name] = {s};
    }
  }
  for (size_t p = npos; p < pos_.size(); ++p)
    if (!pos_[p].optional)
      throw ArgError(command_ + ": missing argument " + pos_[p].name + " (usage: " + usage_ + ")");
  return true;
}

std::string Args::get(const std::string& name) const {
  if (auto it = values_.find(name); it != values_.end() && !it->second.empty())
    return it->second.back();
  for (const auto& o : opts_)
    if (o.name == name) return o.def;
  return "";
}

std::vector<std::string> Args::all(const std::string& name) const {
  if (auto it = values_.find(name); it != values_.end()) return it->second;
  return {};
}

bool Args::has(const std::string& name) const {
  return values_.count(name) > 0;
}

double Args::number(const std::string& name) const {
  const std::string s = get(name);
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0')
    throw ArgError(command_ + ": option --" + name + " expects a number, got '" + s + "'");
  return v;
}

int Args::integer(const std::string& name) const {
  const std::string s = get(name);
  char* end = nullptr;
  long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0')
    throw ArgError(command_ + ": option --" + name + " expects an integer, got '" + s + "'");
  return static_cast<int>(v);
}

std::string Args::help() const {
  std::ostringstream o;
  o << "usage: " << usage_ << "\n\n" << summary_ << "\n";
  if (!pos_.empty()) {
    o << "\narguments:\n";
    for (const auto& p : pos_)
      o << "  " << p.name << (p.optional ? " (optional)" : "") << "\n      " << p.help << "\n";
  }
  o << "\noptions:\n";
  for (const auto& op : opts_) {
    o << "  --" << op.name << (op.takes_value ? " " + op.metavar : "") << "\n      " << op.help;
    o << " [default: " << (op.def.empty() ? "none" : op.def) << "]"
      << (op.repeatable ? " (repeatable)" : "") << "\n";
  }
  return o.str();
}

}  // namespace icedem::app
