#include "app/commands/option_checks.h"

#include <string>

namespace attache::cli {
namespace {

CLI::Validator number_check(bool allow_zero, const char* requirement, const char* description) {
  return CLI::Validator(
      [allow_zero, requirement](std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value)) return "expected a number, got '" + text + "'";
        const bool ok = allow_zero ? value >= 0 : value > 0;  // false for NaN
        return ok ? std::string() : std::string(requirement) + " (got " + text + ")";
      },
      description);
}

}  // namespace

CLI::Validator non_negative_number() {
  return number_check(true, "must not be negative", "NONNEGATIVE");
}

CLI::Validator positive_number() {
  return number_check(false, "must be positive", "POSITIVE");
}

}  // namespace attache::cli
