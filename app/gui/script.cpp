#include "gui/script.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace icedem::gui {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\n");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\n");
  return s.substr(a, b - a + 1);
}

struct Verb {
  const char* name;
  const char* arg;  // "" = none; otherwise what it takes
};
const Verb kVerbs[] = {
    {"play", ""},
    {"pause", ""},
    {"step", "N steps"},
    {"advance", "S seconds"},
    {"reset", ""},
    {"speed", "S sim s per wall s"},
    {"view", "NAME"},
    {"color", "FIELD"},
    {"set", "KEY=VALUE (rebuilds)"},
    {"scene", "FILE name in the scene list"},
    {"pick", "X Y pixels"},
    {"orbit", "DX DY pixels of drag"},
    {"pan", "DX DY pixels of drag"},
    {"zoom", "N wheel steps"},
    {"help", ""},
    {"screenshot", "FILE.png"},
    {"wait", "N frames"},
};

bool is_number(const std::string& s, bool integer) {
  if (s.empty()) return false;
  char* end = nullptr;
  if (integer) {
    const long v = std::strtol(s.c_str(), &end, 10);
    return *end == 0 && v > 0;
  }
  const double v = std::strtod(s.c_str(), &end);
  return *end == 0 && v > 0;
}

}  // namespace

std::string script_verbs() {
  std::string out;
  for (const Verb& v : kVerbs)
    out +=
        std::string(out.empty() ? "" : ", ") + v.name + (v.arg[0] ? std::string(" ") + v.arg : "");
  return out;
}

std::vector<ScriptAction> parse_script(const std::string& text) {
  std::vector<ScriptAction> out;
  std::stringstream in(text);
  int n = 0;
  for (std::string item; std::getline(in, item, ';');) {
    item = trim(item);
    if (item.empty()) continue;
    ++n;
    ScriptAction a;
    const auto sp = item.find_first_of(" \t");
    a.verb = item.substr(0, sp);
    a.arg = sp == std::string::npos ? "" : trim(item.substr(sp));
    const Verb* v = nullptr;
    for (const Verb& k : kVerbs)
      if (a.verb == k.name) v = &k;
    const std::string where = "--script action " + std::to_string(n) + " '" + item + "': ";
    if (!v)
      throw std::invalid_argument(where + "unknown action; expected one of: " + script_verbs());
    const std::string want = v->arg;
    if (want.empty() && !a.arg.empty()) throw std::invalid_argument(where + "takes no argument");
    if (!want.empty() && a.arg.empty()) throw std::invalid_argument(where + "expects " + want);
    if ((a.verb == "step" || a.verb == "wait") && !is_number(a.arg, true))
      throw std::invalid_argument(where + "expects a whole number > 0");
    if ((a.verb == "advance" || a.verb == "speed") && !is_number(a.arg, false))
      throw std::invalid_argument(where + "expects a number > 0");
    if (a.verb == "zoom") {
      char* end = nullptr;
      const double z = std::strtod(a.arg.c_str(), &end);
      if (*end != 0 || !(std::abs(z) < 1e3))
        throw std::invalid_argument(where + "expects a number of wheel steps");
    }
    if (a.verb == "pick" || a.verb == "orbit" || a.verb == "pan") {
      std::istringstream p(a.arg);
      double x = 0, y = 0;
      std::string extra;
      if (!(p >> x >> y) || (p >> extra))
        throw std::invalid_argument(where + "expects X Y in pixels");
    }
    if (a.verb == "set" && a.arg.find('=') == std::string::npos)
      throw std::invalid_argument(where + "expects KEY=VALUE");
    out.push_back(a);
  }
  if (out.empty()) throw std::invalid_argument("--script: no actions (separate them with ';')");
  return out;
}

}  // namespace icedem::gui
