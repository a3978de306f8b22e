#pragma once
// An analytic circular cylinder about the body-frame y axis, unbounded along it: the exact roller
// a segmented one approximates (across a periodic width a roller has no ends).
namespace spreadsim::geometry {

struct Cylinder {
  double radius = 0.0;
};

}  // namespace spreadsim::geometry
