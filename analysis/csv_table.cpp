#include "analysis/csv_table.hpp"

#include <cstdlib>
#include <sstream>

namespace bubblebed {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

}  // namespace

const std::vector<double>* CsvTable::find(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return &columns[i];
  return nullptr;
}

CsvTable read_csv(std::istream& in, const std::string& file_name) {
  CsvTable table;
  std::string line;
  int line_number = 0;
  auto fail = [&](const std::string& what) {
    throw AnalysisError(file_name + ":" + std::to_string(line_number) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty()) continue;
    const std::vector<std::string> fields = split_fields(line);
    if (table.names.empty()) {
      for (const auto& f : fields)
        if (f.empty()) fail("empty column name in the header");
      table.names = fields;
      table.columns.resize(fields.size());
      continue;
    }
    if (fields.size() != table.names.size())
      fail(std::to_string(fields.size()) + " fields, the header has " +
           std::to_string(table.names.size()));
    for (std::size_t i = 0; i < fields.size(); ++i) {
      char* end = nullptr;
      const double v = std::strtod(fields[i].c_str(), &end);
      if (fields[i].empty() || *end != '\0')
        fail("column " + table.names[i] + ": '" + fields[i] + "' is not a number");
      table.columns[i].push_back(v);
    }
  }
  if (table.names.empty()) throw AnalysisError(file_name + ": empty file (no header line)");
  if (table.columns[0].empty()) throw AnalysisError(file_name + ": no data rows");
  return table;
}

}  // namespace bubblebed
