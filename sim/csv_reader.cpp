#include "sim/csv_reader.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/atomic_file.h"
#include "core/error.h"

namespace sim {
namespace {
std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out(1);
  for (char ch : line) {
    if (ch == ',') out.emplace_back();
    else out.back() += ch;
  }
  return out;
}

std::string Joined(const std::vector<std::string>& fields) {
  std::string s;
  for (std::size_t i = 0; i < fields.size(); ++i) s += (i ? "," : "") + fields[i];
  return s;
}
}  // namespace

CsvTable::CsvTable(const std::string& text, const std::string& name,
                   const std::vector<std::string>& header)
    : name_(name), header_(header) {
  bool have_header = false;
  int line_no = 0;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(at, end - at);
    at = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (!have_header) comments_.push_back(line.size() > 1 && line[1] == ' ' ? line.substr(2)
                                                                            : line.substr(1));
      continue;
    }
    const auto fields = Split(line);
    if (!have_header) {
      if (fields != header_)
        throw core::InputError(name_ + ":" + std::to_string(line_no) + ": header '" + line +
                                       "': expected '" + Joined(header_) + "'");
      have_header = true;
      continue;
    }
    if (fields.size() != header_.size())
      throw core::InputError(name_ + ":" + std::to_string(line_no) + ": " +
                                     std::to_string(fields.size()) + " fields: expected " +
                                     std::to_string(header_.size()) + " (" + Joined(header_) + ")");
    rows_.push_back(fields);
    line_.push_back(line_no);
  }
  if (!have_header)
    throw core::InputError(name_ + ": no header line: expected '" + Joined(header_) + "'");
}

CsvTable CsvTable::Read(const std::string& path, const std::vector<std::string>& header) {
  return CsvTable(core::ReadFile(path), path, header);
}

std::string CsvTable::Where(int row, int column) const {
  return name_ + ":" + std::to_string(line_[row]) + ": field '" + header_[column] + "'";
}

double CsvTable::Number(int row, int column) const {
  const std::string& s = rows_[row][column];
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v))
    throw core::InputError(Where(row, column) + " '" + s + "': expected a finite number");
  return v;
}

int CsvTable::Integer(int row, int column) const {
  const std::string& s = rows_[row][column];
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || v < -1000000 || v > 1000000)
    throw core::InputError(Where(row, column) + " '" + s + "': expected an integer");
  return static_cast<int>(v);
}

}  // namespace sim
