#pragma once
// How a step's force work is split over threads. Each thread takes a contiguous range of rows
// (particles, in cell order): their pair forces, wall and body contacts. A listed pair beyond
// reach costs a few comparisons while one within it runs the whole law, and a floor's contacts
// all fall to the rows of one range, so each row is weighted by an estimate of its work: its
// pairs, its pairs within reach, its plane-wall contacts, its body candidates and contacts.
#include <cstdint>
#include <span>
#include <vector>

namespace spreadsim::dem {

// Relative costs of a row's parts, in units of one pair that the reach filter rejects. Rough
// figures from the pile's profile: the split needs their proportions, not their values.
struct WorkCosts {
  double row = 1.0;          // the row itself and its particle's kicks
  double listed_pair = 0.5;  // a listed pair: the filter, at the steps it is a close pair
  double near_pair = 6.0;    // a pair within reach: the contact law on a batch lane
  double wall_contact =
      8.0;  // a plane-wall contact: its candidate check and a lane of its own batch
  // A body candidate (a particle near a tool, piston or bed at the build): the closest point on
  // the surface, touching or not.
  double body_candidate = 10.0;
  // A body contact (a particle that touched a body at the last step): a lane of the body's batch.
  double body_contact = 10.0;
};

// Boundaries b[0] = 0 <= b[1] <= ... <= b[parts] = cost.size() splitting the rows into `parts`
// contiguous ranges of about equal summed cost.
std::vector<std::uint32_t> split_by_cost(std::span<const double> cost, int parts);

}  // namespace spreadsim::dem
