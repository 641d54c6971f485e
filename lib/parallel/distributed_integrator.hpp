#pragma once
#include <vector>

#include "integrators/integrator.hpp"

namespace activesurf {

// An Integrator on the owned vector of a DistributedSystem (IDA or the Euler reference):
// states and event functions see this rank's owned unknowns only, every call is collective,
// and after advance_to returned true it says which event functions crossed zero, so the
// caller can tell the distributed contact list's event from its own.
class DistributedIntegrator : public Integrator {
 public:
  virtual std::vector<int> events_found() const = 0;
};

}  // namespace activesurf
