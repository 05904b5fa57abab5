#pragma once
// PDDL 2.1 + PDDL/M reader: text → checked lifted AST (planner/symbolic/pddl_ast.h).
//
// Every function either returns a fully resolved, type-checked Domain/Problem or throws:
//  * attache::ParseError ("file:line:column: error: what was expected") for syntax and semantic
//    errors (undefined type/predicate/function/module/variable/object, arity or type mismatch,
//    unsupported constructs);
//  * attache::FileNotFoundError for unreadable files (the *_file variants).
// Accepted oddities (TFD/M quirks, unknown requirements, ...) are appended to `warnings`; see
// docs/pddl.md for the list. Thread-safe: no shared state.

#include <string>
#include <vector>

#include "planner/symbolic/pddl_ast.h"

namespace attache::symbolic {

/// Parses domain text. `file` is used for locations and as Domain::file (module libraries are
/// looked up relative to its folder).
Domain parse_domain(const std::string& text, const std::string& file,
                    std::vector<Warning>& warnings);
Domain parse_domain_file(const std::string& path, std::vector<Warning>& warnings);

/// Parses problem text against an already parsed domain. Problem::objects starts with the
/// domain's constants. Warns (does not fail) when the problem's (:domain name) differs.
Problem parse_problem(const std::string& text, const std::string& file, const Domain& domain,
                      std::vector<Warning>& warnings);
Problem parse_problem_file(const std::string& path, const Domain& domain,
                           std::vector<Warning>& warnings);

/// Reads a whole file; throws FileNotFoundError.
std::string read_text_file(const std::string& path);

}  // namespace attache::symbolic
