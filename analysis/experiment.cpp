#include "analysis/experiment.hpp"

#include <sstream>

#include "analysis/csv_table.hpp"
#include "analysis/reference_data.hpp"

namespace bubblebed {
namespace {

const std::vector<double>& require_column(const CsvTable& table, const std::string& name,
                                          const std::string& label) {
  const std::vector<double>* column = table.find(name);
  if (!column) throw AnalysisError(label + ": no column '" + name + "' in the header");
  return *column;
}

Series parse_reference(const std::string& file_name, const std::string& value_column) {
  const char* text = embedded_reference_csv(file_name);
  std::istringstream in(text ? text : "");
  const std::string label = "cases/reference/vanwachem2001/" + file_name + " (embedded)";
  const CsvTable table = read_csv(in, label);
  Series s;
  s.t_s = require_column(table, "t", label);
  s.value = require_column(table, value_column, label);
  check_series(s);
  return s;
}

}  // namespace

const char* embedded_reference_csv(const std::string& file_name) {
  if (file_name == "height.csv") return kReferenceHeightCsv;
  if (file_name == "relative_pressure.csv") return kReferenceRelativePressureCsv;
  if (file_name == "solids_fraction.csv") return kReferenceSolidsFractionCsv;
  if (file_name == "pressure_psd.csv") return kReferencePressurePsdCsv;
  return nullptr;
}

ExperimentSeries embedded_experiment() {
  ExperimentSeries e;
  e.solids_fraction = parse_reference("solids_fraction.csv", "solids_fraction");
  e.relative_pressure = parse_reference("relative_pressure.csv", "p");
  e.bed_height = parse_reference("height.csv", "h");
  return e;
}

}  // namespace bubblebed
