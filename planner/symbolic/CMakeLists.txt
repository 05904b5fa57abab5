# planner/symbolic: the PDDL/M planner and its public module API. Knows no geometry; depends on
# attache_core only for core/error.h (SourceLocation, typed errors).
#
# SHARED FILE: two developers add sources here (front end/modules/validator and search). Add your
# files to the list; do not reorder or rewrite the other half.
attache_library(attache_symbolic
  SOURCES pddl_ast.cpp
          pddl_lexer.cpp
          pddl_formula_parser.cpp
          pddl_parser.cpp
          pddl_problem_parser.cpp
          module_loader.cpp
          module_runtime.cpp
          # front-end half: plans and the independent validator
          plan_reader.cpp
          lifted_state.cpp
          lifted_evaluator.cpp
          plan_validator.cpp
          # search half: grounding, states, heuristics, search engines
          task.cpp
          grounding_context.cpp
          reachability.cpp
          instantiator.cpp
          metric_analysis.cpp
          grounder.cpp
          grounder_assembly.cpp
          numeric_eval.cpp
          operator_applier.cpp
          successor_generator.cpp
          state_registry.cpp
          packed_state_accessor.cpp
          ff_heuristic.cpp
          search_engine.cpp
          lazy_search.cpp
          eager_search.cpp
          novelty_table.cpp
          pair_reachability.cpp
          pair_filtered_heuristic.cpp
          module_cache.cpp
          planner.cpp
  PUBLIC_DEPS attache_core
  PRIVATE_DEPS ${CMAKE_DL_LIBS})
