// A CSV file that another part of the program is still appending to
// (diagnostics.csv during a run), followed as it grows: each read() takes
// the rows added since the last one, for a few columns chosen by name.
// Only whole lines are taken, so a row being written is read the next
// time; a row with fewer fields than the header (one cut short by a full
// disk) is skipped.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bubblebed {

class CsvTail {
 public:
  CsvTail(std::string path, std::vector<std::string> columns);
  // Appends to columns[k] the value of the k-th column named in the
  // constructor, for every whole row added since the last call; returns the
  // number of rows. A field that is not a number reads as NaN; a missing
  // file as no rows. Throws AnalysisError when the header lacks a column.
  std::size_t read(std::vector<std::vector<double>>& columns);

 private:
  void read_header(const std::string& line);

  std::string path_;
  std::vector<std::string> names_;
  std::vector<std::size_t> index_;  // the field of each column in a row
  std::size_t fields_ = 0;          // fields of a whole row; 0: header not read yet
  std::uint64_t offset_ = 0;        // bytes read, up to the end of a whole line
};

}  // namespace bubblebed
