#pragma once
// A strict reader for the small CSV files kicklab takes (placements, server traces): lines starting
// with '#' are comments, the first other line must be exactly the expected header, every row has
// as many fields. Every complaint is an InputError naming the file, the line, the field and what
// was expected.
#include <string>
#include <vector>

namespace sim {

class CsvTable {
 public:
  // `name` is the file name used in messages
  CsvTable(const std::string& text, const std::string& name, const std::vector<std::string>& header);
  static CsvTable Read(const std::string& path, const std::vector<std::string>& header);

  int Rows() const { return static_cast<int>(rows_.size()); }
  const std::vector<std::string>& Comments() const { return comments_; }
  const std::string& Text(int row, int column) const { return rows_[row][column]; }
  // a finite number (an empty field is an error)
  double Number(int row, int column) const;
  bool Empty(int row, int column) const { return rows_[row][column].empty(); }
  int Integer(int row, int column) const;
  // "FILE:LINE: field 'NAME'" for a message of the caller's own
  std::string Where(int row, int column) const;

 private:
  std::string name_;
  std::vector<std::string> header_;
  std::vector<std::string> comments_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<int> line_;  // the file line of each row, from 1
};

}  // namespace sim
