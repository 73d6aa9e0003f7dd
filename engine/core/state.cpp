#include "core/state.h"

namespace icedem {

void Particles::resize(int n) {
  pos.assign(n, {});
  vel.assign(n, {});
  omega.assign(n, {});
  force.assign(n, {});
  torque.assign(n, {});
  radius.assign(n, 0);
  mass.assign(n, 0);
  inertia.assign(n, 0);
  volume.assign(n, 0);
  cell_height.assign(n, 0);
  anchor.assign(n, {});
  flags.assign(n, 0);
  broken.assign(n, 0);
  damage.assign(n, 0);
  stress.assign(n, 0);
  crushed.clear();  // sized by the simulation when the hull crushes ice
}

void Bonds::resize(int nb) {
  i.assign(nb, 0);
  j.assign(nb, 0);
  state.assign(nb, kIntact);
  length0.assign(nb, 0);
  radius.assign(nb, 0);
  kn.assign(nb, 0);
  ks.assign(nb, 0);
  type.assign(nb, 0);
  types.clear();
  fs.assign(nb, {});
  mn.assign(nb, 0);
  ms.assign(nb, {});
  kappa.assign(nb, 0);
  energy0.assign(nb, -1);
  damage.assign(nb, 0);
  ratio.assign(nb, 0);
  break_time.assign(nb, -1);
  break_mode.assign(nb, kTensile);
  block_start.clear();
}

}  // namespace icedem
