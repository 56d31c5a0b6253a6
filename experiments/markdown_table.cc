#include "experiments/markdown_table.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace vamrmp {

MarkdownTable::MarkdownTable(std::vector<std::string> header) : header_(std::move(header)) {}

void MarkdownTable::AddRow(std::vector<std::string> cells) {
  if (cells.size() != header_.size()) {
    throw std::invalid_argument("MarkdownTable row has " + std::to_string(cells.size()) +
                                " cells, the header has " + std::to_string(header_.size()));
  }
  rows_.push_back(std::move(cells));
}

std::string MarkdownTable::ToString() const {
  std::vector<std::size_t> width(header_.size(), 3);
  for (std::size_t c = 0; c < header_.size(); ++c) width[c] = std::max(width[c], header_[c].size());
  for (const auto& row : rows_) {
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  }
  std::ostringstream out;
  auto line = [&](const std::vector<std::string>& cells) {
    out << "|";
    for (std::size_t c = 0; c < cells.size(); ++c) {
      out << " " << cells[c] << std::string(width[c] - cells[c].size(), ' ') << " |";
    }
    out << "\n";
  };
  line(header_);
  out << "|";
  for (std::size_t c = 0; c < header_.size(); ++c) out << std::string(width[c] + 2, '-') << "|";
  out << "\n";
  for (const auto& row : rows_) line(row);
  return out.str();
}

}  // namespace vamrmp
