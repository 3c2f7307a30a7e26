#pragma once
// A linear model and its modes as JSON, CSV or a text summary (layouts in docs/linearize.md).
#include <string>

#include "linearize/linear_model.hpp"
#include "linearize/modes.hpp"

namespace gnomon::linearize {

std::string to_json(const std::string& case_id, const LinearModel& m, const ModeAnalysis& a);
// Long form: matrix,row,row_unit,column,column_unit,value, one line per entry and per mode field.
std::string to_csv(const LinearModel& m, const ModeAnalysis& a);
// The modes as a table for the terminal.
std::string modes_table(const std::string& case_id, const LinearModel& m, const ModeAnalysis& a);

}  // namespace gnomon::linearize
