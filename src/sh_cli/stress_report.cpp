#include "sh_cli/stress_report.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/error.h"

namespace isd::sh_cli {

void StressReport::heading(const std::string& title) {
  std::printf("\n== %s ==\n", title.c_str());
  markdown_ << "\n## " << title << "\n\n";
}

void StressReport::paragraph(const std::string& text) {
  std::printf("%s\n", text.c_str());
  markdown_ << text << "\n\n";
}

void StressReport::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::vector<size_t> widths(header.size());
  for (size_t c = 0; c < header.size(); ++c) widths[c] = header[c].size();
  for (const auto& row : rows)
    for (size_t c = 0; c < row.size() && c < widths.size(); ++c) widths[c] = std::max(widths[c], row[c].size());
  auto print_row = [&](const std::vector<std::string>& row) {
    std::string line;
    for (size_t c = 0; c < row.size(); ++c) line += std::string(widths[c] - row[c].size() + 2, ' ') + row[c];
    std::printf("%s\n", line.c_str());
  };
  print_row(header);
  for (const auto& row : rows) print_row(row);
  markdown_ << "|";
  for (const auto& h : header) markdown_ << " " << h << " |";
  markdown_ << "\n|";
  for (size_t c = 0; c < header.size(); ++c) markdown_ << (c == 0 ? "---|" : "---:|");
  markdown_ << "\n";
  for (const auto& row : rows) {
    markdown_ << "|";
    for (const auto& cell : row) markdown_ << " " << cell << " |";
    markdown_ << "\n";
  }
  markdown_ << "\n";
}

void StressReport::csv(const std::string& name, const std::vector<std::string>& header,
                       const std::vector<std::vector<double>>& rows) {
  std::filesystem::create_directories(data_dir_);
  std::ofstream file(data_dir_ / (name + ".csv"));
  for (size_t c = 0; c < header.size(); ++c) file << (c ? "," : "") << header[c];
  file << "\n";
  char buffer[32];
  for (const auto& row : rows) {
    for (size_t c = 0; c < row.size(); ++c) {
      std::snprintf(buffer, sizeof buffer, "%.9g", row[c]);
      file << (c ? "," : "") << buffer;
    }
    file << "\n";
  }
  if (!file) throw isd::Error(isd::ExitCode::kFileAccess, "cannot write " + (data_dir_ / (name + ".csv")).string());
}

void StressReport::image(const std::string& file, const std::string& caption) {
  markdown_ << "![" << caption << "](" << file << ")\n\n";
}

std::string formatNumber(double value, int significant) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant, value);
  return buffer;
}

}  // namespace isd::sh_cli
