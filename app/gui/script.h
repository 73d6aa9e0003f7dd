// The window's scripted mode: `icedem-gui SCENE --script "pause; step 3; wait 10; ..."`
// drives the same controls as the buttons, one action per frame, and logs the state after
// each, for tests and for recording teaching material without a mouse.
#pragma once
#include <string>
#include <vector>

namespace icedem::gui {

struct ScriptAction {
  std::string verb;  // play, pause, step, advance, reset, speed, view, color, set, scene, pick,
                     // help, screenshot, wait
  std::string arg;   // the rest of the action, trimmed
};

// Parses "verb arg; verb arg; ...". Throws std::invalid_argument naming the action and what
// was expected when a verb is unknown or its argument is missing or malformed.
std::vector<ScriptAction> parse_script(const std::string& text);

// The verbs and what each takes, for --help and error messages.
std::string script_verbs();

}  // namespace icedem::gui
