#pragma once
// One entry point per untrusted-input reader, shared by the libFuzzer targets
// (tests/fuzz/fuzz_*.cpp) and the regression test that replays tests/fuzz/regressions/<target>/* in
// normal CI.
//
// Contract of every entry point: it feeds `data` to the reader exactly as a user's file would be
// fed, and returns normally when the reader accepts the input or rejects it with an attache::Error
// (the typed errors the CLI maps to exit codes). Anything else is a bug and escapes: any other
// exception propagates (the fuzzer reports it as a crash, the regression test as a failure), and
// a violated invariant of an accepted result throws InvariantViolation. Memory errors, UB and
// leaks are left to the sanitizers. Not thread-safe (mesh and scene targets use a scratch folder).

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace attache::fuzz {

/// An accepted input produced a result that breaks the reader's documented contract.
class InvariantViolation : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Splits a PDDL input into domain and problem text (see kPddlProblemSeparator); the problem part
/// is parsed against the domain only when the domain parses.
void fuzz_pddl(const std::uint8_t* data, std::size_t size);
/// Separator between domain and problem text inside one PDDL fuzz input.
inline constexpr const char* kPddlProblemSeparator = "\n;;@@PROBLEM@@\n";

/// Scene YAML text, relative paths resolved against tests/fuzz/scene_base/: the shipped scenes and
/// meshes, and a copy of the robot with primitive links (see its header for why).
void fuzz_scene(const std::uint8_t* data, std::size_t size);

/// URDF XML text, meshes resolved against the source tree's resources/robot/ folder.
void fuzz_urdf(const std::uint8_t* data, std::size_t size);

/// First byte picks the file extension (kMeshExtensions, modulo), the rest is the file content;
/// written to a scratch file and read through load_mesh (assimp picks the importer).
void fuzz_mesh(const std::uint8_t* data, std::size_t size);
extern const std::vector<std::string> kMeshExtensions;

/// IPC plan text read against the fixed task in tests/fuzz/plan_task/ and, when it reads, replayed
/// by the plan validator.
void fuzz_plan(const std::uint8_t* data, std::size_t size);

/// Runs the entry point named `target` ("pddl", "scene", "urdf", "mesh", "plan") on `data`.
/// Throws std::invalid_argument for an unknown target.
void fuzz_dispatch(const std::string& target, const std::string& data);

/// Names of every target, for the regression test and run.sh.
const std::vector<std::string>& fuzz_target_names();

}  // namespace attache::fuzz
