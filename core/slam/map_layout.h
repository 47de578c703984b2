#pragma once
// How the front end's maps are laid out: what a back-end rebuild needs to draw maps the front end can match on.
#include "core/slam/map_update.h"

namespace slamr {

struct MapLayout {
  double resolution_m = 0.05;
  double coarse_resolution_m = 0.0;  // 0: the front end keeps no coarse search map
  double initial_size_m = 20.0;
  double centre_x_m = 0.0;  // where the first grid was centred, so rebuilt cells keep their lattice
  double centre_y_m = 0.0;
  MapUpdateOptions update;
};

}  // namespace slamr
