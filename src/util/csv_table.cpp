#include "util/csv_table.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "util/errors.hpp"
#include "util/text_file.hpp"

namespace ecosim {
namespace {

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string_view rest(line);
  while (true) {
    const auto comma = rest.find(',');
    fields.push_back(trim(rest.substr(0, comma)));
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return fields;
}

}  // namespace

CsvTable CsvTable::parse(const std::string& text, const std::string& source) {
  CsvTable t;
  t.source_ = source;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string content = trim(line);
    if (content.empty() || content.front() == '#') continue;
    auto fields = split(content);
    if (t.header_.empty()) {
      for (const auto& f : fields) {
        if (f.empty())
          throw InputError(source + ":" + std::to_string(line_no) +
                           ": empty column name in header");
      }
      t.header_ = std::move(fields);
      t.header_line_ = line_no;
      continue;
    }
    const std::string where = source + ":" + std::to_string(line_no);
    if (fields.size() != t.header_.size()) {
      throw InputError(where + ": expected " + std::to_string(t.header_.size()) +
                       " fields as in the header, found " + std::to_string(fields.size()));
    }
    std::vector<double> row;
    row.reserve(fields.size());
    for (std::size_t i = 0; i < fields.size(); ++i) {
      double v = 0.0;
      const auto& f = fields[i];
      const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
      if (f.empty() || ec != std::errc() || ptr != f.data() + f.size() || !std::isfinite(v)) {
        throw InputError(where + ": column '" + t.header_[i] +
                         "': expected a finite number, found '" + f + "'");
      }
      row.push_back(v);
    }
    t.values_.push_back(std::move(row));
    t.lines_.push_back(line_no);
  }
  if (t.header_.empty()) throw InputError(source + ": empty file, expected a header row");
  if (t.values_.empty()) throw InputError(source + ": no data rows after the header");
  return t;
}

CsvTable CsvTable::read(const std::filesystem::path& path) {
  return parse(read_text_file(path), path.string());
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return i;
  }
  std::string found;
  for (const auto& h : header_) found += (found.empty() ? "" : ", ") + h;
  throw InputError(source_ + ":" + std::to_string(header_line_) + ": missing column '" + name +
                   "' (found " + found + ")");
}

std::vector<double> CsvTable::column_values(const std::string& name) const {
  const auto c = column(name);
  std::vector<double> out;
  out.reserve(values_.size());
  for (const auto& r : values_) out.push_back(r[c]);
  return out;
}

std::string CsvTable::where(std::size_t row) const {
  return source_ + ":" + std::to_string(lines_[row]);
}

}  // namespace ecosim
