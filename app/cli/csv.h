// Reading the CSV files icedem writes (forces.csv, hull_loads.csv, sweep.csv, ...): a header
// row, then rows of cells; columns are found by name, so a new column cannot shift them.
// Shared by `icedem report`, the sweep's error bars and the tests.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace icedem::cli {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // as written: a torn last row has fewer cells
  // Index of the named column, or -1.
  int col(const std::string& name) const;
};

// One line's cells; a quoted cell may hold commas and doubled quotes.
std::vector<std::string> split_csv_line(const std::string& line);

// Reads p (empty lines and lines starting with '#' skipped); false if it cannot be opened or
// has no header.
bool read_csv(const std::filesystem::path& p, Csv* c);

}  // namespace icedem::cli
