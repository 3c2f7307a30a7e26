#pragma once
// A first-order lag law x' = (u - x) / 2 as a DAVE-ML model (its command u fed by the vehicle
// parameter `command`, its state x by the vehicle state `lag`) on the cannonball's inertia: a
// vehicle file small enough for closed forms. The law also declares a constant k = 1 that
// nothing in it reads, for an event to set the command from.
#include <string>

namespace gnomon::testing_support {

inline constexpr const char* kLagLaw = R"(<?xml version="1.0"?>
<DAVEfunc xmlns="http://daveml.org/2010/DAVEML">
  <fileHeader name="lag"/>
  <variableDef name="command" varID="u" units="nd"><isInput/></variableDef>
  <variableDef name="lagState" varID="x" units="nd"><isInput/><isState/></variableDef>
  <variableDef name="gain" varID="k" units="nd" initialValue="1"/>
  <variableDef name="lagRate" varID="xdot" units="nd">
    <calculation><math><apply><divide/><apply><minus/><ci>u</ci><ci>x</ci></apply><cn>2</cn>
    </apply></math></calculation>
    <isOutput/><isStateDeriv/>
  </variableDef>
</DAVEfunc>
)";

// The vehicle file, to be written as lag.vehicle beside the law as lag.dml; sections may follow.
inline constexpr const char* kLagVehicle = R"([vehicle]
name = lag
[model law]
file = lag.dml
input.command = parameter.command
input.lagState = state.lag
[model inertia]
file = cannonball_inertia.dml
[parameter command]
initial = 0.5
[state lag]
rate = law.lagRate
[columns]
lag = state.lag
)";

// A 4 s case flying lag.vehicle from 30 000 ft, `more` (sections) after it.
inline std::string lag_case(const std::string& title, const std::string& more = "") {
  return "[case]\ntitle = " + title +
         "\nend_time_s = 4\n[initial]\nlatitude_deg = 0\nlongitude_deg = 0\naltitude_ft = "
         "30000\n[vehicle]\nfile = lag.vehicle\n" +
         more;
}

}  // namespace gnomon::testing_support
