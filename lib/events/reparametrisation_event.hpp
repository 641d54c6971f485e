#pragma once
#include "events/event.hpp"
#include "events/reparametrisation.hpp"

namespace activesurf {

// What a reparametrisation did: when, and per cell.
struct ReparametrisationRecord {
  double time = 0;
  struct Cell {
    CellId id;
    double max_I_before, max_I_after;  // worst triangle quality (paper Eq. 29) before and after
    int iterations;
    double volume_change, area_change;  // relative
    bool accepted;                      // false: the shape changed by more than 1e-3, mesh kept
  };
  std::vector<Cell> cells;
  std::string describe() const;  // one line
};

// Reparametrisation (paper Sec. 2.3): every cell's control points move tangentially to lower
// the mesh energy, when the worst I_e of any cell exceeds `threshold` (a root function) and/or
// every `period` (checked at the stops the run makes anyway); 0 disables either. A cell whose
// shape would change by more than 1e-3 (volume or area) keeps its mesh. A patterned cell's
// material coordinates are advected with its points and its tension re-sampled.
class ReparametrisationEvent : public Event {
 public:
  ReparametrisationEvent(double threshold, double period, ReparametrisationOptions options)
      : threshold_(threshold), period_(period), options_(options) {}
  std::vector<RootFunction> root_functions(const CellPopulation& cells) override;
  void begin(double t0) override { last_ = t0; }
  std::optional<EventOutcome> apply(double t, CellPopulation& cells) override;
  const std::vector<ReparametrisationRecord>& records() const { return records_; }

 private:
  // threshold - the worst I_e (paper Eq. 29) over every cell's control triangles: the root
  // function, and the check at stops.
  CellEventFunction quality_function(const MechanicsSystem* system) const;

  double threshold_, period_;
  ReparametrisationOptions options_;
  double last_ = 0;  // time of the last reparametrisation (or of the start)
  std::vector<ReparametrisationRecord> records_;
};

}  // namespace activesurf
