#include "analysis/csv_tail.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <utility>

#include "analysis/csv_table.hpp"

namespace bubblebed {
namespace {

// The fields of a line, split at the commas (no quoting: the run's tables
// hold numbers and plain names).
std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t from = 0;
  for (;;) {
    const std::size_t comma = line.find(',', from);
    fields.push_back(line.substr(from, comma - from));
    if (comma == std::string::npos) return fields;
    from = comma + 1;
  }
}

double number_of(const std::string& field) {
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  return end == field.c_str() ? std::nan("") : v;
}

}  // namespace

CsvTail::CsvTail(std::string path, std::vector<std::string> columns)
    : path_(std::move(path)), names_(std::move(columns)) {}

void CsvTail::read_header(const std::string& line) {
  const std::vector<std::string> header = fields_of(line);
  std::vector<std::size_t> index;  // kept only when every column is found
  for (const std::string& name : names_) {
    const auto at = std::find(header.begin(), header.end(), name);
    if (at == header.end()) throw AnalysisError(path_ + ": no column " + name);
    index.push_back(static_cast<std::size_t>(at - header.begin()));
  }
  fields_ = header.size();
  index_ = std::move(index);
}

std::size_t CsvTail::read(std::vector<std::vector<double>>& columns) {
  columns.resize(names_.size());
  std::ifstream in(path_, std::ios::binary);
  if (!in) return 0;
  in.seekg(static_cast<std::streamoff>(offset_));
  std::size_t rows = 0;
  std::string line;
  while (std::getline(in, line) && !in.eof()) {  // eof: the last line has no '\n' yet
    offset_ += line.size() + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (fields_ == 0) {
      read_header(line);
      continue;
    }
    const std::vector<std::string> fields = fields_of(line);
    if (fields.size() != fields_) continue;
    for (std::size_t k = 0; k < index_.size(); ++k) columns[k].push_back(number_of(fields[index_[k]]));
    ++rows;
  }
  return rows;
}

}  // namespace bubblebed
