#pragma once
// `plan --reproducible`: the JSON outputs without what is measured rather than computed.
//
// Plans, trajectories, poses and search counts are functions of the inputs and the seed; run
// times and memory peaks are not. Removing every key named "seconds", "*_seconds" or
// "peak_memory_bytes" (at any depth) leaves a document that is byte-identical across runs of the
// same inputs and seed, whatever the load, the thread count or `batch --jobs`.

#include <string>

namespace attache::cli {

/// True for the keys strip_measurements removes.
bool is_measurement_key(const std::string& key);

/// `json_text` re-serialised with `indent` and without measurement keys. Throws
/// nlohmann::json::parse_error for text that is not JSON (a bug: callers pass our own output).
std::string strip_measurements(const std::string& json_text, int indent);

}  // namespace attache::cli
