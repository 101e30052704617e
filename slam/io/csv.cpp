#include "slam/io/csv.h"

#include <cmath>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace regolith::slam::io {
namespace {

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

[[noreturn]] void Fail(const std::string& path, const CsvRow& row, size_t column,
                       const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(row.line) + ": column " +
                           std::to_string(column + 1) + ": " + what);
}

}  // namespace

std::vector<CsvRow> ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open (" + std::strerror(errno) + ")");
  std::vector<CsvRow> rows;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    CsvRow row;
    row.line = number;
    size_t start = 0;
    while (true) {
      const size_t comma = trimmed.find(',', start);
      row.fields.push_back(Trim(trimmed.substr(start, comma - start)));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

void CsvRequireFields(const std::string& path, const CsvRow& row, size_t count) {
  if (row.fields.size() < count) {
    throw std::runtime_error(path + ":" + std::to_string(row.line) + ": expected at least " +
                             std::to_string(count) + " fields, got " + std::to_string(row.fields.size()));
  }
}

int64_t CsvInt64(const std::string& path, const CsvRow& row, size_t column) {
  CsvRequireFields(path, row, column + 1);
  const std::string& f = row.fields[column];
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(f.c_str(), &end, 10);
  if (f.empty() || *end != '\0' || errno == ERANGE) Fail(path, row, column, "'" + f + "' is not an integer");
  return v;
}

double CsvDouble(const std::string& path, const CsvRow& row, size_t column) {
  CsvRequireFields(path, row, column + 1);
  const std::string& f = row.fields[column];
  char* end = nullptr;
  const double v = std::strtod(f.c_str(), &end);
  if (f.empty() || *end != '\0') Fail(path, row, column, "'" + f + "' is not a number");
  if (!std::isfinite(v)) Fail(path, row, column, "'" + f + "' is not a finite number");
  return v;
}

}  // namespace regolith::slam::io
