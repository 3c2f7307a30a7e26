#include "solvers/butcher_tables.hpp"

// arkode_butcher.h uses FILE without including its header.
#include <cstdio>

#include <arkode/arkode_butcher_dirk.h>
#include <arkode/arkode_butcher_erk.h>

#include <array>

#include "solvers/registry.hpp"

namespace gnomon::solvers {

namespace {

// Each ID is ARKODE's own constant, so a table SUNDIALS drops fails the build; one it adds is
// missing here until it is listed (SUNDIALS 6.4 has no ID-to-name function to enumerate them).
#define GNOMON_TABLE(id) \
  ButcherTableName {     \
    id, #id              \
  }
constexpr std::array kErk = {
    GNOMON_TABLE(ARKODE_HEUN_EULER_2_1_2),      GNOMON_TABLE(ARKODE_BOGACKI_SHAMPINE_4_2_3),
    GNOMON_TABLE(ARKODE_ARK324L2SA_ERK_4_2_3),  GNOMON_TABLE(ARKODE_ZONNEVELD_5_3_4),
    GNOMON_TABLE(ARKODE_ARK436L2SA_ERK_6_3_4),  GNOMON_TABLE(ARKODE_SAYFY_ABURUB_6_3_4),
    GNOMON_TABLE(ARKODE_CASH_KARP_6_4_5),       GNOMON_TABLE(ARKODE_FEHLBERG_6_4_5),
    GNOMON_TABLE(ARKODE_DORMAND_PRINCE_7_4_5),  GNOMON_TABLE(ARKODE_ARK548L2SA_ERK_8_4_5),
    GNOMON_TABLE(ARKODE_VERNER_8_5_6),          GNOMON_TABLE(ARKODE_FEHLBERG_13_7_8),
    GNOMON_TABLE(ARKODE_KNOTH_WOLKE_3_3),       GNOMON_TABLE(ARKODE_ARK437L2SA_ERK_7_3_4),
    GNOMON_TABLE(ARKODE_ARK548L2SAb_ERK_8_4_5),
};
constexpr std::array kDirk = {
    GNOMON_TABLE(ARKODE_SDIRK_2_1_2),
    GNOMON_TABLE(ARKODE_BILLINGTON_3_3_2),
    GNOMON_TABLE(ARKODE_TRBDF2_3_3_2),
    GNOMON_TABLE(ARKODE_KVAERNO_4_2_3),
    GNOMON_TABLE(ARKODE_ARK324L2SA_DIRK_4_2_3),
    GNOMON_TABLE(ARKODE_CASH_5_2_4),
    GNOMON_TABLE(ARKODE_CASH_5_3_4),
    GNOMON_TABLE(ARKODE_SDIRK_5_3_4),
    GNOMON_TABLE(ARKODE_KVAERNO_5_3_4),
    GNOMON_TABLE(ARKODE_ARK436L2SA_DIRK_6_3_4),
    GNOMON_TABLE(ARKODE_KVAERNO_7_4_5),
    GNOMON_TABLE(ARKODE_ARK548L2SA_DIRK_8_4_5),
    GNOMON_TABLE(ARKODE_ARK437L2SA_DIRK_7_3_4),
    GNOMON_TABLE(ARKODE_ARK548L2SAb_DIRK_8_4_5),
    GNOMON_TABLE(ARKODE_ESDIRK324L2SA_4_2_3),
    GNOMON_TABLE(ARKODE_ESDIRK325L2SA_5_2_3),
    GNOMON_TABLE(ARKODE_ESDIRK32I5L2SA_5_2_3),
    GNOMON_TABLE(ARKODE_ESDIRK436L2SA_6_3_4),
    GNOMON_TABLE(ARKODE_ESDIRK43I6L2SA_6_3_4),
    GNOMON_TABLE(ARKODE_QESDIRK436L2SA_6_3_4),
    GNOMON_TABLE(ARKODE_ESDIRK437L2SA_7_3_4),
    GNOMON_TABLE(ARKODE_ESDIRK547L2SA_7_4_5),
    GNOMON_TABLE(ARKODE_ESDIRK547L2SA2_7_4_5),
};
#undef GNOMON_TABLE

}  // namespace

std::span<const ButcherTableName> erk_table_names() {
  return kErk;
}

std::span<const ButcherTableName> dirk_table_names() {
  return kDirk;
}

std::span<const ButcherTableName> butcher_tables_of(Method m) {
  switch (m) {
    case Method::arkode_erk:
    case Method::erk_compensated:
      return kErk;
    case Method::arkode_esdirk:
      return kDirk;
    default:
      return {};
  }
}

const ButcherTableName* find_butcher_table(std::span<const ButcherTableName> tables,
                                           std::string_view name) {
  for (const auto& t : tables) {
    if (name == t.name) return &t;
  }
  return nullptr;
}

bool erk_table_has_embedding(const ButcherTableName& table) {
  ARKodeButcherTable b = ARKodeButcherTable_LoadERK(static_cast<ARKODE_ERKTableID>(table.id));
  const bool embedded = b != nullptr && b->d != nullptr;
  ARKodeButcherTable_Free(b);
  return embedded;
}

const char* default_butcher_table(Method m) {
  return m == Method::arkode_esdirk ? "ARKODE_ESDIRK547L2SA_7_4_5" : "ARKODE_DORMAND_PRINCE_7_4_5";
}

ARKodeButcherTableMem* load_butcher_table(Method m, const std::string& name) {
  const bool erk = butcher_tables_of(m).data() == kErk.data();
  const char* fallback = default_butcher_table(m);
  const std::string chosen = name.empty() ? fallback : name;
  const ButcherTableName* entry = find_butcher_table(butcher_tables_of(m), chosen);
  ARKodeButcherTable table =
      entry == nullptr ? nullptr
      : erk            ? ARKodeButcherTable_LoadERK(static_cast<ARKODE_ERKTableID>(entry->id))
                       : ARKodeButcherTable_LoadDIRK(static_cast<ARKODE_DIRKTableID>(entry->id));
  if (table == nullptr) {
    throw SolverError(method_name(m) + ": unknown " + (erk ? "explicit" : "implicit (DIRK)") +
                      " Butcher table '" + chosen + "'; valid names are the ARKODE_* entries of " +
                      (erk ? "ARKODE_ERKTableID in arkode/arkode_butcher_erk.h"
                           : "ARKODE_DIRKTableID in arkode/arkode_butcher_dirk.h") +
                      " (default " + fallback + ")");
  }
  return table;
}

std::string butcher_table_list(std::span<const ButcherTableName> tables) {
  std::string out;
  for (const auto& t : tables) {
    if (!out.empty()) out += ", ";
    out += t.name;
  }
  return out;
}

}  // namespace gnomon::solvers
