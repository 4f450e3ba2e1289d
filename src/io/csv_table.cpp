#include "csv_table.hpp"

#include <sstream>

#include "palpebra/io/load_limits.hpp"
#include "read_file.hpp"

namespace palpebra::io::csv {

namespace {
std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}
std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  size_t start = 0;
  while (true) {
    size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}
}  // namespace

Result<Table> parse(std::string name, std::string text, size_t max_rows, size_t max_bytes) {
  if (text.size() > max_bytes)
    return Error{name + ": " + over_limit("the text has " + std::to_string(text.size()) + " bytes", "file_bytes", max_bytes)};
  Table t;
  t.name = std::move(name);
  t.text = std::make_unique<const std::string>(std::move(text));
  if (t.text->find('\0') != std::string::npos) return Error{t.name + ": not a text CSV file (it contains NUL bytes)"};
  std::string_view all(*t.text);
  size_t line_no = 0, pos = 0;
  while (pos <= all.size()) {
    size_t nl = all.find('\n', pos);
    std::string_view line = all.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    ++line_no;
    pos = nl == std::string_view::npos ? all.size() + 1 : nl + 1;
    if (line_no == 1 && line.size() >= 3 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // BOM
    std::string_view trimmed = trim(line);
    if (trimmed.empty() || trimmed.front() == '#') continue;
    if (t.header.empty()) {
      t.header = split(trimmed);
      t.header_line = line_no;
      continue;
    }
    if (t.rows.size() >= max_rows)
      return Error{t.name + ":" + std::to_string(line_no) + ": " +
                   over_limit("more than " + std::to_string(max_rows) + " data rows", "csv_rows", max_rows)};
    t.rows.push_back(Row{line_no, split(trimmed)});
  }
  if (t.header.empty()) return Error{t.name + ": empty file: expected a header line and data rows"};
  return t;
}

Result<Table> read(const std::string& path, size_t max_rows, size_t max_bytes) {
  Result<std::string> text = detail::read_file_bytes(path, max_bytes);
  if (!text) return text.error();
  return parse(path, std::move(*text), max_rows, max_bytes);
}

std::string where(const Table& t, const Row& r, size_t column) {
  std::ostringstream s;
  s << t.name << ":" << r.line << ": column " << (column + 1);
  if (column < t.header.size()) s << " (" << t.header[column] << ")";
  s << ": ";
  return s.str();
}

Result<double> number(const Table& t, const Row& r, size_t column) {
  if (column >= r.cells.size())
    return Error{where(t, r, column) + "missing: the row has " + std::to_string(r.cells.size()) + " columns"};
  std::string_view c = r.cells[column];
  double v = 0;
  const char* end = c.data() + c.size();
  auto [ptr, ec] = std::from_chars(c.data(), end, v);
  if (ec == std::errc::result_out_of_range && ptr == end)
    return Error{where(t, r, column) + "'" + std::string(c) + "' is out of range: expected a finite number"};
  if (c.empty() || ec != std::errc() || ptr != end)
    return Error{where(t, r, column) + "'" + std::string(c) + "' is not a number"};
  if (!std::isfinite(v)) return Error{where(t, r, column) + "'" + std::string(c) + "': expected a finite number"};
  return v;
}

}  // namespace palpebra::io::csv
