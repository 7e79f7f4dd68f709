#include "csv_table.hpp"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace teleop::view {
namespace {

/// One parsed record and the line it starts on; `complete` is false for a record cut off by the
/// end of the file (an unterminated quote).
struct Record {
  std::vector<std::string> fields;
  int line = 0;
  bool complete = true;
};

/// Splits the whole text into RFC 4180 records. Line numbers count every newline, inside quotes too.
std::vector<Record> parseRecords(const std::string& text) {
  std::vector<Record> records;
  Record current;
  std::string field;
  bool in_quotes = false, field_started = false;
  int line = 1;
  current.line = 1;
  auto end_record = [&] {
    const bool blank = current.fields.empty() && field.empty() && !field_started;
    current.fields.push_back(field);
    if (!blank) records.push_back(current);  // a blank line is no record
    current = Record{};
    field.clear();
    field_started = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_quotes) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          in_quotes = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (!field_started && current.fields.empty() && field.empty()) current.line = line;
    if (c == '"') {
      in_quotes = true;
      field_started = true;
    } else if (c == ',') {
      current.fields.push_back(field);
      field.clear();
      field_started = true;
    } else if (c == '\n') {
      end_record();
      ++line;
      current.line = line;
    } else if (c != '\r') {
      field += c;
      field_started = true;
    }
  }
  if (in_quotes) {
    current.complete = false;
    end_record();
  } else if (field_started || !field.empty() || !current.fields.empty()) {
    end_record();
  }
  return records;
}

}  // namespace

CsvTable::CsvTable(const std::string& file, const std::vector<std::string>& required,
                   const std::string& shown_name)
    : path_(shown_name.empty() ? file : shown_name) {
  const std::string& path = path_;
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    problems_.push_back(path + ": cannot read the file (expected a CSV of the recording, docs/recordings.md)");
    return;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::vector<Record> records = parseRecords(buffer.str());
  if (records.empty()) {
    problems_.push_back(path + " line 1: the file is empty (expected a header line)");
    return;
  }
  header_ = records.front().fields;
  for (std::size_t i = 0; i < header_.size(); ++i) index_[header_[i]] = static_cast<int>(i);
  for (const std::string& name : required) {
    if (!index_.count(name)) {
      problems_.push_back(path + " line 1: header has no column '" + name + "' (expected the columns of docs/recordings.md)");
      return;
    }
  }
  header_ok_ = true;
  for (std::size_t r = 1; r < records.size(); ++r) {
    const Record& record = records[r];
    const bool last = r + 1 == records.size();
    if (!record.complete || record.fields.size() != header_.size()) {
      std::ostringstream what;
      what << path << " line " << record.line << ": expected " << header_.size() << " fields as in the header, found "
           << record.fields.size() << (record.complete ? "" : " and an unterminated quote")
           << (last ? " (the last row is cut short: a truncated recording)" : "") << "; row skipped";
      problems_.push_back(what.str());
      continue;
    }
    rows_.push_back(record.fields);
    lines_.push_back(record.line);
  }
}

int CsvTable::column(const std::string& name) const {
  const auto it = index_.find(name);
  return it == index_.end() ? -1 : it->second;
}

void CsvTable::addProblem(std::size_t row, const std::string& what) {
  problems_.push_back(path_ + " line " + std::to_string(lines_[row]) + ": " + what);
}

std::optional<double> CsvTable::number(std::size_t row, const std::string& name) {
  const int c = column(name);
  if (c < 0) return std::nullopt;
  const std::string& field = text(row, c);
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(field.c_str(), &end);
  if (field.empty() || end != field.c_str() + field.size() || errno == ERANGE) {
    addProblem(row, "column '" + name + "': expected a number, found '" + field + "'; row skipped");
    return std::nullopt;
  }
  return value;
}

std::optional<long long> CsvTable::integer(std::size_t row, const std::string& name) {
  const int c = column(name);
  if (c < 0) return std::nullopt;
  const std::string& field = text(row, c);
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(field.c_str(), &end, 10);
  if (field.empty() || end != field.c_str() + field.size() || errno == ERANGE) {
    addProblem(row, "column '" + name + "': expected an integer, found '" + field + "'; row skipped");
    return std::nullopt;
  }
  return value;
}

}  // namespace teleop::view
