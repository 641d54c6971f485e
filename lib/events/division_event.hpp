#pragma once
#include <array>

#include "events/event.hpp"

namespace activesurf {

// What a division did: when, and per mother her daughters, the plane and the volumes.
struct DivisionRecord {
  double time = 0;
  struct Division {
    CellId mother;
    std::array<CellId, 2> daughters;  // [0] on the side of +normal
    Eigen::Vector3d normal;
    double mother_volume, cross_section;
    std::array<double, 2> daughter_volumes;
  };
  std::vector<Division> divisions;
  std::string describe() const;  // one line
};

// Division (paper Sec. 3.4): each cell divides at the end of its cycle (CellCycles, from the
// cells' lineage, so a restarted run divides as the uninterrupted one), a stop time. Each
// mother due is replaced by two daughters on her founder's icosphere fitted to the halves of
// her limit surface (divide_shape), the plane's normal as GrowthSpec says; a daughter's target
// volume starts at her volume at birth (set_target_volume) and her pressure is left to the
// consistent start. Daughters that would start inside a neighbour (or each other) stop the run.
class DivisionEvent : public Event {
 public:
  explicit DivisionEvent(GrowthSpec growth) : growth_(std::move(growth)) {}
  double next_stop(const CellPopulation& cells) const override;
  std::optional<EventOutcome> apply(double t, CellPopulation& cells) override;
  const std::vector<DivisionRecord>& records() const { return records_; }

 private:
  GrowthSpec growth_;
  std::vector<DivisionRecord> records_;
};

}  // namespace activesurf
