// The container of the test as walls: a lifting cylinder, or a funnel (cone frustum with an
// optional cylindrical neck under its outlet), standing on the base; and the region a sample
// may be inserted into without touching it.
#pragma once

#include <vector>

#include "dem/world.hpp"
#include "pile/sample_generation.hpp"
#include "pile/scenario.hpp"

namespace repose {

// Adds the container's walls (lower edge at base_top + c.lower_gap()); returns their indices.
// They move together: give each the same velocity.
std::vector<int> add_container_walls(World& w, const ContainerSpec& c, double base_top);

// For insert_without_overlap, heights above the container's lower edge: the largest centre
// distance from the axis at which a sphere of radius r clears the inner face by `clearance`.
// Above the container the region goes on at the top's radius (those particles fall in).
InsertionReach container_insertion_reach(const ContainerSpec& c, double clearance);

}  // namespace repose
