#include "sph/io/csv_writer.hpp"

#include "sph/io/file_output.hpp"

#include <cerrno>
#include <stdexcept>

namespace sph::io {

CsvWriter::CsvWriter(std::filesystem::path path, std::vector<std::string> columns)
    : path_(std::move(path)), columns_(std::move(columns)) {
  if (columns_.empty()) throw std::invalid_argument("CsvWriter: no columns for '" + path_.string() + "'");
  for (const std::string& c : columns_)
    if (c.empty() || c.find_first_of(",\"\r\n") != std::string::npos)
      throw std::invalid_argument("CsvWriter: column name '" + c + "' is empty or needs quoting");
  ensure_directory(path_.parent_path());
  file_.reset(std::fopen(path_.c_str(), "w"));
  if (!file_) throw_os_error("open for writing", path_, errno);
  std::string header;
  for (std::size_t k = 0; k < columns_.size(); ++k) header += (k ? "," : "") + columns_[k];
  put(header + '\n');
}

void CsvWriter::write_row(std::span<const double> values) {
  if (values.size() != columns_.size())
    throw std::invalid_argument("CsvWriter: row of " + std::to_string(values.size()) + " values for " +
                                std::to_string(columns_.size()) + " columns in '" + path_.string() + "'");
  line_.clear();
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k) line_ += ',';
    line_ += format_double(values[k]);
  }
  line_ += '\n';
  put(line_);
}

void CsvWriter::put(const std::string& text) {
  if (std::fputs(text.c_str(), file_.get()) == EOF || std::fflush(file_.get()) != 0) throw_os_error("write", path_, errno);
}

}  // namespace sph::io
