#include "app/args.h"

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace isd::app {
namespace {

[[noreturn]] void usageError(const std::string& message) { throw Error(ExitCode::kUsage, message); }

}  // namespace

Args::Args(const std::vector<std::string>& words, const std::set<std::string>& value_flags,
           const std::set<std::string>& switch_flags) {
  for (size_t i = 0; i < words.size(); ++i) {
    const std::string& word = words[i];
    if (word.rfind("--", 0) != 0) {
      positional_.push_back(word);
      continue;
    }
    std::string flag = word.substr(2);
    std::optional<std::string> inline_value;
    if (auto eq = flag.find('='); eq != std::string::npos) {
      inline_value = flag.substr(eq + 1);
      flag = flag.substr(0, eq);
    }
    if (switch_flags.count(flag)) {
      if (inline_value) usageError("--" + flag + " takes no value");
      switches_.insert(flag);
    } else if (value_flags.count(flag)) {
      if (inline_value) {
        values_[flag] = *inline_value;
      } else {
        if (i + 1 >= words.size()) usageError("--" + flag + " needs a value");
        values_[flag] = words[++i];
      }
    } else {
      usageError("unknown option --" + flag + " (see --help)");
    }
  }
}

bool Args::has(const std::string& flag) const { return switches_.count(flag) || values_.count(flag); }

std::optional<std::string> Args::get(const std::string& flag) const {
  auto it = values_.find(flag);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::getString(const std::string& flag, const std::string& fallback) const {
  return get(flag).value_or(fallback);
}

int Args::getInt(const std::string& flag, int fallback) const {
  auto text = get(flag);
  if (!text) return fallback;
  size_t used = 0;
  long value = 0;
  try {
    value = std::stol(*text, &used);
  } catch (const std::exception&) {
    usageError("--" + flag + ": '" + *text + "' is not an integer");
  }
  if (used != text->size() || value < -2147483647L || value > 2147483647L)
    usageError("--" + flag + ": '" + *text + "' is not an integer in range");
  return static_cast<int>(value);
}

double Args::getDouble(const std::string& flag, double fallback) const {
  auto text = get(flag);
  if (!text) return fallback;
  size_t used = 0;
  double value = 0;
  try {
    value = std::stod(*text, &used);
  } catch (const std::exception&) {
    usageError("--" + flag + ": '" + *text + "' is not a number");
  }
  if (used != text->size() || !std::isfinite(value))
    usageError("--" + flag + ": '" + *text + "' is not a finite number");
  return value;
}

std::optional<std::vector<double>> Args::getVector3(const std::string& flag) const {
  auto text = get(flag);
  if (!text) return std::nullopt;
  std::vector<double> out;
  std::stringstream stream(*text);
  std::string part;
  while (std::getline(stream, part, ',')) {
    size_t used = 0;
    double value = 0;
    try {
      value = std::stod(part, &used);
    } catch (const std::exception&) {
      usageError("--" + flag + ": '" + *text + "' is not x,y,z");
    }
    if (used != part.size() || !std::isfinite(value)) usageError("--" + flag + ": '" + *text + "' is not x,y,z");
    out.push_back(value);
  }
  if (out.size() != 3) usageError("--" + flag + ": '" + *text + "' is not x,y,z");
  return out;
}

}  // namespace isd::app
