// Internal: a strict CSV reader for numeric tables. Every error names the file,
// the line and the column, and says what was expected.
#pragma once

#include <charconv>
#include <memory>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "palpebra/error.hpp"

namespace palpebra::io::csv {

struct Row {
  size_t line = 0;                     // 1-based line number in the file
  std::vector<std::string_view> cells;  // views into the table's text
};

struct Table {
  std::string name;  // the file's name, for messages
  // On the heap so that the views below stay valid when the Table moves (a
  // short std::string keeps its bytes inline and a move would copy them).
  std::unique_ptr<const std::string> text;
  std::vector<std::string_view> header;
  std::vector<Row> rows;
  size_t header_line = 0;
};

// Splits `text` into header and rows. Lines that are empty or start with '#'
// are skipped. Cells are trimmed of spaces and a trailing '\r'. Past `max_rows`
// data rows (or `max_bytes` of text) it stops with the csv_rows (file_bytes)
// limit's message.
Result<Table> parse(std::string name, std::string text, size_t max_rows, size_t max_bytes);

// Reads a whole file (refusing files over max_bytes) and parses it.
Result<Table> read(const std::string& path, size_t max_rows, size_t max_bytes);

// "file:12: column 3 (pitch_deg): " prefix for messages about a cell.
std::string where(const Table& t, const Row& r, size_t column);

// Parses a finite number from a cell, or returns an error naming the place.
Result<double> number(const Table& t, const Row& r, size_t column);

}  // namespace palpebra::io::csv
