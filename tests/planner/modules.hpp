#pragma once
// The robot-side modules' namespaces, opened for the unit tests (which are
// written in oto::testing and name the modules' types unqualified).

#include "oto/atsp/atsp.hpp"
#include "oto/planners/planner.hpp"

namespace oto::perception {}
namespace oto::planners::tare {}
namespace oto::planners::oto {}
namespace oto::planners::sampling {}
namespace oto::planners::nbvp {}
namespace oto::planners::gbp {}

namespace oto::testing {
using namespace oto::atsp;
using namespace oto::perception;
using namespace oto::planners::tare;
using namespace oto::planners::oto;
using namespace oto::planners::sampling;
using namespace oto::planners::nbvp;
using namespace oto::planners::gbp;
using planners::Planner;
using planners::PlanResult;
using planners::PlanStatus;
}  // namespace oto::testing
