#pragma once
// ARKODE's Butcher tables by name, and which methods take which kind. A name is checked here and
// the table loaded by its ID: SUNDIALS 6.4's loaders by name print to stderr on an unknown name
// (arkButcherTableERKNameToID), where Gnomon's errors are one line of its own.
#include <span>
#include <string>
#include <string_view>

#include "solvers/integrator.hpp"

struct ARKodeButcherTableMem;

namespace gnomon::solvers {

struct ButcherTableName {
  int id;  // ARKODE_ERKTableID or ARKODE_DIRKTableID
  const char* name;
};

// The explicit (ERK) or the diagonally implicit (DIRK) tables of ARKODE 6.4.
std::span<const ButcherTableName> erk_table_names();
std::span<const ButcherTableName> dirk_table_names();

// The tables a method reads from ArkodeOptions::table: ERK for arkode-erk and erk-compensated,
// DIRK for arkode-esdirk, none for the others.
std::span<const ButcherTableName> butcher_tables_of(Method m);

// The entry named `name` in `tables`, or nullptr.
const ButcherTableName* find_butcher_table(std::span<const ButcherTableName> tables,
                                           std::string_view name);

// Whether an ERK table has an embedded method (an error estimate for adaptive steps).
bool erk_table_has_embedding(const ButcherTableName& table);

// A method's table when ArkodeOptions::table is empty: ARKODE_DORMAND_PRINCE_7_4_5 for the ERK
// methods, ARKODE_ESDIRK547L2SA_7_4_5 for arkode-esdirk.
const char* default_butcher_table(Method m);

// The table of that name among method m's (empty: its default), loaded by its ID;
// the caller frees it with ARKodeButcherTable_Free. An unknown name is a one-line SolverError
// "METHOD: unknown explicit Butcher table 'X'; valid names are ..." naming the header and the
// default.
ARKodeButcherTableMem* load_butcher_table(Method m, const std::string& name);

// "A, B, C" for messages.
std::string butcher_table_list(std::span<const ButcherTableName> tables);

}  // namespace gnomon::solvers
