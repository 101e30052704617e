#pragma once
// Minimal CSV reading for dataset files: comment lines ('#') and blank lines skipped, fields
// trimmed, every parse error names the file and the 1-based line.
#include <cstdint>
#include <string>
#include <vector>

namespace regolith::slam::io {

struct CsvRow {
  int line = 0;                     ///< 1-based line number in the file
  std::vector<std::string> fields;  ///< trimmed fields
};

/// Reads all data rows; throws std::runtime_error "path: cannot open" if missing.
std::vector<CsvRow> ReadCsv(const std::string& path);

/// Field `column` as a number; throws "path:line: column N: 'x' is not ..." otherwise.
int64_t CsvInt64(const std::string& path, const CsvRow& row, size_t column);
double CsvDouble(const std::string& path, const CsvRow& row, size_t column);
/// Throws "path:line: expected at least N fields, got M" if the row is too short.
void CsvRequireFields(const std::string& path, const CsvRow& row, size_t count);

}  // namespace regolith::slam::io
