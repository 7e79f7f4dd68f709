#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace teleop::view {

/// One CSV file of a recording (docs/recordings.md) read by column name: RFC 4180 fields (quoted
/// fields may hold commas, doubled quotes and newlines). Rows that cannot be used are not fatal:
/// each gives one problem line naming the file, the line and what was expected, and is skipped.
class CsvTable {
 public:
  /// Reads `path`; `required` columns must be in the header. A missing file, an unreadable
  /// file or a header without a required column leaves the table empty with one problem.
  /// Problems name the file as `shown_name` (default: `path`; the page gets them).
  CsvTable(const std::string& path, const std::vector<std::string>& required,
           const std::string& shown_name = "");

  bool ok() const { return header_ok_; }
  std::size_t rowCount() const { return rows_.size(); }
  /// Index of a column in the header, or -1.
  int column(const std::string& name) const;
  const std::string& text(std::size_t row, int column) const { return rows_[row][static_cast<std::size_t>(column)]; }
  /// Parses a field as a number; on failure adds a problem naming file, line and column and
  /// returns nullopt.
  std::optional<double> number(std::size_t row, const std::string& name);
  std::optional<long long> integer(std::size_t row, const std::string& name);

  /// Every problem found so far, one line each: "<shown name> line <n>: <what was expected>".
  const std::vector<std::string>& problems() const { return problems_; }
  void addProblem(std::size_t row, const std::string& what);

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::map<std::string, int> index_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<int> lines_;
  std::vector<std::string> problems_;
  bool header_ok_ = false;
};

}  // namespace teleop::view
