#pragma once

#include <sstream>
#include <string>

namespace attache::test {

/// The n-bit counter: 2^n states, one plan of 2^n - 1 steps; for large n a search fills memory
/// or time until stopped, which is what the resource-bound tests need.
inline std::string counter_domain(int bits) {
  std::ostringstream d;
  d << "(define (domain counter) (:requirements :strips)\n  (:predicates";
  for (int i = 0; i < bits; ++i) d << " (on" << i << ") (off" << i << ")";
  d << ")\n";
  for (int i = 0; i < bits; ++i) {
    d << "  (:action set" << i << " :parameters () :precondition (and (off" << i << ")";
    for (int j = 0; j < i; ++j) d << " (on" << j << ")";
    d << ")\n    :effect (and (on" << i << ") (not (off" << i << "))";
    for (int j = 0; j < i; ++j) d << " (off" << j << ") (not (on" << j << "))";
    d << "))\n";
  }
  d << ")\n";
  return d.str();
}

inline std::string counter_problem(int bits) {
  std::ostringstream p;
  p << "(define (problem count) (:domain counter) (:init";
  for (int i = 0; i < bits; ++i) p << " (off" << i << ")";
  p << ") (:goal (and";
  for (int i = 0; i < bits; ++i) p << " (on" << i << ")";
  p << ")))\n";
  return p.str();
}

}  // namespace attache::test
