// The ice by its measured properties (issue 13): a scene that gives ice.flexural_strength,
// ice.youngs_modulus or ice.compressive_strength gets the bond micro-parameters that reproduce
// them on its own packing (lab/calibration.h), from a cache of earlier calibrations when one
// was made for the same determining keys (calibration_key), so a sweep calibrates each distinct
// case once.
//
// The cache is a folder of small JSON files, one per calibration, named by a hash of the key
// text and holding the text itself (a hash collision reads as a miss): $ICEDEM_CACHE_DIR, else
// $XDG_CACHE_HOME/icedem, else $HOME/.cache/icedem. Files are written atomically; a folder that
// cannot be written only means no caching.
#pragma once
#include <string>

#include "core/params.h"
#include "lab/calibration.h"

namespace icedem {

struct MaterialDerivation {
  bool derived = false;  // the scene gave measured properties
  bool cached = false;   // the calibration came from the cache
  Calibration calibration;
  std::string cache_file;  // where it is (or would be) cached; empty without a cache folder
};

std::string calibration_cache_dir();

// Calibrates (or reads the cache) and applies the result to `p` (apply_calibration). Throws
// CalibrationError naming a target that cannot be reached. Nothing happens when the scene
// gives no measured property.
MaterialDerivation derive_material(Params& p);

// Where the calibration for `p` is cached ("" without a cache folder), and storing one there
// (atomically; false when it cannot be written).
std::string calibration_cache_file(const Params& p);
bool store_calibration(const Params& p, const Calibration& c);

// The derivation as JSON text for summary.json's "material" (targets, derived keys, the
// measured means and spreads, rounds, realisations, cached), or "null".
std::string material_json(const Params& p, const MaterialDerivation& m);

}  // namespace icedem
