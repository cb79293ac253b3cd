#pragma once
// A numeric CSV file: one header row of column names, then rows of numbers. Lines that are empty or
// start with '#' are skipped. Every error names the file and the line.
#include <filesystem>
#include <string>
#include <vector>

namespace ecosim {

class CsvTable {
 public:
  // Parses `text`; `source` names the file in error messages.
  static CsvTable parse(const std::string& text, const std::string& source);
  static CsvTable read(const std::filesystem::path& path);

  const std::string& source() const { return source_; }
  const std::vector<std::string>& header() const { return header_; }
  std::size_t rows() const { return values_.size(); }

  // Index of a named column; throws InputError "file: missing column 'name' (found a, b, c)".
  std::size_t column(const std::string& name) const;
  // All values of a named column, in file order.
  std::vector<double> column_values(const std::string& name) const;
  double at(std::size_t row, std::size_t col) const { return values_[row][col]; }
  // 1-based line in the file of a data row, for error messages.
  int line_of(std::size_t row) const { return lines_[row]; }
  // "file:line" of a data row.
  std::string where(std::size_t row) const;

 private:
  std::string source_;
  std::vector<std::string> header_;
  int header_line_ = 0;
  std::vector<std::vector<double>> values_;
  std::vector<int> lines_;
};

}  // namespace ecosim
