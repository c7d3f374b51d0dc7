// A small command-line parser: "--flag value" and "--flag=value" pairs after a subcommand, with
// typed getters that throw isd::Error(kUsage) naming the flag. Each command declares the flags it
// accepts, so a typo is an error rather than silently ignored.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace isd::app {

class Args {
 public:
  // `words` are the arguments after the subcommand; `value_flags` take a value, `switch_flags` not.
  Args(const std::vector<std::string>& words, const std::set<std::string>& value_flags,
       const std::set<std::string>& switch_flags = {});

  bool has(const std::string& flag) const;
  std::optional<std::string> get(const std::string& flag) const;
  std::string getString(const std::string& flag, const std::string& fallback) const;
  int getInt(const std::string& flag, int fallback) const;
  double getDouble(const std::string& flag, double fallback) const;
  // "x,y,z" -> three finite numbers
  std::optional<std::vector<double>> getVector3(const std::string& flag) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> switches_;
  std::vector<std::string> positional_;
};

}  // namespace isd::app
