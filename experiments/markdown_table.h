// A Markdown table built row by row, printed with aligned columns.
//
//   MarkdownTable t({"robots", "valid", "speedup"});
//   t.AddRow({"4", "120/500", "152x"});
//   std::cout << t.ToString();
#ifndef VAMRMP_EXPERIMENTS_MARKDOWN_TABLE_H_
#define VAMRMP_EXPERIMENTS_MARKDOWN_TABLE_H_

#include <string>
#include <vector>

namespace vamrmp {

class MarkdownTable {
 public:
  explicit MarkdownTable(std::vector<std::string> header);

  // A row must have as many cells as the header (checked: throws
  // std::invalid_argument naming both sizes).
  void AddRow(std::vector<std::string> cells);

  std::size_t rows() const { return rows_.size(); }
  const std::vector<std::string>& header() const { return header_; }
  const std::vector<std::vector<std::string>>& cells() const { return rows_; }

  std::string ToString() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace vamrmp

#endif  // VAMRMP_EXPERIMENTS_MARKDOWN_TABLE_H_
