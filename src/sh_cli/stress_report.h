// Shared plumbing of `isd stress`: every section prints its tables to stdout, appends them to
// the markdown of docs/stability.md, and writes CSV series for the plot script.
#pragma once

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace isd::sh_cli {

struct StressOptions {
  bool quick = false;                     // smaller sweeps (a smoke run in seconds)
  int threads = 2;
  std::filesystem::path reference_file;   // mpmath SH vectors (tests/sh/data), may be absent
  std::vector<std::filesystem::path> envmaps;  // real envmaps for timing/ISD, may be empty
};

class StressReport {
 public:
  explicit StressReport(std::filesystem::path data_dir) : data_dir_(std::move(data_dir)) {}

  void heading(const std::string& title);               // "## title"
  void paragraph(const std::string& text);              // markdown prose (also printed)
  void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
  // CSV file data_dir/name.csv for the plots.
  void csv(const std::string& name, const std::vector<std::string>& header,
           const std::vector<std::vector<double>>& rows);
  void image(const std::string& file, const std::string& caption);  // ![caption](file)
  // A one-line finding for the summary at the top of docs/stability.md.
  void finding(const std::string& text) { findings_.push_back(text); }
  const std::vector<std::string>& findings() const { return findings_; }

  std::string markdown() const { return markdown_.str(); }
  const std::filesystem::path& dataDir() const { return data_dir_; }

 private:
  std::filesystem::path data_dir_;
  std::ostringstream markdown_;
  std::vector<std::string> findings_;
};

std::string formatNumber(double value, int significant = 3);  // %.3g, "inf", "nan"

// The sections (one file each).
void stressShAccuracy(StressReport& report, const StressOptions& options);
void stressConditioning(StressReport& report, const StressOptions& options);
void stressProjection(StressReport& report, const StressOptions& options);
void stressGibbs(StressReport& report, const StressOptions& options);
void stressIsdError(StressReport& report, const StressOptions& options);
void stressDegenerate(StressReport& report, const StressOptions& options);

}  // namespace isd::sh_cli
