#pragma once
// The utility weights are parameters shared by UtilityPosition and SelectPassTarget.
#include "field_utility.hpp"

#include <libero/node.hpp>

#include <vector>

namespace libero::positioning {

struct UtilityParams {
  explicit UtilityParams(const NodeConfig& c)
      : step(c.param<double>("positioning.grid_step")),
        pos(c.param<double>("positioning.w_pos")),
        def(c.param<double>("positioning.w_def")),
        occ(c.param<double>("positioning.w_occ")),
        safety(c.param<double>("positioning.w_safety")) {}
  UtilityWeights weights(const TickContext& ctx) const {
    return {pos.get(ctx), def.get(ctx), occ.get(ctx), safety.get(ctx)};
  }
  Param<double> step, pos, def, occ, safety;
};

inline std::vector<ParamSpec> utilityParamSpecs() {
  return {param("positioning.grid_step", 0.5, 0.4, 2.0, "m",
                "grid cell size (the grid is capped at 400 cells)"),
          param("positioning.w_pos", 1.0, 0.0, 10.0, "", "weight of shooting reliability"),
          param("positioning.w_def", 1.0, 0.0, 10.0, "",
                "weight of open space (away from opponents, opposite their defenders)"),
          param("positioning.w_occ", 1.0, 0.0, 10.0, "",
                "weight of opponents blocking the lane ball→P"),
          param("positioning.w_safety", 1.0, 0.0, 10.0, "",
                "weight of the danger near the own goal and the field boundary")};
}

}  // namespace libero::positioning
