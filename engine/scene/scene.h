// Scenes: TOML files holding Params, with `--set key=value` overrides. Every key is named in
// one registry (scene/keys.cpp) that parses, checks and documents it.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "core/params.h"

namespace icedem {

// Bad input: the message names the file, line/column or key, and what was expected.
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
  SceneError(const std::string& what, std::string key_name)
      : std::runtime_error(what), key(std::move(key_name)) {}
  std::string key;  // the offending key, when one is to blame (load_scene adds its file and line)
};

// Reads a scene file and applies overrides of the form "key=value" (TOML value syntax;
// bare words are taken as strings). Throws SceneError.
Params load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// Applies one "key=value" override to params. Throws SceneError.
void apply_override(Params& params, const std::string& assignment);

// Checks ranges and relations between keys. Throws SceneError naming the key.
void validate(const Params& params);

// Absolute path of the hull mesh (ship.hull relative to the scene folder).
std::string hull_path(const Params& params);

// One row of the key table, for --help and the README.
struct KeyInfo {
  std::string key, type, unit, default_value, description;
};
std::vector<KeyInfo> key_table();

// The current value of a key as TOML text ("0.6", "true", "\"a.obj\""). Throws SceneError.
std::string key_value(const Params& params, const std::string& key);

// Writes every key of params as a TOML document (used to record the scene a run used).
std::string to_toml(const Params& params);

}  // namespace icedem
