#pragma once
// [environment] and [turbulence] of a case file: the atmosphere, the mean wind and Dryden
// turbulence, checked key by key (docs/atmosphere.md lists them).
#include "models/eom/rigid_body.hpp"
#include "scenario/case_file.hpp"

namespace gnomon::runner {

eom::Environment read_environment(const CaseFile& cf);

}  // namespace gnomon::runner
