#pragma once
// CLI11 validators for numeric flags with Attaché's usage message format. CLI11's own
// NonNegativeNumber prints "Value -1 not in range 0.000000 to 1797693134862315708..."; these
// print "--budget: must not be negative (got -1)", which cli::run prefixes with the subcommand.

#include <CLI/CLI.hpp>

namespace attache::cli {

/// Accepts numbers >= 0 (rejects NaN).
CLI::Validator non_negative_number();

/// Accepts numbers > 0 (rejects NaN).
CLI::Validator positive_number();

}  // namespace attache::cli
