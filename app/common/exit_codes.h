// The exit codes of `icedem` and `icedem-gui`: 0 done, 1 failed, 2 bad input, 3 the run
// diverged.
#pragma once

namespace icedem::app {

constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitDiverged = 3;

}  // namespace icedem::app
